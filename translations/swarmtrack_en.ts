<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>swarmtrack::CalibrationViewsPage</name>
    <message numerus="yes">
        <location filename="../app/calibration_views_page.cc" line="+273"/>
        <source>%n frame(s) looked at; the board was found in %1 left and %2 right; in use: %3 with the board in both cameras.</source>
        <translation>
            <numerusform>%n frame looked at; the board was found in %1 left and %2 right; in use: %3 with the board in both cameras.</numerusform>
            <numerusform>%n frames looked at; the board was found in %1 left and %2 right; in use: %3 with the board in both cameras.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::EditActions</name>
    <message numerus="yes">
        <location filename="../app/edit_actions.cc" line="+302"/>
        <source>&amp;Delete %n Tracks</source>
        <translation>
            <numerusform>&amp;Delete %n Track</numerusform>
            <numerusform>&amp;Delete %n Tracks</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+125"/>
        <source>%n of the selected tracks are verified: a person checked them.</source>
        <translation>
            <numerusform>%n of the selected tracks is verified: a person checked it.</numerusform>
            <numerusform>%n of the selected tracks are verified: a person checked them.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>Delete %n tracks</source>
        <translation>
            <numerusform>Delete %n track</numerusform>
            <numerusform>Delete %n tracks</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+22"/>
        <source>%n tracks</source>
        <translation>
            <numerusform>%n track</numerusform>
            <numerusform>%n tracks</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::EvaluationPanel</name>
    <message numerus="yes">
        <location filename="../widgets/panels/evaluation_panel.cc" line="+672"/>
        <source>Ground truth: %n track(s)</source>
        <translation>
            <numerusform>Ground truth: %n track</numerusform>
            <numerusform>Ground truth: %n tracks</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>Ground truth: %n track(s) from %1</source>
        <translation>
            <numerusform>Ground truth: %n track from %1</numerusform>
            <numerusform>Ground truth: %n tracks from %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+39"/>
        <source>%n track(s). On one object throughout: %1 · on part of one: %2 · duplicates: %3 · switches or stray points: %4 · ghosts: %5. Objects in the ground truth: %6.</source>
        <translation>
            <numerusform>%n track. On one object throughout: %1 · on part of one: %2 · duplicates: %3 · switches or stray points: %4 · ghosts: %5. Objects in the ground truth: %6.</numerusform>
            <numerusform>%n tracks. On one object throughout: %1 · on part of one: %2 · duplicates: %3 · switches or stray points: %4 · ghosts: %5. Objects in the ground truth: %6.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::MainWindow</name>
    <message numerus="yes">
        <location filename="../app/main_window.cc" line="+345"/>
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n frame</numerusform>
            <numerusform>%n frames</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+49"/>
        <source>±%n Frames</source>
        <translation>
            <numerusform>±%n Frame</numerusform>
            <numerusform>±%n Frames</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+45"/>
        <source>Frame %1 of %2  |  %n track(s)</source>
        <translation>
            <numerusform>Frame %1 of %2  |  %n track</numerusform>
            <numerusform>Frame %1 of %2  |  %n tracks</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>  |  %n selected</source>
        <translation>
            <numerusform>  |  %n selected</numerusform>
            <numerusform>  |  %n selected</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+106"/>
        <source>The project has %n track(s), made with the previous calibration.</source>
        <translation>
            <numerusform>The project has %n track, made with the previous calibration.</numerusform>
            <numerusform>The project has %n tracks, made with the previous calibration.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+28"/>
        <source>%n point(s) re-triangulated</source>
        <translation>
            <numerusform>%n point re-triangulated</numerusform>
            <numerusform>%n points re-triangulated</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>, %n without a 3D position now</source>
        <translation>
            <numerusform>, %n without a 3D position now</numerusform>
            <numerusform>, %n without a 3D position now</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>, %n without image positions kept as they were</source>
        <translation>
            <numerusform>, %n without image positions kept as they were</numerusform>
            <numerusform>, %n without image positions kept as they were</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%n track(s) cleared.</source>
        <translation>
            <numerusform>%n track cleared.</numerusform>
            <numerusform>%n tracks cleared.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::ProjectActions</name>
    <message numerus="yes">
        <location filename="../app/project_actions.cc" line="+450"/>
        <source>Imported %n track(s) from %1.</source>
        <translation>
            <numerusform>Imported %n track from %1.</numerusform>
            <numerusform>Imported %n tracks from %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewQueueModel</name>
    <message numerus="yes">
        <location filename="../widgets/panels/review_queue_model.cc" line="+92"/>
        <source>track %1 has only %n point(s)</source>
        <translation>
            <numerusform>track %1 has only %n point</numerusform>
            <numerusform>track %1 has only %n points</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+13"/>
        <source>track %1 starts %n frame(s) later %2 away</source>
        <translation>
            <numerusform>track %1 starts %n frame later %2 away</numerusform>
            <numerusform>track %1 starts %n frames later %2 away</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>track %1 starts %n frame(s) earlier %2 away</source>
        <translation>
            <numerusform>track %1 starts %n frame earlier %2 away</numerusform>
            <numerusform>track %1 starts %n frames earlier %2 away</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewQueuePanel</name>
    <message numerus="yes">
        <location filename="../widgets/panels/review_queue_panel.cc" line="+326"/>
        <source>Verified %1 of %n track(s)  ·  %2 of %3 place(s) left</source>
        <translation>
            <numerusform>Verified %1 of %n track  ·  %2 of %3 place(s) left</numerusform>
            <numerusform>Verified %1 of %n tracks  ·  %2 of %3 place(s) left</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+31"/>
        <source>%n suspicious place(s), found in %1 s</source>
        <translation>
            <numerusform>%n suspicious place, found in %1 s</numerusform>
            <numerusform>%n suspicious places, found in %1 s</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::RunActions</name>
    <message numerus="yes">
        <location filename="../app/run_actions.cc" line="+249"/>
        <source>Reconstructing all frames replaces the tracks, and with them %n edit(s) made by hand since the last run.</source>
        <translation>
            <numerusform>Reconstructing all frames replaces the tracks, and with them %n edit made by hand since the last run.</numerusform>
            <numerusform>Reconstructing all frames replaces the tracks, and with them %n edits made by hand since the last run.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+119"/>
        <source>Reconstructed: %n track(s).</source>
        <translation>
            <numerusform>Reconstructed: %n track.</numerusform>
            <numerusform>Reconstructed: %n tracks.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n detection(s) of verified tracks were left out.</source>
        <translation>
            <numerusform>%n detection of verified tracks was left out.</numerusform>
            <numerusform>%n detections of verified tracks were left out.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>%1 looks wrong in %n way(s); the result is in, but check it:</source>
        <translation>
            <numerusform>%1 looks wrong in %n way; the result is in, but check it:</numerusform>
            <numerusform>%1 looks wrong in %n ways; the result is in, but check it:</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>%n frame(s) could not be read and have no detections:</source>
        <translation>
            <numerusform>%n frame could not be read and has no detections:</numerusform>
            <numerusform>%n frames could not be read and have no detections:</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackDiagnosisModel</name>
    <message numerus="yes">
        <location filename="../widgets/panels/evaluation_panel.cc" line="-608"/>
        <source>Strays from its object on %n frame(s), first at frame %1</source>
        <translation>
            <numerusform>Strays from its object on %n frame, first at frame %1</numerusform>
            <numerusform>Strays from its object on %n frames, first at frame %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+37"/>
        <source>Track %1 follows object %2, then object %3 from frame %4 (%n change(s) of object in all).</source>
        <translation>
            <numerusform>Track %1 follows object %2, then object %3 from frame %4 (%n change of object in all).</numerusform>
            <numerusform>Track %1 follows object %2, then object %3 from frame %4 (%n changes of object in all).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Track %1 is on object %2 on %3 of its %4 frames. On %n frame(s), first at frame %5, it is near no object: a wrong point there, often a wrong stereo pairing.</source>
        <translation>
            <numerusform>Track %1 is on object %2 on %3 of its %4 frames. On %n frame, first at frame %5, it is near no object: a wrong point there, often a wrong stereo pairing.</numerusform>
            <numerusform>Track %1 is on object %2 on %3 of its %4 frames. On %n frames, first at frame %5, it is near no object: a wrong point there, often a wrong stereo pairing.</numerusform>
        </translation>
    </message>
</context>
</TS>

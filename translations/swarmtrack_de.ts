<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>Options</name>
    <message>
        <location filename="../core/project/options_json.cc" line="+11"/>
        <source>Objects</source>
        <translation>Objekte</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Objects are</source>
        <translation>Objekte sind</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whether the animals look darker than the background (backlit flies) or brighter (birds lit against a dark sky).</source>
        <translation>Ob die Tiere dunkler als der Hintergrund erscheinen (Fliegen im Gegenlicht) oder heller (beleuchtete Vögel vor dunklem Himmel).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>darker than the background</source>
        <translation>dunkler als der Hintergrund</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>brighter than the background</source>
        <translation>heller als der Hintergrund</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Smallest blob (px)</source>
        <translation>Kleinster Blob (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blobs with fewer pixels are dropped as noise.</source>
        <translation>Blobs mit weniger Pixeln werden als Rauschen verworfen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Largest blob (px)</source>
        <translation>Größter Blob (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blobs with more pixels are dropped (shadows, the edge of the tank).</source>
        <translation>Blobs mit mehr Pixeln werden verworfen (Schatten, der Rand des Beckens).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Opening radius (px)</source>
        <translation>Öffnungsradius (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Erodes then dilates the foreground by this radius to remove specks and thin bridges between animals; 0 = off.</source>
        <translation>Erodiert und dilatiert dann den Vordergrund mit diesem Radius, um Sprenkel und dünne Brücken zwischen Tieren zu entfernen; 0 = aus.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Background and threshold</source>
        <translation>Hintergrund und Schwelle</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Background frames</source>
        <translation>Hintergrund-Frames</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many frames, spread over the whole recording, make the median background image. More frames remove slow animals better but take longer.</source>
        <translation>Wie viele über die ganze Aufnahme verteilte Frames das Median-Hintergrundbild bilden. Mehr Frames entfernen langsame Tiere besser, dauern aber länger.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Automatic: a multiple of the image noise, measured per camera. Absolute: a fixed difference from the background in grey levels.</source>
        <translation>Automatisch: ein Vielfaches des Bildrauschens, pro Kamera gemessen. Absolut: eine feste Differenz zum Hintergrund in Graustufen.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>automatic, from the image noise</source>
        <translation>automatisch, aus dem Bildrauschen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>absolute, in grey levels</source>
        <translation>absolut, in Graustufen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Noise factor</source>
        <translation>Rauschfaktor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The automatic threshold is this many times the noise level. Raise it when noise is detected as animals, lower it when faint animals are missed.</source>
        <translation>Die automatische Schwelle ist das so Vielfache des Rauschpegels. Erhöhen, wenn Rauschen als Tier erkannt wird; senken, wenn schwache Tiere fehlen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Absolute threshold (grey levels)</source>
        <translation>Absolute Schwelle (Graustufen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A pixel is foreground when it differs from the background by at least this much (0..255 for 8-bit images, 0..65535 for 16-bit).</source>
        <translation>Ein Pixel ist Vordergrund, wenn es sich mindestens um diesen Wert vom Hintergrund unterscheidet (0..255 bei 8-Bit-Bildern, 0..65535 bei 16 Bit).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Touching animals</source>
        <translation>Sich berührende Tiere</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mark merged blobs</source>
        <translation>Verschmolzene Blobs markieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Marks blobs much larger than usual as two or more animals seen as one, so the reconstruction may give them to several tracks.</source>
        <translation>Markiert Blobs, die viel größer als üblich sind, als zwei oder mehr Tiere, die als eines erscheinen, sodass die Rekonstruktion sie mehreren Spuren zuordnen kann.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Merged when area is x typical</source>
        <translation>Verschmolzen ab x-facher typischer Fläche</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A blob is marked merged when its area is at least this many times the typical blob area.</source>
        <translation>Ein Blob gilt als verschmolzen, wenn seine Fläche mindestens das so Vielfache der typischen Blobfläche beträgt.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Typical blob area (px)</source>
        <translation>Typische Blobfläche (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The area of one animal&apos;s blob; 0 = the median of all blobs of the camera.</source>
        <translation>Die Fläche des Blobs eines Tieres; 0 = der Median aller Blobs der Kamera.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Frames</source>
        <translation>Frames</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>First frame</source>
        <translation>Erster Frame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first frame to detect in, counted from 0.</source>
        <translation>Der erste Frame, in dem detektiert wird, gezählt ab 0.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Last frame</source>
        <translation>Letzter Frame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The last frame to detect in, included; -1 = the end of the recording.</source>
        <translation>Der letzte Frame, in dem detektiert wird (einschließlich); -1 = das Ende der Aufnahme.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Unreadable frames</source>
        <translation>Unlesbare Frames</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What a frame that cannot be read (a corrupt image, a video that ends early) does: stop the run with an error naming the file and the frame, or skip it (no detections in that camera&apos;s frame) and list it when the run ends.</source>
        <translation>Was mit einem Frame geschieht, der nicht gelesen werden kann (ein beschädigtes Bild, ein Video, das zu früh endet): den Lauf mit einem Fehler anhalten, der die Datei und den Frame nennt, oder ihn überspringen (keine Detektionen im Frame dieser Kamera) und am Ende des Laufs auflisten.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>stop with an error</source>
        <translation>mit einem Fehler anhalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>skip with a warning</source>
        <translation>mit einer Warnung überspringen</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+404"/>
        <location line="+8"/>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <location line="-93"/>
        <source>Checks after the run</source>
        <translation>Prüfungen nach dem Lauf</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Objects expected in view</source>
        <translation>Erwartete Objekte im Bild</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many animals you expect in view at once, so that too many or too few blobs are noticed; 0 = unknown (the reconstructed tracks stand in).</source>
        <translation>Wie viele Tiere gleichzeitig im Bild erwartet werden, damit zu viele oder zu wenige Blobs auffallen; 0 = unbekannt (die rekonstruierten Spuren stehen dafür).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Blob count warning (x objects)</source>
        <translation>Warnung Blobzahl (x Objekte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when a camera sees this many times more blobs per frame than the animals expected or followed (or this many times fewer).</source>
        <translation>Warnen, wenn eine Kamera pro Bild so viel Mal mehr Blobs sieht als erwartete oder verfolgte Tiere (oder so viel Mal weniger).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Faint blob contrast (fraction)</source>
        <translation>Kontrast schwacher Blobs (Anteil)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A blob is faint when its contrast is below this fraction of the camera&apos;s bright blobs; many faint blobs point to noise or compression artefacts.</source>
        <translation>Ein Blob ist schwach, wenn sein Kontrast unter diesem Anteil der hellen Blobs der Kamera liegt; viele schwache Blobs deuten auf Rauschen oder Kompressionsartefakte.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Blob count jump (fraction)</source>
        <translation>Sprung der Blobzahl (Anteil)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A frame&apos;s blob count jumps when it differs by more than this fraction from the frames around it (flicker, dropped frames).</source>
        <translation>Die Blobzahl eines Bildes springt, wenn sie um mehr als diesen Anteil von den umliegenden Bildern abweicht (Flackern, verlorene Bilder).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Jumping frames warning (fraction)</source>
        <translation>Warnung springende Bilder (Anteil)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when more than this fraction of a camera&apos;s frames have a jumping blob count.</source>
        <translation>Warnen, wenn mehr als dieser Anteil der Bilder einer Kamera eine springende Blobzahl hat.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Short track (points)</source>
        <translation>Kurze Spur (Punkte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tracks with fewer points than this are short.</source>
        <translation>Spuren mit weniger Punkten als diesen sind kurz.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Short tracks warning (fraction)</source>
        <translation>Warnung kurze Spuren (Anteil)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when more than this fraction of the tracks are short: the motion gate may be too tight, or the frame rate too low.</source>
        <translation>Warnen, wenn mehr als dieser Anteil der Spuren kurz ist: die Bewegungsschranke ist vielleicht zu eng oder die Bildrate zu niedrig.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Epipolar candidates warning</source>
        <translation>Warnung epipolare Kandidaten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when a blob has more than this many candidates in the other camera within the epipolar gate, on average: the gate may be too wide for the density.</source>
        <translation>Warnen, wenn ein Blob im Mittel mehr als so viele Kandidaten in der anderen Kamera innerhalb der Epipolarschranke hat: die Schranke ist für die Dichte vielleicht zu weit.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Unpaired blobs warning (fraction)</source>
        <translation>Warnung ungepaarte Blobs (Anteil)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warn when more than this fraction of the blobs have no partner within the epipolar gate: the calibration may not fit the images, or the gate is too tight.</source>
        <translation>Warnen, wenn mehr als dieser Anteil der Blobs keinen Partner innerhalb der Epipolarschranke hat: die Kalibrierung passt vielleicht nicht zu den Bildern, oder die Schranke ist zu eng.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Frames checked</source>
        <translation>Geprüfte Bilder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many frames the epipolar checks look at, spread over the recording.</source>
        <translation>Wie viele Bilder die epipolaren Prüfungen ansehen, über die Aufnahme verteilt.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Joint: the paper&apos;s method, which matches the two cameras and tracks in one step. The others are the baselines it is compared with, with their default settings: RT matches then tracks in 3D, TR tracks in each image then matches the tracks, TRS also cuts ambiguous 2D tracks and stitches the 3D pieces.</source>
        <translation>Gemeinsam: die Methode der Veröffentlichung, die die beiden Kameras in einem Schritt zuordnet und verfolgt. Die anderen sind die Vergleichsverfahren mit ihren Standardeinstellungen: RT ordnet zu und verfolgt dann in 3D, TR verfolgt in jedem Bild und ordnet dann die Spuren zu, TRS schneidet zusätzlich mehrdeutige 2D-Spuren und fügt die 3D-Stücke zusammen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>joint matching and tracking</source>
        <translation>gemeinsames Zuordnen und Verfolgen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RT: reconstruct, then track</source>
        <translation>RT: rekonstruieren, dann verfolgen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TR: track, then reconstruct</source>
        <translation>TR: verfolgen, dann rekonstruieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>TRS: track, reconstruct, stitch</source>
        <translation>TRS: verfolgen, rekonstruieren, zusammenfügen</translation>
    </message>
    <message>
        <location line="-416"/>
        <source>Motion model</source>
        <translation>Bewegungsmodell</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How an animal&apos;s next position is predicted. Smooth motion suits flying animals that keep their speed; nearest neighbour suits erratic motion. The image-plane models work when the calibration holds only the fundamental matrix.</source>
        <translation>Wie die nächste Position eines Tieres vorhergesagt wird. Glatte Bewegung passt zu fliegenden Tieren, die ihre Geschwindigkeit halten; nächster Nachbar passt zu sprunghafter Bewegung. Die Bildebenen-Modelle funktionieren, wenn die Kalibrierung nur die Fundamentalmatrix enthält.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>smooth motion, 3D (SM)</source>
        <translation>glatte Bewegung, 3D (SM)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nearest neighbour, 3D (NN)</source>
        <translation>nächster Nachbar, 3D (NN)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>smooth motion, image planes (IMSM)</source>
        <translation>glatte Bewegung, Bildebenen (IMSM)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nearest neighbour, image planes (IMNN)</source>
        <translation>nächster Nachbar, Bildebenen (IMNN)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gates</source>
        <translation>Schranken</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Epipolar gate (px)</source>
        <translation>Epipolarschranke (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far (in pixels) a blob may lie from the epipolar line of a blob in the other camera and still be paired with it (eps_e). Raise it for a less accurate calibration.</source>
        <translation>Wie weit (in Pixeln) ein Blob von der Epipolarlinie eines Blobs der anderen Kamera entfernt sein darf, um noch mit ihm gepaart zu werden (eps_e). Bei ungenauerer Kalibrierung erhöhen.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Motion gate</source>
        <translation>Bewegungsschranke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far an animal may move from its predicted position between two frames (eps_k), in world units (3D models) or pixels (image models). 0 = automatic, from the typical distance between blobs of consecutive frames.</source>
        <translation>Wie weit sich ein Tier zwischen zwei Frames von seiner vorhergesagten Position entfernen darf (eps_k), in Welteinheiten (3D-Modelle) oder Pixeln (Bildmodelle). 0 = automatisch, aus dem typischen Abstand zwischen Blobs aufeinanderfolgender Frames.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Automatic motion gate ratio</source>
        <translation>Verhältnis der automatischen Bewegungsschranke</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The automatic motion gate is this many times the typical frame-to-frame distance (r_k, above 1).</source>
        <translation>Die automatische Bewegungsschranke ist das so Vielfache des typischen Abstands von Frame zu Frame (r_k, größer als 1).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Estimation frames</source>
        <translation>Schätz-Frames</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frames read ahead to estimate the motion gate and the number of animals.</source>
        <translation>Frames, die vorab gelesen werden, um die Bewegungsschranke und die Zahl der Tiere zu schätzen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Appear/disappear penalty</source>
        <translation>Strafe für Erscheinen/Verschwinden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The cost of an animal appearing or vanishing, relative to the motion gate (eta / eps_k). Higher values keep tracks alive through short occlusions.</source>
        <translation>Die Kosten für das Erscheinen oder Verschwinden eines Tieres, relativ zur Bewegungsschranke (eta / eps_k). Höhere Werte halten Spuren über kurze Verdeckungen hinweg aufrecht.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cost weights</source>
        <translation>Kostengewichte</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Epipolar weight</source>
        <translation>Epipolargewicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of the stereo-matching error in the cost (alpha~).</source>
        <translation>Gewicht des Stereo-Matching-Fehlers in den Kosten (alpha~).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Unmatched blob weight</source>
        <translation>Gewicht ungepaarter Blobs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Penalty for a blob left without a partner in the other camera (beta1~).</source>
        <translation>Strafe für einen Blob ohne Partner in der anderen Kamera (beta1~).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Shared blob weight</source>
        <translation>Gewicht geteilter Blobs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Penalty for a blob used by more than one animal (beta2~).</source>
        <translation>Strafe für einen Blob, den mehr als ein Tier nutzt (beta2~).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Motion weight</source>
        <translation>Bewegungsgewicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of the motion prediction error in the cost (gamma~).</source>
        <translation>Gewicht des Bewegungsvorhersagefehlers in den Kosten (gamma~).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Match cost scale</source>
        <translation>Skala der Zuordnungskosten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale of the unmatched and shared blob penalties (phi_c).</source>
        <translation>Skala der Strafen für ungepaarte und geteilte Blobs (phi_c).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Animals (slots)</source>
        <translation>Tiere (Plätze)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many animals the search follows at most (N). 0 = estimated from the largest number of blobs seen in one image; it grows when needed.</source>
        <translation>Wie viele Tiere die Suche höchstens verfolgt (N). 0 = geschätzt aus der größten Zahl von Blobs in einem Bild; wächst bei Bedarf.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Slot margin (relative)</source>
        <translation>Platzreserve (relativ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extra slots on top of the estimate, as a fraction of it.</source>
        <translation>Zusätzliche Plätze über der Schätzung, als Anteil davon.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Slot margin</source>
        <translation>Platzreserve</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Extra slots on top of the estimate.</source>
        <translation>Zusätzliche Plätze über der Schätzung.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Assignments per hypothesis</source>
        <translation>Zuordnungen pro Hypothese</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many ways of continuing each hypothesis are tried per frame (K). More is slower and more thorough.</source>
        <translation>Wie viele Fortsetzungen jeder Hypothese pro Frame versucht werden (K). Mehr ist langsamer und gründlicher.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Recompositions</source>
        <translation>Neuzusammensetzungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many ways of starting new tracks from unmatched blobs are tried per assignment (K&apos;).</source>
        <translation>Wie viele Möglichkeiten, aus ungepaarten Blobs neue Spuren zu beginnen, pro Zuordnung versucht werden (K&apos;).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Hypotheses kept</source>
        <translation>Behaltene Hypothesen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many competing hypotheses are kept per frame (K~). More is slower and recovers better from mistakes.</source>
        <translation>Wie viele konkurrierende Hypothesen pro Frame behalten werden (K~). Mehr ist langsamer und erholt sich besser von Fehlern.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Hypotheses at the first frame</source>
        <translation>Hypothesen im ersten Frame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many left-right pairings are tried at the first frame.</source>
        <translation>Wie viele Links-rechts-Paarungen im ersten Frame versucht werden.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Backward start (frames)</source>
        <translation>Rückwärtsstart (Frames)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first frame&apos;s left-right matches are chosen by solving this many frames backwards in time, so that the objects&apos; motion decides them and not only the epipolar lines. 0 = the paper&apos;s start (the best epipolar matches).</source>
        <translation>Die Links-rechts-Zuordnungen des ersten Frames werden gewählt, indem so viele Frames rückwärts in der Zeit gelöst werden, sodass die Bewegung der Objekte sie bestimmt und nicht nur die Epipolarlinien. 0 = der Start des Artikels (die besten epipolaren Zuordnungen).</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Decision delay (frames)</source>
        <translation>Entscheidungsverzögerung (Frames)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A frame is decided at the latest this many frames later (L); earlier when all hypotheses agree. Longer delays fix more mistakes and use more memory.</source>
        <translation>Ein Frame wird spätestens so viele Frames später entschieden (L); früher, wenn alle Hypothesen übereinstimmen. Längere Verzögerungen beheben mehr Fehler und brauchen mehr Speicher.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Refinement depth (frames)</source>
        <translation>Verfeinerungstiefe (Frames)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decided frames revisited for each new frame, to undo local mistakes (swapped blobs, switched identities, ghost tracks). 0 = the paper&apos;s plain search.</source>
        <translation>Bereits entschiedene Frames, die für jeden neuen Frame erneut geprüft werden, um lokale Fehler rückgängig zu machen (vertauschte Blobs, gewechselte Identitäten, Geisterspuren). 0 = die einfache Suche des Artikels.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Refinement hold (frames)</source>
        <translation>Verfeinerungspuffer (Frames)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frames kept after their last revisit before they are written, so that a short ghost track can still be removed whole. Longer uses more memory.</source>
        <translation>Frames, die nach ihrer letzten Prüfung noch zurückgehalten werden, bevor sie geschrieben werden, damit eine kurze Geisterspur noch ganz entfernt werden kann. Länger braucht mehr Speicher.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Tracks out</source>
        <translation>Ausgegebene Spuren</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Smooth 3D positions</source>
        <translation>3D-Positionen glätten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reduces triangulation noise by smoothing each track&apos;s 3D positions as much as its own noise calls for (accurate tracks are left as they are). Image positions stay the blobs&apos;.</source>
        <translation>Verringert das Triangulationsrauschen, indem die 3D-Positionen jeder Spur so stark geglättet werden, wie ihr eigenes Rauschen es verlangt (genaue Spuren bleiben unverändert). Die Bildpositionen bleiben die der Blobs.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Join gaps up to (frames)</source>
        <translation>Lücken verbinden bis (Frames)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joins a track that ends with one that starts at most this many frames later when both continue each other&apos;s motion; the missing frames are interpolated and flagged. -1 = never join (joins give more complete tracks, and a wrong join makes both pieces wrong).</source>
        <translation>Verbindet eine endende Spur mit einer, die höchstens so viele Frames später beginnt, wenn beide die Bewegung der anderen fortsetzen; die fehlenden Frames werden interpoliert und markiert. -1 = nie verbinden (Verbindungen ergeben vollständigere Spuren, und eine falsche Verbindung macht beide Teile falsch).</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Join tolerance</source>
        <translation>Verbindungstoleranz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How far the two pieces&apos; extrapolations may disagree per frame of the gap, relative to the motion threshold.</source>
        <translation>Wie weit die Extrapolationen der beiden Teile pro Frame der Lücke voneinander abweichen dürfen, relativ zur Bewegungsschwelle.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Join only tracks of at least (points)</source>
        <translation>Nur Spuren verbinden ab (Punkte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Short pieces are mostly ghosts and their velocity is unreliable.</source>
        <translation>Kurze Stücke sind meist Geister, und ihre Geschwindigkeit ist unzuverlässig.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Join may drop end points</source>
        <translation>Verbindung darf Endpunkte verwerfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>When an animal is lost in one camera, its last point before the gap is often a wrong pairing. A join may drop this many points at each end and fill them like the gap.</source>
        <translation>Verliert eine Kamera ein Tier, ist sein letzter Punkt vor der Lücke oft eine falsche Zuordnung. Eine Verbindung darf an jedem Ende so viele Punkte verwerfen und sie wie die Lücke füllen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Join only when unambiguous (ratio)</source>
        <translation>Nur eindeutig verbinden (Verhältnis)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A join is made only when it fits this many times better than any other track that could continue there.</source>
        <translation>Eine Verbindung wird nur gemacht, wenn sie so viel Mal besser passt als jede andere Spur, die dort fortsetzen könnte.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shared blobs</source>
        <translation>Geteilte Blobs</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Blobs shared by animals</source>
        <translation>Von Tieren geteilte Blobs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Which blobs may stand for two animals at once: any (the paper; penalized), only those the detector marked merged, or none.</source>
        <translation>Welche Blobs für zwei Tiere zugleich stehen dürfen: jeder (wie in der Veröffentlichung; mit Strafe), nur die vom Detektor als verschmolzen markierten, oder keiner.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>any blob, penalized</source>
        <translation>jeder Blob, mit Strafe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>only merged blobs</source>
        <translation>nur verschmolzene Blobs</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Merged blob margin (px)</source>
        <translation>Spielraum verschmolzener Blobs (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A blob the detector marked merged lies up to this far from the animals it stands for: its pairings get this much more room on the epipolar line. 0 = as any blob.</source>
        <translation>Ein vom Detektor als verschmolzen markierter Blob liegt bis zu so weit von den Tieren entfernt, für die er steht: seine Paarungen erhalten so viel mehr Spielraum auf der Epipolarlinie. 0 = wie jeder Blob.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Sharing price</source>
        <translation>Teilungspreis</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steers the proposals towards one animal per blob; 0 = the paper&apos;s plain assignment.</source>
        <translation>Lenkt die Vorschläge zu einem Tier pro Blob; 0 = die einfache Zuordnung der Veröffentlichung.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Pricing rounds</source>
        <translation>Preisrunden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How often the proposals are re-solved with raised prices for shared blobs.</source>
        <translation>Wie oft die Vorschläge mit erhöhten Preisen für geteilte Blobs neu gelöst werden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Performance</source>
        <translation>Leistung</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Threads</source>
        <translation>Threads</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Worker threads; 0 = all cores. The result is the same for any number.</source>
        <translation>Arbeits-Threads; 0 = alle Kerne. Das Ergebnis ist bei jeder Anzahl gleich.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationReportPage</name>
    <message>
        <location filename="../app/calibration_report_page.cc" line="+68"/>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How well the model fits the corners, per camera and per view, and how well it predicts views it was not fitted to.</source>
        <translation>Wie gut das Modell die Ecken trifft, je Kamera und je Ansicht, und wie gut es Ansichten vorhersagt, an die es nicht angepasst wurde.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Reprojection error per view</source>
        <translation>Rückprojektionsfehler je Ansicht</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Frame</source>
        <translation>Frame</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Use</source>
        <translation>Verwendung</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left (px)</source>
        <translation>Links (px)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right (px)</source>
        <translation>Rechts (px)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stereo (px)</source>
        <translation>Stereo (px)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+196"/>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <location line="-184"/>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Use it in the current project</source>
        <translation>Im aktuellen Projekt &amp;verwenden</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Chec&amp;k Scale...</source>
        <translation>&amp;Maßstab prüfen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Click two points a known distance apart in both images and compare the measured distance with the true one.</source>
        <translation>Zwei Punkte mit bekanntem Abstand in beiden Bildern anklicken und den gemessenen Abstand mit dem wahren vergleichen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save the rig as:</source>
        <translation>Kamera-Rig speichern unter:</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Save Rig</source>
        <translation>Kamera-Rig speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rig (*.yml *.yaml *.xml *.json)</source>
        <translation>Kamera-Rig (*.yml *.yaml *.xml *.json)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Calibrating...</source>
        <translation>Kalibrierung läuft...</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The calibration was cancelled. Go back to change the views or the options, and come here again to calibrate.</source>
        <translation>Die Kalibrierung wurde abgebrochen. Gehen Sie zurück, um die Ansichten oder die Optionen zu ändern, und kommen Sie dann wieder hierher, um zu kalibrieren.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b&gt;The calibration failed.&lt;/b&gt;&lt;br&gt;%1</source>
        <translation>&lt;b&gt;Die Kalibrierung ist fehlgeschlagen.&lt;/b&gt;&lt;br&gt;%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Left camera</source>
        <translation>Linke Kamera</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <source>RMS %1 px over %2 views; focal length %3 px</source>
        <translation>RMS %1 px über %2 Ansichten; Brennweite %3 px</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right camera</source>
        <translation>Rechte Kamera</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stereo pair</source>
        <translation>Stereopaar</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS %1 px over %2 views; baseline %3 %4</source>
        <translation>RMS %1 px über %2 Ansichten; Basislinie %3 %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Held-out views</source>
        <translation>Zurückgehaltene Ansichten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 views, %2 corner pairs: epipolar distance mean %3 px, median %4 px, max %5 px; board length error mean %6 %, max %7 %</source>
        <translation>%1 Ansichten, %2 Eckenpaare: epipolarer Abstand Mittel %3 px, Median %4 px, max. %5 px; Längenfehler am Kalibriermuster Mittel %6 %, max. %7 %</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Left</source>
        <translation>Linke Kamera</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Right</source>
        <translation>Rechte Kamera</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stereo</source>
        <translation>Stereo</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>RMS error (px)</source>
        <translation>RMS-Fehler (px)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>This rig does not fit the images of the open project, so it will not be used there: %1</source>
        <translation>Dieses Rig passt nicht zu den Bildern des geöffneten Projekts und wird dort deshalb nicht verwendet: %1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationSourcesPage</name>
    <message>
        <location filename="../app/calibration_sources_page.cc" line="+57"/>
        <source>Recordings and board</source>
        <translation>Aufnahmen und Kalibriermuster</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Two synchronized videos or image folders of a calibration board, moved and tilted through the volume where the animals fly.</source>
        <translation>Zwei synchronisierte Videos oder Bildordner eines Kalibriermusters, das durch das Volumen bewegt und gekippt wird, in dem die Tiere fliegen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Left camera:</source>
        <translation>&amp;Linke Kamera:</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left Camera Recording</source>
        <translation>Aufnahme der linken Kamera</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Right camera:</source>
        <translation>&amp;Rechte Kamera:</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right Camera Recording</source>
        <translation>Aufnahme der rechten Kamera</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Chessboard</source>
        <translation>Schachbrett</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circle grid</source>
        <translation>Kreisraster</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Asymmetric circle grid</source>
        <translation>Asymmetrisches Kreisraster</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Pattern:</source>
        <translation>&amp;Muster:</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Inner corners per row and per column (for circle grids: circles). A chessboard of 10 × 7 squares has 9 × 6 inner corners.</source>
        <translation>Innere Ecken pro Zeile und pro Spalte (bei Kreisrastern: Kreise). Ein Schachbrett mit 10 × 7 Feldern hat 9 × 6 innere Ecken.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Board &amp;size:</source>
        <translation>Muster&amp;größe:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The distance between neighbouring corners (or circle centres), measured on the printed board. It fixes the scale of the rig.</source>
        <translation>Der Abstand benachbarter Ecken (oder Kreismittelpunkte), gemessen am gedruckten Kalibriermuster. Er legt den Maßstab des Kamera-Rigs fest.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>S&amp;quare size:</source>
        <translation>&amp;Feldgröße:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Automatic (about 60 frames)</source>
        <translation>Automatisch (etwa 60 Frames)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Look at every k-th frame. Neighbouring video frames show nearly the same board pose and add little.</source>
        <translation>Jeden k-ten Frame untersuchen. Benachbarte Video-Frames zeigen das Kalibriermuster in fast derselben Lage und bringen wenig.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use every &amp;k-th frame:</source>
        <translation>Jeden &amp;k-ten Frame verwenden:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The end</source>
        <translation>Ende</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Frames:</source>
        <translation>Fr&amp;ames:</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A video file or a folder of numbered images</source>
        <translation>Eine Videodatei oder ein Ordner mit nummerierten Bildern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse</source>
        <translation>Durchsuchen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Video File...</source>
        <translation>Videodatei...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Videos (*.avi *.mp4 *.mkv *.mov);;All (*)</source>
        <translation>Videos (*.avi *.mp4 *.mkv *.mov);;Alle (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Image Folder...</source>
        <translation>Bildordner...</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Check the board</source>
        <translation>Kalibriermuster prüfen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Could not open the recording</source>
        <translation>Aufnahme konnte nicht geöffnet werden</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationViewsPage</name>
    <message>
        <location filename="../app/calibration_views_page.cc" line="+60"/>
        <source>Views</source>
        <translation>Ansichten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The frames where the board was found. Uncheck a view to leave it out; select one to see its corners, numbered from the red one.</source>
        <translation>Die Frames, in denen das Kalibriermuster gefunden wurde. Entfernen Sie das Häkchen einer Ansicht, um sie auszulassen; wählen Sie eine aus, um ihre Ecken zu sehen, nummeriert ab der roten.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cancel Search</source>
        <translation>Suche abbrechen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Use</source>
        <translation>Verwenden</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frame</source>
        <translation>Frame</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+1"/>
        <source>Select a view</source>
        <translation>Wählen Sie eine Ansicht</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Calibration options</source>
        <translation>Kalibrieroptionen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The left camera</source>
        <translation>Die linke Kamera</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The board in the selected view</source>
        <translation>Das Kalibriermuster der ausgewählten Ansicht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where the rig&apos;s origin and axes are: the left camera&apos;s centre and axes, or the first board corner of the selected view.</source>
        <translation>Wo Ursprung und Achsen des Kamera-Rigs liegen: Zentrum und Achsen der linken Kamera oder die erste Ecke des Kalibriermusters der ausgewählten Ansicht.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;World frame:</source>
        <translation>Welt&amp;koordinatensystem:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The board&apos;s plane is the floor (z up toward the cameras)</source>
        <translation>Die Ebene des Kalibriermusters ist der Boden (z nach oben, zu den Kameras hin)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A view whose error is this many times the median is left out and the cameras are calibrated again.</source>
        <translation>Eine Ansicht, deren Fehler das so Vielfache des Medians beträgt, wird ausgelassen, und die Kameras werden erneut kalibriert.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Outlier factor:</source>
        <translation>&amp;Ausreißerfaktor:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Fewest views:</source>
        <translation>&amp;Mindestzahl an Ansichten:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit the third radial distortion term (wide-angle lenses)</source>
        <translation>Dritten radialen Verzeichnungsterm mitschätzen (Weitwinkelobjektive)</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Looking for the board in both recordings...</source>
        <translation>Kalibriermuster wird in beiden Aufnahmen gesucht...</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>&lt;b&gt;The search failed.&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Die Suche ist fehlgeschlagen.&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>(Search stopped: only the frames looked at so far are listed.)</source>
        <translation>(Suche angehalten: Nur die bisher untersuchten Frames sind aufgeführt.)</translation>
    </message>
    <message>
        <location line="+19"/>
        <location line="+1"/>
        <source>found</source>
        <translation>gefunden</translation>
    </message>
    <message>
        <location line="-1"/>
        <location line="+1"/>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message numerus="yes">
        <location line="+51"/>
        <source>%n frame(s) looked at; the board was found in %1 left and %2 right; in use: %3 with the board in both cameras.</source>
        <translation>
            <numerusform>%n Frame untersucht; Kalibriermuster links in %1 und rechts in %2 gefunden; in Verwendung: %3 mit dem Muster in beiden Kameras.</numerusform>
            <numerusform>%n Frames untersucht; Kalibriermuster links in %1 und rechts in %2 gefunden; in Verwendung: %3 mit dem Muster in beiden Kameras.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>At least %1 are needed: check the board size (inner corners) or use more frames.</source>
        <translation>Mindestens %1 sind nötig: Prüfen Sie die Mustergröße (innere Ecken) oder verwenden Sie mehr Frames.</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Choose the board view</source>
        <translation>Ansicht des Kalibriermusters wählen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a view whose board the left camera saw: its board becomes the world frame.</source>
        <translation>Wählen Sie eine Ansicht, in der die linke Kamera das Kalibriermuster gesehen hat: Dieses Muster wird zum Weltkoordinatensystem.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::CalibrationWizard</name>
    <message>
        <location filename="../app/calibration_wizard.cc" line="+66"/>
        <source>used</source>
        <translation>verwendet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>held out for the check</source>
        <translation>für die Prüfung zurückgehalten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>excluded</source>
        <translation>ausgeschlossen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>board not found</source>
        <translation>Kalibriermuster nicht gefunden</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>left outlier</source>
        <translation>Ausreißer links</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>right outlier</source>
        <translation>Ausreißer rechts</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stereo outlier</source>
        <translation>Stereo-Ausreißer</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Finding the board</source>
        <translation>Kalibriermuster wird gesucht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibrating</source>
        <translation>Kalibrierung läuft</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: %2 of %3</source>
        <translation>%1: %2 von %3</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Calibrate Cameras</source>
        <translation>Kameras kalibrieren</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Save Rig</source>
        <translation>Kamera-Rig &amp;speichern</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Could not save the rig</source>
        <translation>Kamera-Rig konnte nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The rig could not be written; the calibration is kept, so you can choose another file.

%1</source>
        <translation>Das Kamera-Rig konnte nicht geschrieben werden; die Kalibrierung bleibt erhalten, Sie können also eine andere Datei wählen.

%1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Discard the calibration?</source>
        <translation>Kalibrierung verwerfen?</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The calibration has not been saved. Close the wizard and discard it?</source>
        <translation>Die Kalibrierung wurde nicht gespeichert. Den Assistenten schließen und sie verwerfen?</translation>
    </message>
</context>
<context>
    <name>swarmtrack::Document</name>
    <message>
        <location filename="../widgets/document/document.cc" line="+85"/>
        <source>The project is read-only: its calibration does not fit its images.

%1

Open a calibration that fits (File &gt; Open Calibration) to edit, import or run.</source>
        <translation>Das Projekt ist schreibgeschützt: Seine Kalibrierung passt nicht zu seinen Bildern.

%1

Öffnen Sie eine passende Kalibrierung (Datei &gt; Kalibrierung öffnen), um zu bearbeiten, zu importieren oder zu rechnen.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::EditActions</name>
    <message>
        <location filename="../app/edit_actions.cc" line="+117"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;geöffnet&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo History</source>
        <translation>Bearbeitungsverlauf</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Undo &amp;History</source>
        <translation>Bearbeitungs&amp;verlauf</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>T&amp;racks</source>
        <translation>S&amp;puren</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Split at Current Frame</source>
        <translation>Am aktuellen Frame &amp;teilen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cut the selected track before the current frame into two tracks</source>
        <translation>Die ausgewählte Spur vor dem aktuellen Frame in zwei Spuren teilen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Merge...</source>
        <translation>&amp;Zusammenführen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Join the two selected tracks into one</source>
        <translation>Die zwei ausgewählten Spuren zu einer zusammenführen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>S&amp;wap Identities from Current Frame</source>
        <translation>Identitäten ab aktuellem Frame t&amp;auschen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exchange the two selected tracks from the current frame on (fixes an identity switch)</source>
        <translation>Die zwei ausgewählten Spuren ab dem aktuellen Frame vertauschen (behebt einen Identitätswechsel)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Relabel...</source>
        <translation>&amp;Umbenennen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Give the selected track a new id or a label</source>
        <translation>Der ausgewählten Spur eine neue ID oder einen Namen geben</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mark &amp;Verified</source>
        <translation>Als geprüft mar&amp;kieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Mark the selected tracks as checked by a person (again: unverified); re-runs keep verified tracks</source>
        <translation>Die ausgewählten Spuren als von einem Menschen geprüft markieren (erneut: ungeprüft); neue Läufe behalten geprüfte Spuren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Interpolate Gap</source>
        <translation>Lücke &amp;interpolieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fill the selected track&apos;s gap around the current frame with the chosen method</source>
        <translation>Die Lücke der ausgewählten Spur um den aktuellen Frame mit der gewählten Methode füllen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Interpolation Me&amp;thod</source>
        <translation>Interpolations&amp;methode</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Linear</source>
        <translation>&amp;Linear</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Cubic (Catmull-Rom)</source>
        <translation>&amp;Kubisch (Catmull-Rom)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Natural Cubic Spline</source>
        <translation>&amp;Natürlicher kubischer Spline</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+97"/>
        <source>&amp;Delete Track</source>
        <translation>Spur &amp;löschen</translation>
    </message>
    <message>
        <location line="-95"/>
        <source>Delete &amp;Points in Range...</source>
        <translation>&amp;Punkte im Bereich löschen...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Add Point</source>
        <translation>Punkt &amp;hinzufügen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Click the object in the left view, then on its epipolar curve in the right view</source>
        <translation>Das Objekt in der linken Ansicht anklicken, dann auf seiner Epipolarkurve in der rechten Ansicht</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Ground-Truth Mode</source>
        <translation>&amp;Ground-Truth-Modus</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Click left, then right: the point is added and the frame advances</source>
        <translation>Links, dann rechts klicken: Der Punkt wird hinzugefügt und der Frame rückt vor</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;New Track</source>
        <translation>&amp;Neue Spur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The next point you add starts a new track</source>
        <translation>Der nächste hinzugefügte Punkt beginnt eine neue Spur</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Go T&amp;o</source>
        <translation>G&amp;ehe zu</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Next Frame</source>
        <translation>Nächster Frame</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Previous Frame</source>
        <translation>Vorheriger Frame</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Next Track</source>
        <translation>Nächste Spur</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Previous Track</source>
        <translation>Vorherige Spur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start of Selected Track</source>
        <translation>Anfang der ausgewählten Spur</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>End of Selected Track</source>
        <translation>Ende der ausgewählten Spur</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message numerus="yes">
        <location line="+42"/>
        <source>&amp;Delete %n Tracks</source>
        <translation>
            <numerusform>%n Spur &amp;löschen</numerusform>
            <numerusform>%n Spuren &amp;löschen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Split needs one selected track that goes on at the current frame.</source>
        <translation>Teilen braucht eine ausgewählte Spur, die beim aktuellen Bild weitergeht.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge needs two selected tracks.</source>
        <translation>Zusammenführen braucht zwei ausgewählte Spuren.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Swap needs two selected tracks, one of them still present at the current frame.</source>
        <translation>Tauschen braucht zwei ausgewählte Spuren, von denen eine beim aktuellen Bild noch vorhanden ist.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Relabel needs one selected track.</source>
        <translation>Umbenennen braucht eine ausgewählte Spur.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select the tracks to delete first.</source>
        <translation>Wählen Sie zuerst die zu löschenden Spuren aus.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete Points needs one selected track.</source>
        <translation>Punkte löschen braucht eine ausgewählte Spur.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select the tracks to verify first.</source>
        <translation>Wählen Sie zuerst die zu prüfenden Spuren aus.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Interpolate needs one selected track with a gap at the current frame.</source>
        <translation>Interpolieren braucht eine ausgewählte Spur mit einer Lücke beim aktuellen Bild.</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Edit refused</source>
        <translation>Bearbeitung abgelehnt</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Split track %1 at frame %2</source>
        <translation>Spur %1 an Frame %2 teilen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Merge track %1 into track %2</source>
        <translation>Spur %1 in Spur %2 zusammenführen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Swap tracks %1 and %2 from frame %3</source>
        <translation>Spuren %1 und %2 ab Frame %3 tauschen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Relabel track %1 as %2</source>
        <translation>Spur %1 in %2 umbenennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Relabel track %1</source>
        <translation>Spur %1 umbenennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> &apos;%1&apos;</source>
        <translation> „%1“</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Delete Verified Tracks</source>
        <translation>Geprüfte Spuren löschen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Track %1 is verified: a person checked it.</source>
        <translation>Spur %1 ist geprüft: ein Mensch hat sie kontrolliert.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n of the selected tracks are verified: a person checked them.</source>
        <translation>
            <numerusform>%n der ausgewählten Spuren ist geprüft: ein Mensch hat sie kontrolliert.</numerusform>
            <numerusform>%n der ausgewählten Spuren sind geprüft: ein Mensch hat sie kontrolliert.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Delete anyway? Edit &gt; Undo brings them back.</source>
        <translation>Trotzdem löschen? Bearbeiten &gt; Rückgängig holt sie zurück.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Nothing was deleted.</source>
        <translation>Es wurde nichts gelöscht.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Delete track %1</source>
        <translation>Spur %1 löschen</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Delete %n tracks</source>
        <translation>
            <numerusform>%n Spur löschen</numerusform>
            <numerusform>%n Spuren löschen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Delete frames %1-%2 of track %3</source>
        <translation>Frames %1–%2 von Spur %3 löschen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1</source>
        <translation>Spur %1</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n tracks</source>
        <translation>
            <numerusform>%n Spur</numerusform>
            <numerusform>%n Spuren</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Verify %1</source>
        <translation>%1 als geprüft markieren</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Unverify %1</source>
        <translation>Prüfung von %1 aufheben</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>linear</source>
        <translation>linear</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>cubic</source>
        <translation>kubisch</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Interpolate the gap of track %1 at frame %2 (%3)</source>
        <translation>Lücke von Spur %1 an Frame %2 interpolieren (%3)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Merge Tracks</source>
        <translation>Spuren zusammenführen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge track %1 into track %2 (the result keeps id %2).
Where both have a point:</source>
        <translation>Spur %1 in Spur %2 zusammenführen (das Ergebnis behält die ID %2).
Wo beide einen Punkt haben:</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+1"/>
        <source>Keep track %1&apos;s point</source>
        <translation>Punkt von Spur %1 behalten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Average the two (3D mean, re-projected)</source>
        <translation>Beide mitteln (3D-Mittel, neu projiziert)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Join the gap between them by interpolation</source>
        <translation>Lücke dazwischen durch Interpolation &amp;schließen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Linear</source>
        <translation>Linear</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cubic (Catmull-Rom)</source>
        <translation>Kubisch (Catmull-Rom)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Natural cubic spline</source>
        <translation>Natürlicher kubischer Spline</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Relabel Track %1</source>
        <translation>Spur %1 umbenennen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Id:</source>
        <translation>&amp;ID:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>free text, e.g. a category</source>
        <translation>freier Text, z. B. eine Kategorie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Label:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Track %1 already exists: choose a free id (next free: %2).</source>
        <translation>Spur %1 existiert bereits: Wählen Sie eine freie ID (nächste freie: %2).</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Delete Points of Track %1</source>
        <translation>Punkte von Spur %1 löschen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;From frame:</source>
        <translation>&amp;Von Frame:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;To frame:</source>
        <translation>&amp;Bis Frame:</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Track %1 (frames %2-%3)</source>
        <translation>Spur %1 (Frames %2–%3)</translation>
    </message>
    <message>
        <location line="+26"/>
        <source> or </source>
        <translation> oder </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Filter</source>
        <translation>Filter</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Drag a track&apos;s marker: correct the point (re-triangulated, snaps to a detection)</source>
        <translation>Spurmarkierung ziehen: Punkt korrigieren (neu trianguliert, rastet an einer Detektion ein)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left drag</source>
        <translation>Ziehen mit linker Maustaste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a marker without snapping</source>
        <translation>Markierung ohne Einrasten ziehen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shift+Left drag</source>
        <translation>Umschalt+Ziehen mit linker Maustaste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a track / add it to the selection</source>
        <translation>Spur auswählen / zur Auswahl hinzufügen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Click / Ctrl+Click</source>
        <translation>Klick / Strg+Klick</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pan / zoom the image</source>
        <translation>Bild verschieben / zoomen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Drag off the markers / Wheel</source>
        <translation>Neben den Markierungen ziehen / Mausrad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adding a point: take back the left click</source>
        <translation>Punkt hinzufügen: linken Klick zurücknehmen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Right click</source>
        <translation>Rechtsklick</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Menu</source>
        <translation>Menü</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Command</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shortcut</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Image views</source>
        <translation>Bildansichten</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ErrorText</name>
    <message>
        <location filename="../widgets/document/error_text.cc" line="+11"/>
        <source>A value or an option is not valid.</source>
        <translation>Ein Wert oder eine Option ist ungültig.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file does not exist or cannot be opened.</source>
        <translation>Die Datei existiert nicht oder kann nicht geöffnet werden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file is not in the expected format.</source>
        <translation>Die Datei hat nicht das erwartete Format.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file is readable, but its content is not valid.</source>
        <translation>Die Datei ist lesbar, aber ihr Inhalt ist ungültig.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file was written by a newer version of SwarmTrack.</source>
        <translation>Die Datei wurde von einer neueren SwarmTrack-Version geschrieben.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reading or writing the file failed.</source>
        <translation>Lesen oder Schreiben der Datei ist fehlgeschlagen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The operation was cancelled.</source>
        <translation>Der Vorgang wurde abgebrochen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SwarmTrack hit an internal error. Please report it.</source>
        <translation>In SwarmTrack ist ein interner Fehler aufgetreten. Bitte melden Sie ihn.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>An unknown error occurred.</source>
        <translation>Ein unbekannter Fehler ist aufgetreten.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>line %1</source>
        <translation>Zeile %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>field “%1”</source>
        <comment>a key of a YAML/JSON file or a CSV column</comment>
        <translation>Feld „%1“</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, </source>
        <comment>between parts of a location</comment>
        <translation>, </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Location: %1</source>
        <translation>Ort: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Details: %1</source>
        <translation>Details: %1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::EvaluationPanel</name>
    <message>
        <location filename="../widgets/panels/evaluation_panel.cc" line="+349"/>
        <source>Load Ground Truth...</source>
        <translation>Ground Truth laden...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Automatic</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>World (3D)</source>
        <translation>Welt (3D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Images (2D)</source>
        <translation>Bilder (2D)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where distances are measured; automatic uses 3D when every point has a position</source>
        <translation>Wo Abstände gemessen werden; automatisch nutzt 3D, wenn jeder Punkt eine Position hat</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>A track point within this 3D distance of a truth point matches it</source>
        <translation>Ein Spurpunkt innerhalb dieses 3D-Abstands zu einem Ground-Truth-Punkt gilt als Treffer</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The match threshold in both images, for image space</source>
        <translation>Die Trefferschwelle in beiden Bildern, für den Bildraum</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Space:</source>
        <translation>Raum:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>kappa:</source>
        <translation>kappa:</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Only tracks with errors</source>
        <translation>Nur Spuren mit Fehlern</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>No ground truth: load one to evaluate the tracks.</source>
        <translation>Keine Ground Truth: Laden Sie eine, um die Spuren zu bewerten.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No tracks to evaluate.</source>
        <translation>Keine Spuren zu bewerten.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Evaluating...</source>
        <translation>Wird bewertet...</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Could not evaluate: %1</source>
        <translation>Bewertung nicht möglich: %1</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>CT</source>
        <translation>CT</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correctness (CT): the share of the ground truth&apos;s frames that correct tracks hold (L_c / L_g). A track is correct when it stays within kappa of one object on every frame.</source>
        <translation>Korrektheit (CT): der Anteil der Frames der Ground Truth, die korrekte Spuren abdecken (L_c / L_g). Eine Spur ist korrekt, wenn sie in jedem Frame innerhalb von kappa eines Objekts bleibt.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Completeness (CP): the share of objects followed by one complete track, that is a correct track on exactly the object&apos;s frames (n_c / n_g).</source>
        <translation>Vollständigkeit (CP): der Anteil der Objekte, denen eine vollständige Spur folgt, also eine korrekte Spur genau in den Frames des Objekts (n_c / n_g).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Precision (PR): the share of all track frames that belong to correct tracks (L_c / L_r). Switches, stray points, duplicates and ghosts lower it.</source>
        <translation>Präzision (PR): der Anteil aller Spur-Frames, die zu korrekten Spuren gehören (L_c / L_r). Wechsel, abweichende Punkte, Duplikate und Phantome senken sie.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Multiple-object tracking accuracy (CLEAR-MOT): 1 - (missed object points + track points on no object + identity switches) / object points. 100 % is perfect; it can drop below 0.</source>
        <translation>Mehrobjekt-Tracking-Genauigkeit (CLEAR-MOT): 1 - (verpasste Objektpunkte + Spurpunkte ohne Objekt + Identitätswechsel) / Objektpunkte. 100 % ist perfekt; sie kann unter 0 fallen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Identity F1: how much of the time each object keeps one track, after the best one-to-one pairing of tracks and objects (2 IDTP / (L_g + L_r)).</source>
        <translation>Identitäts-F1: wie lange jedes Objekt eine Spur behält, nach der besten Eins-zu-eins-Zuordnung von Spuren und Objekten (2 IDTP / (L_g + L_r)).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Identity switches: an object followed by another track than at its last match</source>
        <translation>Identitätswechsel: einem Objekt folgt eine andere Spur als bei seiner letzten Zuordnung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fragmentations: an object that was followed, lost, then followed again</source>
        <translation>Fragmentierungen: ein Objekt, dem gefolgt wurde, das verloren und dann wieder verfolgt wurde</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>False positives: track points near no object</source>
        <translation>Falsch-Positive: Spurpunkte bei keinem Objekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Misses (false negatives): object points near no track</source>
        <translation>Verpasste (Falsch-Negative): Objektpunkte bei keiner Spur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multiple-object tracking precision (CLEAR-MOT): the mean distance between the matched track points and their objects; lower is better, at most kappa.</source>
        <translation>Mehrobjekt-Tracking-Präzision (CLEAR-MOT): der mittlere Abstand der zugeordneten Spurpunkte zu ihren Objekten; kleiner ist besser, höchstens kappa.</translation>
    </message>
    <message numerus="yes">
        <location line="+163"/>
        <source>%n track(s). On one object throughout: %1 · on part of one: %2 · duplicates: %3 · switches or stray points: %4 · ghosts: %5. Objects in the ground truth: %6.</source>
        <translation>
            <numerusform>%n Spur. Durchgehend auf einem Objekt: %1 · auf einem Teil eines Objekts: %2 · Duplikate: %3 · Wechsel oder abweichende Punkte: %4 · Phantome: %5. Objekte in der Ground Truth: %6.</numerusform>
            <numerusform>%n Spuren. Durchgehend auf einem Objekt: %1 · auf einem Teil eines Objekts: %2 · Duplikate: %3 · Wechsel oder abweichende Punkte: %4 · Phantome: %5. Objekte in der Ground Truth: %6.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>In the paper&apos;s terms: %1 complete, %2 correct but not complete, %3 duplicate and %4 false tracks.</source>
        <translation>In den Begriffen des Artikels: %1 vollständige, %2 korrekte, aber nicht vollständige, %3 doppelte und %4 falsche Spuren.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Evaluated in %1 s, kappa %2 (%3). Click a track to see where it goes wrong.</source>
        <translation>In %1 s ausgewertet, kappa %2 (%3). Eine Spur anklicken, um zu sehen, wo sie falsch wird.</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>CP</source>
        <translation>CP</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PR</source>
        <translation>PR</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MOTA</source>
        <translation>MOTA</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>IDF1</source>
        <translation>IDF1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ID switches</source>
        <translation>ID-Wechsel</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fragments</source>
        <translation>Fragmente</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>False pos.</source>
        <translation>Falsch-pos.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Misses</source>
        <translation>Verfehlt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MOTP</source>
        <translation>MOTP</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>The figures keep the last valid options: %1</source>
        <translation>Die Werte beruhen auf den letzten gültigen Optionen: %1</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Could not load the ground truth: %1</source>
        <translation>Ground Truth konnte nicht geladen werden: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Could not load the ground truth</source>
        <translation>Ground Truth konnte nicht geladen werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not load the ground truth from
%1

%2

Nothing was changed.</source>
        <translation>Die Ground Truth konnte nicht geladen werden aus
%1

%2

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Load Ground Truth</source>
        <translation>Ground Truth laden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tracks CSV (*.csv);;All (*)</source>
        <translation>Spuren-CSV (*.csv);;Alle (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Ground truth: none</source>
        <translation>Ground Truth: keine</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>Ground truth: %n track(s)</source>
        <translation>
            <numerusform>Ground Truth: %n Spur</numerusform>
            <numerusform>Ground Truth: %n Spuren</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>Ground truth: %n track(s) from %1</source>
        <translation>
            <numerusform>Ground Truth: %n Spur aus %1</numerusform>
            <numerusform>Ground Truth: %n Spuren aus %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+31"/>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>3D</source>
        <translation>3D</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>images</source>
        <translation>Bilder</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ExportDialog</name>
    <message>
        <location filename="../app/export_dialog.cc" line="+43"/>
        <location line="+81"/>
        <source>Export Tracks</source>
        <translation>Spuren exportieren</translation>
    </message>
    <message>
        <location line="-76"/>
        <source>Tracks CSV</source>
        <translation>Spuren-CSV</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>DLTdv8 xyzpts CSV (3D points)</source>
        <translation>DLTdv8-xyzpts-CSV (3D-Punkte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>DLTdv8 xypts CSV (image points)</source>
        <translation>DLTdv8-xypts-CSV (Bildpunkte)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>JSON with metadata (rig, units, parameters, version)</source>
        <translation>JSON mit Metadaten (Kamera-Rig, Einheiten, Parameter, Version)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Needs a calibration (the image heights)</source>
        <translation>Braucht eine Kalibrierung (die Bildhöhen)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Format:</source>
        <translation>&amp;Format:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;All tracks</source>
        <translation>&amp;Alle Spuren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Selected tracks</source>
        <translation>Aus&amp;gewählte Spuren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Verified points only</source>
        <translation>Nur &amp;geprüfte Punkte</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Tracks:</source>
        <translation>Spuren:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>F&amp;ile:</source>
        <translation>&amp;Datei:</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Export (*%1)</source>
        <translation>Export (*%1)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Writes %1</source>
        <translation>Schreibt %1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::FileReadTask</name>
    <message>
        <location filename="../widgets/tasks/file_read_task.cc" line="+44"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop waiting for this file; the open project stays as it is</source>
        <translation>Nicht länger auf diese Datei warten; das geöffnete Projekt bleibt, wie es ist</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Reading %1...</source>
        <translation>Lese %1 …</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ImageView</name>
    <message>
        <location filename="../widgets/image_views/image_view.cc" line="+44"/>
        <location line="+81"/>
        <source>No images</source>
        <translation>Keine Bilder</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Frame %1 cannot be read</source>
        <translation>Frame %1 kann nicht gelesen werden</translation>
    </message>
</context>
<context>
    <name>swarmtrack::MainToolBar</name>
    <message>
        <location filename="../app/main_toolbar.cc" line="+36"/>
        <source>Main Toolbar</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
</context>
<context>
    <name>swarmtrack::MainWindow</name>
    <message>
        <location filename="../app/main_window.cc" line="+193"/>
        <source>Read-only, because the calibration does not fit the images (%1). Open a calibration that fits (File &gt; Open Calibration) to edit, import or run.</source>
        <translation>Schreibgeschützt, weil die Kalibrierung nicht zu den Bildern passt (%1). Öffnen Sie eine passende Kalibrierung (Datei &gt; Kalibrierung öffnen), um zu bearbeiten, zu importieren oder zu rechnen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Tracks</source>
        <translation>Spuren</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Statistics</source>
        <translation>Statistik</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;New Project...</source>
        <translation>&amp;Neues Projekt...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open &amp;Calibration...</source>
        <translation>&amp;Kalibrierung öffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Calibration</source>
        <translation>Kalibrierung öffnen</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+538"/>
        <source>Calibration (*.yml *.yaml *.xml *.json);;All (*)</source>
        <translation>Kalibrierung (*.yml *.yaml *.xml *.json);;Alle (*)</translation>
    </message>
    <message>
        <location line="-535"/>
        <source>Open &amp;Tracks...</source>
        <translation>S&amp;puren öffnen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Tracks</source>
        <translation>Spuren öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+5"/>
        <source>Tracks CSV (*.csv);;All (*)</source>
        <translation>Spuren-CSV (*.csv);;Alle (*)</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Open &amp;Ground Truth...</source>
        <translation>&amp;Ground Truth öffnen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Ground Truth</source>
        <translation>Ground Truth öffnen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open &amp;Left Detections...</source>
        <translation>&amp;Linke Detektionen öffnen...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open &amp;Right Detections...</source>
        <translation>&amp;Rechte Detektionen öffnen...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Left Detections</source>
        <translation>Linke Detektionen öffnen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open Right Detections</source>
        <translation>Rechte Detektionen öffnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Detections CSV (*.csv);;All (*)</source>
        <translation>Detektionen-CSV (*.csv);;Alle (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open &amp;Demo</source>
        <translation>&amp;Demo öffnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A simulated swarm of 150 objects over 200 frames, with its calibration and ground truth; generated on first use</source>
        <translation>Ein simulierter Schwarm aus 150 Objekten über 200 Frames, mit Kalibrierung und Ground Truth; wird bei der ersten Verwendung erzeugt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Si&amp;mulation Folder...</source>
        <translation>Si&amp;mulationsordner öffnen...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Simulation Folder</source>
        <translation>Simulationsordner öffnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>O&amp;pen Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Trac&amp;ks As...</source>
        <translation>Spuren speic&amp;hern unter...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save Tracks</source>
        <translation>Spuren speichern</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tracks CSV (*.csv)</source>
        <translation>Spuren-CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>save the tracks</source>
        <translation>Speichern der Spuren</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Select &amp;None</source>
        <translation>Auswahl &amp;aufheben</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Calibrate Cameras...</source>
        <translation>Kameras &amp;kalibrieren...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Make a rig file from recordings of a chessboard or circle grid</source>
        <translation>Eine Kamera-Rig-Datei aus Aufnahmen eines Schachbretts oder Kreisrasters erstellen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;About SwarmTrack</source>
        <translation>Ü&amp;ber SwarmTrack</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Images</source>
        <translation>&amp;Bilder</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Fit to Window</source>
        <translation>An &amp;Fenster anpassen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Actual Size (1:1)</source>
        <translation>&amp;Originalgröße (1:1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Synced Zoom</source>
        <translation>&amp;Gekoppelter Zoom</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Detections</source>
        <translation>&amp;Detektionen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Track &amp;Markers</source>
        <translation>Spur&amp;markierungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Trails</source>
        <translation>&amp;Schweife</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Epipolar Curve on Hover</source>
        <translation>&amp;Epipolarkurve beim Überfahren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Track &amp;Ids</source>
        <translation>Spur-&amp;IDs</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Trail &amp;Length</source>
        <translation>Schweif&amp;länge</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n Frame</numerusform>
            <numerusform>%n Frames</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;3D View</source>
        <translation>&amp;3D-Ansicht</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Reset Camera</source>
        <translation>Kamera &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Front</source>
        <translation>&amp;Vorne</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Top</source>
        <translation>&amp;Oben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From &amp;Left Camera</source>
        <translation>Aus &amp;linker Kamera</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From R&amp;ight Camera</source>
        <translation>Aus &amp;rechter Kamera</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Colour by &amp;Speed</source>
        <translation>Nach &amp;Geschwindigkeit färben</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Dim Unselected Tracks</source>
        <translation>Nicht ausgewählte Spuren &amp;abblenden</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>While tracks are selected, draw the other tracks faint, so the selection stands out</source>
        <translation>Solange Spuren ausgewählt sind, die übrigen blass zeichnen, damit die Auswahl hervortritt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Time &amp;Window</source>
        <translation>Zeit&amp;fenster</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Whole Tracks</source>
        <translation>Ganze Spuren</translation>
    </message>
    <message numerus="yes">
        <location line="+0"/>
        <source>±%n Frames</source>
        <translation>
            <numerusform>±%n Frame</numerusform>
            <numerusform>±%n Frames</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>F&amp;rame</source>
        <translation>F&amp;rame</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Full Screen</source>
        <translation>&amp;Vollbild</translation>
    </message>
    <message numerus="yes">
        <location line="+26"/>
        <source>Frame %1 of %2  |  %n track(s)</source>
        <translation>
            <numerusform>Frame %1 von %2  |  %n Spur</numerusform>
            <numerusform>Frame %1 von %2  |  %n Spuren</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>  |  %n selected</source>
        <translation>
            <numerusform>  |  %n ausgewählt</numerusform>
            <numerusform>  |  %n ausgewählt</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1[*] - SwarmTrack</source>
        <translation>%1[*] – SwarmTrack</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not %1.</source>
        <translation>%1 fehlgeschlagen.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not %1</source>
        <translation>%1 fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not %1 from
%2

%3

Nothing was changed.</source>
        <translation>%1 fehlgeschlagen:
%2

%3

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Saved the rig to %1.</source>
        <translation>Kamera-Rig unter %1 gespeichert.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>open the calibration</source>
        <translation>Öffnen der Kalibrierung</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The calibration does not fit the images; nothing was changed.</source>
        <translation>Die Kalibrierung passt nicht zu den Bildern; es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The calibration does not fit the images</source>
        <translation>Die Kalibrierung passt nicht zu den Bildern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 does not fit the images of the project:

%2

Nothing was changed.</source>
        <translation>%1 passt nicht zu den Bildern des Projekts:

%2

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A run is going</source>
        <translation>Ein Lauf ist aktiv</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The calibration cannot change while a run goes. Cancel it first.</source>
        <translation>Die Kalibrierung kann während eines Laufs nicht geändert werden. Brechen Sie ihn zuerst ab.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Tracks of the Previous Calibration</source>
        <translation>Spuren der vorigen Kalibrierung</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>The project has %n track(s), made with the previous calibration.</source>
        <translation>
            <numerusform>Das Projekt hat %n Spur, erstellt mit der vorigen Kalibrierung.</numerusform>
            <numerusform>Das Projekt hat %n Spuren, erstellt mit der vorigen Kalibrierung.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Keep them and re-triangulate their 3D positions from their image positions with the new calibration, or clear them? Either way, Undo brings back the previous calibration and tracks.</source>
        <translation>Sollen sie behalten und ihre 3D-Positionen aus ihren Bildpositionen mit der neuen Kalibrierung neu trianguliert werden, oder sollen sie entfernt werden? In beiden Fällen stellt Rückgängig die vorige Kalibrierung und die Spuren wieder her.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Keep and Re-triangulate</source>
        <translation>&amp;Behalten und neu triangulieren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>C&amp;lear the Tracks</source>
        <translation>Spuren &amp;entfernen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The calibration was not changed.</source>
        <translation>Die Kalibrierung wurde nicht geändert.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Calibration %1 in use.</source>
        <translation>Kalibrierung %1 wird verwendet.</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n point(s) re-triangulated</source>
        <translation>
            <numerusform>%n Punkt neu trianguliert</numerusform>
            <numerusform>%n Punkte neu trianguliert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>, %n without a 3D position now</source>
        <translation>
            <numerusform>, %n jetzt ohne 3D-Position</numerusform>
            <numerusform>, %n jetzt ohne 3D-Position</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>, %n without image positions kept as they were</source>
        <translation>
            <numerusform>, %n ohne Bildpositionen unverändert</numerusform>
            <numerusform>, %n ohne Bildpositionen unverändert</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%n track(s) cleared.</source>
        <translation>
            <numerusform>%n Spur entfernt.</numerusform>
            <numerusform>%n Spuren entfernt.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Use Calibration %1</source>
        <translation>Kalibrierung %1 verwenden</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not open the tracks</source>
        <translation>Die Spuren konnten nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+1"/>
        <source>open the tracks</source>
        <translation>Öffnen der Spuren</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+1"/>
        <source>open the ground truth</source>
        <translation>Öffnen der Ground Truth</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Could not open the detections</source>
        <translation>Die Detektionen konnten nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+2"/>
        <source>open the detections</source>
        <translation>Öffnen der Detektionen</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1 (ground truth shown as tracks)</source>
        <translation>%1 (Ground Truth als Spuren angezeigt)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Preparing the demo...</source>
        <translation>Demo wird vorbereitet...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open Demo</source>
        <translation>Demo öffnen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Generating the demo: %1 %2 of %3</source>
        <translation>Demo wird erzeugt: %1 %2 von %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (%1 s left)</source>
        <translation> (noch %1 s)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Preparing the demo in %1...</source>
        <translation>Demo wird in %1 vorbereitet...</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Could not generate the demo</source>
        <translation>Demo konnte nicht erzeugt werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not generate the demo in
%1

%2</source>
        <translation>Die Demo konnte nicht erzeugt werden in
%1

%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Demo generation cancelled.</source>
        <translation>Erzeugen der Demo abgebrochen.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>New Project</source>
        <translation>Neues Projekt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Video</source>
        <translation>Video</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Image Sequence Folder</source>
        <translation>Ordner mit Bildfolge</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Videos (*.avi *.mp4 *.mkv *.mov)</source>
        <translation>Videos (*.avi *.mp4 *.mkv *.mov)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Left video or image folder:</source>
        <translation>Linkes Video oder Bildordner:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Right video or image folder:</source>
        <translation>Rechtes Video oder Bildordner:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration:</source>
        <translation>Kalibrierung:</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <location line="-147"/>
        <source>the left video or image folder</source>
        <translation>das linke Video oder den linken Bildordner</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the right video or image folder</source>
        <translation>das rechte Video oder den rechten Bildordner</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the calibration</source>
        <translation>die Kalibrierung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Could not create the project</source>
        <translation>Das Projekt konnte nicht angelegt werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A new project needs %1.

Nothing was changed.</source>
        <translation>Ein neues Projekt braucht %1.

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <location line="+145"/>
        <source>tracks</source>
        <translation>Spuren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ground truth</source>
        <translation>Ground Truth</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left detections</source>
        <translation>linke Detektionen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right detections</source>
        <translation>rechte Detektionen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>SwarmTrack %1
Qt %2 (built with %3)
VTK %4
OpenCV %5</source>
        <translation>SwarmTrack %1
Qt %2 (erstellt mit %3)
VTK %4
OpenCV %5</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>About SwarmTrack</source>
        <translation>Über SwarmTrack</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;h3&gt;SwarmTrack&lt;/h3&gt;&lt;p&gt;3D trajectories of swarms from two synchronized, calibrated cameras, by joint stereo matching and tracking.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;SwarmTrack&lt;/h3&gt;&lt;p&gt;3D-Trajektorien von Schwärmen aus zwei synchronisierten, kalibrierten Kameras, durch gemeinsames Stereo-Matching und Tracking.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/main_window.h" line="+206"/>
        <source>Stopped reading %1; nothing was changed.</source>
        <translation>Lesen von %1 abgebrochen; nichts wurde geändert.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::OptionsForm</name>
    <message>
        <location filename="../widgets/panels/options_form.cc" line="+121"/>
        <source>&apos;%1&apos; is not a number</source>
        <translation>„%1“ ist keine Zahl</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>&apos;%1&apos; is not a whole number</source>
        <translation>„%1“ ist keine ganze Zahl</translation>
    </message>
</context>
<context>
    <name>swarmtrack::OptionsPanel</name>
    <message>
        <location line="+190"/>
        <source>&amp;Defaults</source>
        <translation>&amp;Standardwerte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Put every option back to its default value</source>
        <translation>Alle Optionen auf ihre Standardwerte zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Run</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Start the run in the background</source>
        <translation>Den Lauf im Hintergrund starten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the marked options first:
%1</source>
        <translation>Korrigieren Sie zuerst die markierten Optionen:
%1</translation>
    </message>
</context>
<context>
    <name>swarmtrack::PointEditTool</name>
    <message>
        <location filename="../widgets/image_views/point_edit_tool.cc" line="+30"/>
        <source>no 3D</source>
        <translation>kein 3D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 / %2 px</source>
        <translation>%1 / %2 px</translation>
    </message>
    <message>
        <location line="+186"/>
        <source>Open a calibration first: points are moved in both views.</source>
        <translation>Öffnen Sie zuerst eine Kalibrierung: Punkte werden in beiden Ansichten verschoben.</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>cannot triangulate</source>
        <translation>Triangulation nicht möglich</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Move the %1 point of track %2 at frame %3</source>
        <translation>Den %1 Punkt von Spur %2 an Frame %3 verschieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left</source>
        <translation>linken</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>right</source>
        <translation>rechten</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>  (snapped)</source>
        <translation>  (eingerastet)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Track %1, frame %2: reprojection error %3 (Shift: no snapping)</source>
        <translation>Spur %1, Frame %2: Rückprojektionsfehler %3 (Umschalt: ohne Einrasten)</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>a new track</source>
        <translation>eine neue Spur</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>track %1</source>
        <translation>Spur %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Add to %1: click the object in the left view (Shift: no snapping)</source>
        <translation>Punkt für %1: Objekt in der linken Ansicht anklicken (Umschalt: ohne Einrasten)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add to %1: click it in the right view, on the epipolar curve (right click: redo the left click)</source>
        <translation>Punkt für %1: in der rechten Ansicht auf der Epipolarkurve anklicken (Rechtsklick: linken Klick wiederholen)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Adding points needs a metric calibration.</source>
        <translation>Zum Hinzufügen von Punkten ist eine metrische Kalibrierung nötig.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Click the object in the left view first.</source>
        <translation>Klicken Sie zuerst das Objekt in der linken Ansicht an.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Add a point to track %1 at frame %2</source>
        <translation>Punkt zu Spur %1 an Frame %2 hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Create track %1 at frame %2</source>
        <translation>Spur %1 an Frame %2 anlegen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Added a point to track %1 at frame %2: reprojection error %3</source>
        <translation>Punkt zu Spur %1 bei Bild %2 hinzugefügt: Rückprojektionsfehler %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Created track %1 at frame %2: reprojection error %3</source>
        <translation>Spur %1 bei Bild %2 angelegt: Rückprojektionsfehler %3</translation>
    </message>
</context>
<context>
    <name>swarmtrack::PreferencesDialog</name>
    <message>
        <location filename="../app/preferences_dialog.cc" line="+19"/>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>System Default (%1)</source>
        <translation>Systemvorgabe (%1)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The new language is used when SwarmTrack is started next time.</source>
        <translation>Die neue Sprache wird beim nächsten Start von SwarmTrack verwendet.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&amp;Preferences...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ProjectActions</name>
    <message>
        <location filename="../app/project_actions.cc" line="+76"/>
        <source>&amp;Open Project...</source>
        <translation>Projekt ö&amp;ffnen...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open a SwarmTrack project (.swarmproj)</source>
        <translation>Ein SwarmTrack-Projekt öffnen (.swarmproj)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Close Pro&amp;ject</source>
        <translation>Projekt s&amp;chließen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Close the project and start from an empty one</source>
        <translation>Das Projekt schließen und mit einem leeren beginnen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save the project and its tracks</source>
        <translation>Das Projekt und seine Spuren speichern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Project &amp;As...</source>
        <translation>Projekt speichern &amp;unter...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+165"/>
        <source>SwarmTrack projects (*.swarmproj)</source>
        <translation>SwarmTrack-Projekte (*.swarmproj)</translation>
    </message>
    <message>
        <location line="-159"/>
        <source>&amp;Export...</source>
        <translation>&amp;Exportieren...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export tracks as tracks CSV, DLTdv8 xypts/xyzpts CSV or JSON with metadata</source>
        <translation>Spuren als Spuren-CSV, DLTdv8-xypts/xyzpts-CSV oder JSON mit Metadaten exportieren</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Import Tracks...</source>
        <translation>Spuren &amp;importieren...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Replace the tracks with a tracks CSV or DLTdv8 xyzpts/xypts file (undoable)</source>
        <translation>Die Spuren durch eine Spuren-CSV oder DLTdv8-xyzpts/xypts-Datei ersetzen (rückgängig machbar)</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SwarmTrack projects (*.swarmproj);;All files (*)</source>
        <translation>SwarmTrack-Projekte (*.swarmproj);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Stopped opening %1; nothing was changed.</source>
        <translation>Öffnen von %1 abgebrochen; nichts wurde geändert.</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+21"/>
        <source>Could not open the project</source>
        <translation>Projekt konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Could not open the project %1:

%2

Nothing was changed.</source>
        <translation>Das Projekt %1 konnte nicht geöffnet werden:

%2

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Opened %1.</source>
        <translation>%1 geöffnet.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Could not open the project %1: a file it refers to is not usable.

%2

Nothing was changed.</source>
        <translation>Das Projekt %1 konnte nicht geöffnet werden: Eine Datei, auf die es verweist, ist nicht verwendbar.

%2

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>The rig does not fit the images</source>
        <translation>Das Rig passt nicht zu den Bildern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 opens read-only: its calibration does not fit its images.

%2

Edits, imports and runs are refused until a calibration that fits replaces it (File &gt; Open Calibration).</source>
        <translation>%1 wird schreibgeschützt geöffnet: Seine Kalibrierung passt nicht zu seinen Bildern.

%2

Bearbeiten, Importieren und Rechnen sind gesperrt, bis eine passende Kalibrierung sie ersetzt (Datei &gt; Kalibrierung öffnen).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project</source>
        <translation>Das Projekt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Closed the project.</source>
        <translation>Projekt geschlossen.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save Project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Could not save the project</source>
        <translation>Projekt konnte nicht gespeichert werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not save the project %1:

%2

The files on disk were not replaced.</source>
        <translation>Das Projekt %1 konnte nicht gespeichert werden:

%2

Die Dateien auf der Festplatte wurden nicht ersetzt.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Saved %1.</source>
        <translation>%1 gespeichert.</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>The untitled project</source>
        <translation>Das unbenannte Projekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 has unsaved changes.</source>
        <translation>%1 hat ungespeicherte Änderungen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save them before going on?</source>
        <translation>Vor dem Fortfahren speichern?</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Could not export the tracks</source>
        <translation>Spuren konnten nicht exportiert werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not export the tracks to %1:

%2</source>
        <translation>Die Spuren konnten nicht nach %1 exportiert werden:

%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exported to %1 (%2).</source>
        <translation>Nach %1 exportiert (%2).</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+36"/>
        <source>Import Tracks</source>
        <translation>Spuren importieren</translation>
    </message>
    <message>
        <location line="-35"/>
        <source>Tracks CSV or DLTdv8 xyzpts/xypts (*.csv);;JSON tracks (*.json);;All files (*)</source>
        <translation>Spuren-CSV oder DLTdv8 xyzpts/xypts (*.csv);;JSON-Spuren (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+11"/>
        <location line="+14"/>
        <source>Could not import the tracks</source>
        <translation>Spuren konnten nicht importiert werden</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>%1 is neither a tracks CSV (header track_id,frame,...) nor a DLTdv8 file (pt1_X,... or pt1_cam1_X,...).

Nothing was changed.</source>
        <translation>%1 ist weder eine Spuren-CSV (Kopfzeile track_id,frame,...) noch eine DLTdv8-Datei (pt1_X,... oder pt1_cam1_X,...).

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Could not import the tracks from %1:

%2

Nothing was changed.</source>
        <translation>Die Spuren konnten nicht aus %1 importiert werden:

%2

Es wurde nichts geändert.</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>Imported %n track(s) from %1.</source>
        <translation>
            <numerusform>%n Spur aus %1 importiert.</numerusform>
            <numerusform>%n Spuren aus %1 importiert.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Autosave failed: cannot create %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Could not restore the unsaved work</source>
        <translation>Ungespeicherte Arbeit konnte nicht wiederhergestellt werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The recovery file %1 cannot be read:

%2</source>
        <translation>Die Wiederherstellungsdatei %1 kann nicht gelesen werden:

%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Restore Unsaved Work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SwarmTrack did not close properly. Restore the unsaved changes of %1 from %2?</source>
        <translation>SwarmTrack wurde nicht ordnungsgemäß beendet. Die ungespeicherten Änderungen (%1) aus %2 wiederherstellen?</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>an untitled project</source>
        <translation>ein unbenanntes Projekt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Restore</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Discard</source>
        <translation>&amp;Verwerfen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Restored the unsaved work from %1.</source>
        <translation>Ungespeicherte Arbeit aus %1 wiederhergestellt.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ProofreadingStage</name>
    <message>
        <location filename="../tools/docshots/proofreading_stage.cc" line="+100"/>
        <source>Identity switch of tracks %1 and %2 at frame %3 (staged)</source>
        <translation>Identitätswechsel der Spuren %1 und %2 an Frame %3 (vorgemerkt)</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Delete frame %1 of track %2 (staged)</source>
        <translation>Frame %1 von Spur %2 löschen (vorgemerkt)</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Verify tracks %1 (staged)</source>
        <translation>Spuren %1 prüfen (vorgemerkt)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Verify track %1 up to frame %2 (staged)</source>
        <translation>Spur %1 bis Frame %2 prüfen (vorgemerkt)</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReconstructionOptionsPanel</name>
    <message>
        <location filename="../widgets/panels/reconstruction_options_panel.cc" line="+15"/>
        <source>Frames</source>
        <translation>Frames</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run on</source>
        <translation>Ausführen für</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All frames, or a range: then only the tracks&apos; points inside the range are replaced. Verified tracks are never changed, and the blobs they use are left out of the run.</source>
        <translation>Alle Frames oder ein Bereich: Dann werden nur die Spurpunkte innerhalb des Bereichs ersetzt. Geprüfte Spuren werden nie geändert, und ihre Blobs bleiben beim Lauf außen vor.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>all frames</source>
        <translation>alle Frames</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>a frame range</source>
        <translation>ein Frame-Bereich</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>First frame of the range, counted from 0.</source>
        <translation>Erster Frame des Bereichs, gezählt ab 0.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>First frame</source>
        <translation>Erster Frame</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last frame</source>
        <translation>Letzter Frame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last frame of the range, included; -1 = the end of the recording.</source>
        <translation>Letzter Frame des Bereichs (einschließlich); -1 = das Ende der Aufnahme.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detect blobs first</source>
        <translation>Zuerst Blobs detektieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detect the blobs in the images again (with the options of Tools &gt; Detect) before reconstructing; the new detections replace the loaded ones.</source>
        <translation>Vor der Rekonstruktion die Blobs in den Bildern neu detektieren (mit den Optionen von Werkzeuge &gt; Detektieren); die neuen Detektionen ersetzen die geladenen.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewActions</name>
    <message>
        <location filename="../widgets/panels/review_actions.cc" line="+45"/>
        <source>Review</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Evaluation</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Re&amp;view Queue</source>
        <translation>&amp;Prüfliste</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the ranked queue of suspicious places</source>
        <translation>Die nach Rang geordnete Liste verdächtiger Stellen zeigen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Next Suspicious</source>
        <translation>&amp;Nächste verdächtige Stelle</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Go to the next suspicious place that is not yet reviewed, select its tracks and frame them (N)</source>
        <translation>Zur nächsten noch nicht geprüften verdächtigen Stelle springen, ihre Spuren auswählen und einpassen (N)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Previous Suspicious</source>
        <translation>&amp;Vorherige verdächtige Stelle</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Go to the previous suspicious place (Shift+N)</source>
        <translation>Zur vorherigen verdächtigen Stelle springen (Umschalt+N)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Evaluate...</source>
        <translation>&amp;Bewerten...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Score the tracks against a ground truth: CT, CP, PR, MOTA, IDF1 and each track&apos;s first error</source>
        <translation>Die Spuren gegen eine Ground Truth bewerten: CT, CP, PR, MOTA, IDF1 und der erste Fehler jeder Spur</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewQueueModel</name>
    <message>
        <location filename="../widgets/panels/review_queue_model.cc" line="+21"/>
        <source>Start</source>
        <translation>Anfang</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>End</source>
        <translation>Ende</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jump</source>
        <translation>Sprung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reprojection</source>
        <translation>Rückprojektion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Close approach</source>
        <translation>Annäherung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Short track</source>
        <translation>Kurze Spur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Broken track</source>
        <translation>Unterbrochene Spur</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>track %1 starts at frame %2, %3 from the image border, with no track ending just before</source>
        <translation>Spur %1 beginnt bei Frame %2, %3 vom Bildrand entfernt, ohne dass kurz davor eine Spur endet</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 starts at frame %2, %3 inside the volume, with no track ending just before</source>
        <translation>Spur %1 beginnt bei Frame %2, %3 innerhalb des Volumens, ohne dass kurz davor eine Spur endet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>track %1 ends at frame %2, %3 from the image border, with no track starting just after</source>
        <translation>Spur %1 endet bei Frame %2, %3 vom Bildrand entfernt, ohne dass kurz danach eine Spur beginnt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 ends at frame %2, %3 inside the volume, with no track starting just after</source>
        <translation>Spur %1 endet bei Frame %2, %3 innerhalb des Volumens, ohne dass kurz danach eine Spur beginnt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>track %1 jumps %2 at frame %3 (%4 times the jump limit)</source>
        <translation>Spur %1 springt bei Frame %3 um %2 (das %4-Fache der Sprunggrenze)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 reprojects %2 from its image positions at frame %3</source>
        <translation>Spur %1 wird bei Frame %3 %2 neben ihre Bildpositionen zurückprojiziert</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>tracks %1 and %2 come within %3 at frame %4</source>
        <translation>Spuren %1 und %2 kommen sich bei Frame %4 bis auf %3 nahe</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>track %1 has only %n point(s)</source>
        <translation>
            <numerusform>Spur %1 hat nur %n Punkt</numerusform>
            <numerusform>Spur %1 hat nur %n Punkte</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>track %1 ends at frame %2</source>
        <translation>Spur %1 endet bei Frame %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>track %1 starts in the same frame %2 away</source>
        <translation>Spur %1 beginnt im selben Frame, %2 entfernt</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>track %1 starts %n frame(s) later %2 away</source>
        <translation>
            <numerusform>Spur %1 beginnt %n Frame später, %2 entfernt</numerusform>
            <numerusform>Spur %1 beginnt %n Frames später, %2 entfernt</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>track %1 starts %n frame(s) earlier %2 away</source>
        <translation>
            <numerusform>Spur %1 beginnt %n Frame früher, %2 entfernt</numerusform>
            <numerusform>Spur %1 beginnt %n Frames früher, %2 entfernt</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>✓ %1</source>
        <translation>✓ %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1
Reviewed: every track involved is verified.</source>
        <translation>%1
Geprüft: Alle beteiligten Spuren sind geprüft.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame</source>
        <translation>Frame</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tracks</source>
        <translation>Spuren</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Score</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The estimated chance that this place holds a tracking error: the share of such places that were errors on simulated recordings with a known truth. The queue&apos;s rank.</source>
        <translation>Die geschätzte Wahrscheinlichkeit, dass diese Stelle einen Tracking-Fehler enthält: der Anteil solcher Stellen, die in simulierten Aufnahmen mit bekannter Ground Truth Fehler waren. Danach ist die Liste geordnet.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ReviewQueuePanel</name>
    <message>
        <location filename="../widgets/panels/review_queue_panel.cc" line="+65"/>
        <source>▲ Previous</source>
        <translation>▲ Vorherige</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Previous suspicious place (Shift+N)</source>
        <translation>Vorherige verdächtige Stelle (Umschalt+N)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>▼ Next</source>
        <translation>▼ Nächste</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next suspicious place that is not yet reviewed (N)</source>
        <translation>Nächste noch nicht geprüfte verdächtige Stelle (N)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Thresholds</source>
        <translation>Schwellen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>What counts as suspicious</source>
        <translation>Was als verdächtig gilt</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>No tracks to review.</source>
        <translation>Keine Spuren zu prüfen.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Updating the queue...</source>
        <translation>Liste wird aktualisiert...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Could not build the queue: %1</source>
        <translation>Liste konnte nicht erstellt werden: %1</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Smooth motion</source>
        <translation>Glatte Bewegung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Nearest neighbour</source>
        <translation>Nächster Nachbar</translation>
    </message>
    <message>
        <location line="+19"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Jump model:</source>
        <translation>Sprungmodell:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jump beyond (eps_k):</source>
        <translation>Sprung ab (eps_k):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jump in images:</source>
        <translation>Sprung in Bildern:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close approach within:</source>
        <translation>Annäherung unter:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close in images:</source>
        <translation>Nah in Bildern:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Broken track within:</source>
        <translation>Unterbrochene Spur innerhalb von:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reprojection error over:</source>
        <translation>Rückprojektionsfehler über:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Expected near image border:</source>
        <translation>Erwartet nahe Bildrand:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Expected near volume face:</source>
        <translation>Erwartet nahe Volumenrand:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Short track below (points):</source>
        <translation>Kurze Spur unter (Punkte):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A 3D deviation from the motion model larger than this is a jump</source>
        <translation>Eine 3D-Abweichung vom Bewegungsmodell über diesem Wert ist ein Sprung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Two tracks closer than this in 3D at the same frame may have swapped</source>
        <translation>Zwei Spuren, die sich im selben Frame in 3D näher kommen, könnten vertauscht sein</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A track that starts soon after another ended, this close to where the ended one would be, continues it: one place for both</source>
        <translation>Eine Spur, die kurz nach dem Ende einer anderen so nah an deren erwarteter Position beginnt, setzt sie fort: eine Stelle für beide</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tracks that start or end this close to an image border are expected</source>
        <translation>Spuren, die so nah an einem Bildrand beginnen oder enden, sind zu erwarten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tracks that start or end this close to a face of the tracks&apos; volume are expected</source>
        <translation>Spuren, die so nah an einer Seite des Spurvolumens beginnen oder enden, sind zu erwarten</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>The queue keeps its last thresholds: %1</source>
        <translation>Die Liste behält ihre letzten Schwellen: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+45"/>
        <source>Verified %1 of %n track(s)  ·  %2 of %3 place(s) left</source>
        <translation>
            <numerusform>%1 von %n Spur geprüft  ·  %2 von %3 Stellen offen</numerusform>
            <numerusform>%1 von %n Spuren geprüft  ·  %2 von %3 Stellen offen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No places to review</source>
        <translation>Keine Stellen zu prüfen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 of %2 places reviewed</source>
        <translation>%1 von %2 Stellen geprüft</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>%n suspicious place(s), found in %1 s</source>
        <translation>
            <numerusform>%n verdächtige Stelle, gefunden in %1 s</numerusform>
            <numerusform>%n verdächtige Stellen, gefunden in %1 s</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The queue is being built...</source>
        <translation>Die Liste wird erstellt...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The queue is empty.</source>
        <translation>Die Liste ist leer.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Every place in the queue is reviewed.</source>
        <translation>Alle Stellen der Liste sind geprüft.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Place %1 of %2: %3</source>
        <translation>Stelle %1 von %2: %3</translation>
    </message>
</context>
<context>
    <name>swarmtrack::RunActions</name>
    <message>
        <location filename="../app/run_actions.cc" line="+76"/>
        <source>&amp;Detect...</source>
        <translation>&amp;Detektieren...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Detect the blobs in both cameras&apos; images</source>
        <translation>Die Blobs in den Bildern beider Kameras detektieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reconstruct...</source>
        <translation>&amp;Rekonstruieren...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reconstruct the 3D tracks from the detections</source>
        <translation>Die 3D-Spuren aus den Detektionen rekonstruieren</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the run; the tracks stay as they were</source>
        <translation>Den Lauf anhalten; die Spuren bleiben, wie sie waren</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+197"/>
        <source>Detect</source>
        <translation>Detektion</translation>
    </message>
    <message>
        <location line="-193"/>
        <location line="+224"/>
        <location line="+48"/>
        <source>Reconstruct</source>
        <translation>Rekonstruktion</translation>
    </message>
    <message>
        <location line="-264"/>
        <source>Run Checks</source>
        <translation>Laufprüfungen</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Dismiss</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>%1 stopped: another project was opened.</source>
        <translation>%1 angehalten: Ein anderes Projekt wurde geöffnet.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Stopping the run...</source>
        <translation>Lauf wird angehalten...</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>A run is going</source>
        <translation>Ein Lauf ist aktiv</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 cannot start while another run goes. Cancel it first.</source>
        <translation>%1 kann nicht starten, solange ein anderer Lauf aktiv ist. Brechen Sie ihn zuerst ab.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot run %1</source>
        <translation>%1 kann nicht ausgeführt werden</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 runs in the background...</source>
        <translation>%1 läuft im Hintergrund...</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Reconstruct All Frames</source>
        <translation>Alle Bilder rekonstruieren</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Reconstructing all frames replaces the tracks, and with them %n edit(s) made by hand since the last run.</source>
        <translation>
            <numerusform>Das Rekonstruieren aller Bilder ersetzt die Spuren und mit ihnen %n Bearbeitung von Hand seit dem letzten Lauf.</numerusform>
            <numerusform>Das Rekonstruieren aller Bilder ersetzt die Spuren und mit ihnen %n Bearbeitungen von Hand seit dem letzten Lauf.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Verified tracks are kept: mark the ones you checked with Tracks &gt; Mark Verified (V) first. Edit &gt; Undo brings the current tracks back after the run.</source>
        <translation>Geprüfte Spuren bleiben erhalten: markieren Sie die kontrollierten zuerst mit Spuren &gt; Als geprüft markieren (V). Bearbeiten &gt; Rückgängig holt die jetzigen Spuren nach dem Lauf zurück.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Reconstruct</source>
        <translation>&amp;Rekonstruieren</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Cannot detect</source>
        <translation>Detektion nicht möglich</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Detection needs the left and right images: open a project with images first.</source>
        <translation>Die Detektion braucht die linken und rechten Bilder: Öffnen Sie zuerst ein Projekt mit Bildern.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Reconstruction needs a calibration: open a project or a calibration first.</source>
        <translation>Die Rekonstruktion braucht eine Kalibrierung: Öffnen Sie zuerst ein Projekt oder eine Kalibrierung.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Blobs can be detected only in images: open a project with images first.</source>
        <translation>Blobs können nur in Bildern detektiert werden: Öffnen Sie zuerst ein Projekt mit Bildern.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot reconstruct</source>
        <translation>Rekonstruktion nicht möglich</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>%1 failed; nothing was changed.</source>
        <translation>%1 fehlgeschlagen; es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 failed</source>
        <translation>%1 fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 failed:

%2

Nothing was changed.</source>
        <translation>%1 fehlgeschlagen:

%2

Es wurde nichts geändert.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 cancelled; the tracks stay as they were.</source>
        <translation>%1 abgebrochen; die Spuren bleiben, wie sie waren.</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Reconstructed: %n track(s).</source>
        <translation>
            <numerusform>Rekonstruiert: %n Spur.</numerusform>
            <numerusform>Rekonstruiert: %n Spuren.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n detection(s) of verified tracks were left out.</source>
        <translation>
            <numerusform>%n Detektion geprüfter Spuren wurde ausgelassen.</numerusform>
            <numerusform>%n Detektionen geprüfter Spuren wurden ausgelassen.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Detected %1 blobs on the left, %2 on the right.</source>
        <translation>%1 Blobs links und %2 rechts detektiert.</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>%1 looks wrong in %n way(s); the result is in, but check it:</source>
        <translation>
            <numerusform>%1 sieht in %n Punkt falsch aus; das Ergebnis ist übernommen, aber bitte prüfen:</numerusform>
            <numerusform>%1 sieht in %n Punkten falsch aus; das Ergebnis ist übernommen, aber bitte prüfen:</numerusform>
        </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: see Run Checks.</source>
        <translation>%1: siehe Laufprüfungen.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Unreadable frames skipped</source>
        <translation>Unlesbare Frames übersprungen</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n frame(s) could not be read and have no detections:</source>
        <translation>
            <numerusform>%n Frame konnte nicht gelesen werden und hat keine Detektionen:</numerusform>
            <numerusform>%n Frames konnten nicht gelesen werden und haben keine Detektionen:</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>swarmtrack::RunProgressWidget</name>
    <message>
        <location filename="../widgets/panels/run_progress_widget.cc" line="+19"/>
        <source>%1 s left</source>
        <translation>noch %1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 min %2 s left</source>
        <translation>noch %1 min %2 s</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Reconstructing: frame 0000 of 0000, 00.0 frames/s, 00 min 00 s left</source>
        <translation>Rekonstruktion läuft: Frame 0000 von 0000, 00,0 Frames/s, noch 00 min 00 s</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Estimating the background</source>
        <translation>Hintergrund wird geschätzt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detecting blobs</source>
        <translation>Blobs werden detektiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reconstructing</source>
        <translation>Rekonstruktion läuft</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Writing</source>
        <translation>Wird geschrieben</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rendering</source>
        <translation>Wird gerendert</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: starting...</source>
        <translation>%1: wird gestartet...</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>: frame %1 of %2</source>
        <translation>: Frame %1 von %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>, %1 frames/s</source>
        <translation>, %1 Frames/s</translation>
    </message>
</context>
<context>
    <name>swarmtrack::ScaleCheckDialog</name>
    <message>
        <location filename="../app/scale_check_dialog.cc" line="+56"/>
        <source>Check Scale</source>
        <translation>Maßstab prüfen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Frame %1</source>
        <translation>Frame %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Measure</source>
        <translation>&amp;Messen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Click point A, then point B, in the left image and the same two points in the right image.</source>
        <translation>Klicken Sie im linken Bild auf Punkt A, dann auf Punkt B, und im rechten Bild auf dieselben zwei Punkte.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Clear Points</source>
        <translation>Punkte &amp;löschen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>View:</source>
        <translation>Ansicht:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>True distance A–B:</source>
        <translation>Wahrer Abstand A–B:</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>Measured %1 %2 for a true %3 %2: the scale is off by %4 %.</source>
        <translation>Gemessen: %1 %2 bei wahren %3 %2; der Maßstab weicht um %4 % ab.</translation>
    </message>
</context>
<context>
    <name>swarmtrack::StageText</name>
    <message>
        <location filename="../widgets/document/error_text.cc" line="+13"/>
        <source>background estimation</source>
        <translation>Hintergrundschätzung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>detection</source>
        <translation>Detektion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reconstruction</source>
        <translation>Rekonstruktion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rendering</source>
        <translation>Rendern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>writing</source>
        <translation>Schreiben</translation>
    </message>
</context>
<context>
    <name>swarmtrack::StatisticsPanel</name>
    <message>
        <location filename="../widgets/panels/statistics_panel.cc" line="+59"/>
        <source>Track lengths</source>
        <translation>Spurlängen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed per frame</source>
        <translation>Geschwindigkeit pro Frame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Objects and blobs per frame</source>
        <translation>Objekte und Blobs pro Frame</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Lengths</source>
        <translation>Längen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Counts</source>
        <translation>Anzahlen</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Tracks</source>
        <translation>Spuren</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>length up to (frames)</source>
        <translation>Länge bis (Frames)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>tracks</source>
        <translation>Spuren</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>10-90 %</source>
        <translation>10–90 %</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+36"/>
        <source>frame</source>
        <translation>Frame</translation>
    </message>
    <message>
        <location line="-34"/>
        <source>speed (%1/frame)</source>
        <translation>Geschwindigkeit (%1/Frame)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>reconstructed objects</source>
        <translation>rekonstruierte Objekte</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>blobs, left</source>
        <translation>Blobs, links</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>blobs, right</source>
        <translation>Blobs, rechts</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>count</source>
        <translation>Anzahl</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TimelinePanel</name>
    <message>
        <location filename="../widgets/panels/timeline_panel.cc" line="+144"/>
        <source>Current frame</source>
        <translation>Aktueller Frame</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Playback rate in frames per second</source>
        <translation>Wiedergaberate in Frames pro Sekunde</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+95"/>
        <source>&amp;Play</source>
        <translation>&amp;Abspielen</translation>
    </message>
    <message>
        <location line="-92"/>
        <source>Play or pause (Space)</source>
        <translation>Abspielen oder anhalten (Leertaste)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Previous Frame</source>
        <translation>Vorheriger Frame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next Frame</source>
        <translation>Nächster Frame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back Ten Frames</source>
        <translation>Zehn Frames zurück</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Forward Ten Frames</source>
        <translation>Zehn Frames vor</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First Frame</source>
        <translation>Erster Frame</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last Frame</source>
        <translation>Letzter Frame</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>/ %1</source>
        <translation>/ %1</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackDiagnosisModel</name>
    <message>
        <location filename="../widgets/panels/evaluation_panel.cc" line="-654"/>
        <source>Complete</source>
        <translation>Vollständig</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Correct</source>
        <translation>Korrekt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duplicate</source>
        <translation>Doppelt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>False</source>
        <translation>Falsch</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Follows one object throughout</source>
        <translation>Folgt durchgehend einem Objekt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Incomplete: covers %1 of %2 frames</source>
        <translation>Unvollständig: deckt %1 von %2 Frames ab</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Duplicate of track %1</source>
        <translation>Doppelt zu Spur %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Switches objects at frame %1</source>
        <translation>Wechselt bei Frame %1 das Objekt</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>Strays from its object on %n frame(s), first at frame %1</source>
        <translation>
            <numerusform>Weicht in %n Frame von ihrem Objekt ab, zuerst bei Frame %1</numerusform>
            <numerusform>Weicht in %n Frames von ihrem Objekt ab, zuerst bei Frame %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ghost: no object</source>
        <translation>Phantom: kein Objekt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Track %1 follows object %2 on every frame, from the object&apos;s first frame to its last.</source>
        <translation>Spur %1 folgt Objekt %2 in jedem Frame, vom ersten bis zum letzten Frame des Objekts.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Track %1 follows object %2 on every frame it has, but has only %3 of the object&apos;s %4 frames: the rest is missing or in other tracks.</source>
        <translation>Spur %1 folgt Objekt %2 in jedem ihrer Frames, hat aber nur %3 der %4 Frames des Objekts: Der Rest fehlt oder steckt in anderen Spuren.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Track %1 follows object %2, but from frame %3 on, those frames of the object already belong to track %4.</source>
        <translation>Spur %1 folgt Objekt %2, aber ab Frame %3 gehören diese Frames des Objekts schon zu Spur %4.</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>Track %1 follows object %2, then object %3 from frame %4 (%n change(s) of object in all).</source>
        <translation>
            <numerusform>Spur %1 folgt Objekt %2, ab Frame %4 dann Objekt %3 (insgesamt %n Objektwechsel).</numerusform>
            <numerusform>Spur %1 folgt Objekt %2, ab Frame %4 dann Objekt %3 (insgesamt %n Objektwechsel).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Track %1 is on object %2 on %3 of its %4 frames. On %n frame(s), first at frame %5, it is near no object: a wrong point there, often a wrong stereo pairing.</source>
        <translation>
            <numerusform>Spur %1 liegt in %3 ihrer %4 Frames auf Objekt %2. In %n Frame, zuerst bei Frame %5, ist sie bei keinem Objekt: dort ein falscher Punkt, oft eine falsche Stereo-Zuordnung.</numerusform>
            <numerusform>Spur %1 liegt in %3 ihrer %4 Frames auf Objekt %2. In %n Frames, zuerst bei Frame %5, ist sie bei keinem Objekt: dort ein falscher Punkt, oft eine falsche Stereo-Zuordnung.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Track %1 is near no object of the ground truth on any of its frames: it follows something that is not there.</source>
        <translation>Spur %1 ist in keinem ihrer Frames bei einem Objekt der Ground Truth: Sie folgt etwas, das es nicht gibt.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Paper&apos;s verdict: Complete (correct, and on exactly its object&apos;s frames).</source>
        <translation>Urteil im Artikel: Vollständig (korrekt und genau in den Frames ihres Objekts).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paper&apos;s verdict: Correct (within kappa of one object on every frame), not complete.</source>
        <translation>Urteil im Artikel: Korrekt (in jedem Frame innerhalb von kappa eines Objekts), nicht vollständig.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paper&apos;s verdict: Duplicate (each frame of an object counts for one track only), scored as false.</source>
        <translation>Urteil im Artikel: Duplikat (jeder Frame eines Objekts zählt nur für eine Spur), gewertet als falsch.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Paper&apos;s verdict: False (not within kappa of one object on every frame), however many frames are right.</source>
        <translation>Urteil im Artikel: Falsch (nicht in jedem Frame innerhalb von kappa eines Objekts), wie viele Frames auch stimmen.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Click to go to frame %1.</source>
        <translation>Klicken, um zu Frame %1 zu gehen.</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>What it does</source>
        <translation>Was sie tut</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Object</source>
        <translation>Objekt</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>What the track does against the ground truth, whose tracks are the objects. Hover over a row for details and the paper&apos;s verdict: Correct means within kappa of one object on every frame, Complete also on exactly that object&apos;s frames; any other track is False, or Duplicate when another track already holds those frames.</source>
        <translation>Was die Spur gegenüber der Ground Truth tut, deren Spuren die Objekte sind. Mit der Maus über einer Zeile: Details und das Urteil im Artikel. Korrekt heißt in jedem Frame innerhalb von kappa eines Objekts, Vollständig zudem genau in den Frames dieses Objekts; jede andere Spur ist Falsch, oder Duplikat, wenn eine andere Spur diese Frames schon hat.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The ground-truth object (track) it follows; for a track with errors, the one it is close to on most frames</source>
        <translation>Das Objekt (die Ground-Truth-Spur), dem sie folgt; bei einer Spur mit Fehlern das, dem sie in den meisten Frames nahe ist</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Frames within kappa of that object / frames of the track</source>
        <translation>Frames innerhalb von kappa dieses Objekts / Frames der Spur</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean distance to the object over the matched frames</source>
        <translation>Mittlerer Abstand zum Objekt über die passenden Frames</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Where the track goes wrong: the frame of its first switch, its first point near no object, or the first frame another track already holds</source>
        <translation>Wo die Spur falsch wird: der Frame ihres ersten Wechsels, ihr erster Punkt bei keinem Objekt oder der erste Frame, den schon eine andere Spur hat</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>Track</source>
        <translation>Spur</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Matched</source>
        <translation>Getroffen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First error</source>
        <translation>Erster Fehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean dist.</source>
        <translation>Mittl. Abst.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mean dist. (%1)</source>
        <translation>Mittl. Abst. (%1)</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackDisplay</name>
    <message>
        <location filename="../widgets/scene/track_display.cc" line="+261"/>
        <source>units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed
(%1/frame)</source>
        <translation>Geschwindigkeit
(%1/Frame)</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackLanesWidget</name>
    <message>
        <location filename="../widgets/panels/timeline_panel.cc" line="-163"/>
        <source>Select tracks to see when they are present</source>
        <translation>Spuren auswählen, um zu sehen, wann sie vorhanden sind</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>+%1 more</source>
        <translation>+%1 weitere</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackTableModel</name>
    <message>
        <location filename="../widgets/panels/track_table_model.cc" line="+235"/>
        <source>Track %1 is verified: a person checked all of its points.</source>
        <translation>Spur %1 ist geprüft: Eine Person hat alle ihre Punkte geprüft.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Track %1 is partly verified: %2 of its %3 points are checked.</source>
        <translation>Spur %1 ist teilweise geprüft: %2 ihrer %3 Punkte sind geprüft.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Track %1 is not verified yet.</source>
        <translation>Spur %1 ist noch nicht geprüft.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Id</source>
        <translation>ID</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Label</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First</source>
        <translation>Erster</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last</source>
        <translation>Letzter</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length</source>
        <translation>Länge</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reproj. error</source>
        <translation>Rückproj.-Fehler</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Flags</source>
        <translation>Flags</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Track id, stable across edits</source>
        <translation>Spur-ID, bleibt bei Bearbeitungen gleich</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verified: ✓ when a person checked every point (Tracks &gt; Mark Verified, V), a faint (✓) when only some points are checked. Re-runs keep verified tracks.</source>
        <translation>Geprüft: ✓, wenn eine Person jeden Punkt geprüft hat (Spuren &gt; Als geprüft markieren, V), ein blasses (✓), wenn nur einige Punkte geprüft sind. Neuläufe behalten geprüfte Spuren.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>First frame in which the track is present</source>
        <translation>Erster Frame, in dem die Spur vorhanden ist</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Last frame in which the track is present</source>
        <translation>Letzter Frame, in dem die Spur vorhanden ist</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Number of frames with a point</source>
        <translation>Anzahl der Frames mit einem Punkt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean 3D speed, in world units per frame</source>
        <translation>Mittlere 3D-Geschwindigkeit in Welteinheiten pro Frame</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Mean distance in pixels between the 3D point&apos;s projections and the image positions it was made from</source>
        <translation>Mittlerer Abstand in Pixeln zwischen den Projektionen des 3D-Punkts und den Bildpositionen, aus denen er berechnet wurde</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Flags of any point: manual, interpolated, one_view (seen by one camera), verified</source>
        <translation>Markierungen eines Punkts: manual (von Hand), interpolated (interpoliert), one_view (von einer Kamera gesehen), verified (geprüft)</translation>
    </message>
</context>
<context>
    <name>swarmtrack::TrackTablePanel</name>
    <message>
        <location filename="../widgets/panels/track_table_panel.cc" line="+27"/>
        <source>Filter by id, label or flags</source>
        <translation>Nach ID, Name oder Flags filtern</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shows only the tracks whose id, label or flags contain the text. Selected tracks stay selected while the filter hides them, so tracks found one after another can be merged or swapped.</source>
        <translation>Zeigt nur die Spuren, deren Nummer, Bezeichnung oder Markierungen den Text enthalten. Ausgewählte Spuren bleiben ausgewählt, während der Filter sie ausblendet, sodass nacheinander gefundene Spuren zusammengeführt oder getauscht werden können.</translation>
    </message>
</context>
</TS>

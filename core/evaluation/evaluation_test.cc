#include "core/evaluation/evaluation.h"

#include "core/base/error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace swarmtrack {
namespace {

// Tracks along x, 10 units per frame, at a given y: far apart from each
// other whenever their y differ by more than kappa.
TrackPoint WorldPoint(FrameIndex frame, double x, double y) {
  TrackPoint p;
  p.frame = frame;
  p.position = Eigen::Vector3d(x, y, 0.0);
  return p;
}

Track Line(TrackId id, FrameIndex first, FrameIndex last, double y, double dx = 0) {
  Track track;
  track.id = id;
  for (FrameIndex f = first; f <= last; ++f)
    track.points.push_back(WorldPoint(f, 10.0 * f + dx, y));
  return track;
}

TrackSet Set(std::vector<Track> tracks) {
  TrackSet set;
  for (Track& t : tracks) set.Add(std::move(t));
  return set;
}

EvaluationOptions UnitKappa() {
  EvaluationOptions options;
  options.kappa = 1.0;
  return options;
}

const TrackDiagnosis& DiagnosisOf(const EvaluationResult& result, TrackId id) {
  for (const TrackDiagnosis& d : result.diagnoses) {
    if (d.track_id == id) return d;
  }
  ADD_FAILURE() << "no diagnosis for track " << id;
  return result.diagnoses.front();
}

TEST(EvaluationTest, TruthDiagnosesSayWhyATruthIsNotComplete) {
  // Six truths far apart in y (0, 100, ..., 500), frames 0-9 each:
  //   1 complete; 2 fragmented at frame 5 (two correct pieces, one frame
  //   missing); 3 partial (frames 0-2 missing); 4 a track with a ghost frame
  //   at 6; 5 a track that switches to truth 6 at frame 5; 6 missed otherwise.
  const TrackSet truth = Set({Line(1, 0, 9, 0), Line(2, 0, 9, 100), Line(3, 0, 9, 200),
                              Line(4, 0, 9, 300), Line(5, 0, 9, 400), Line(6, 0, 9, 500)});
  Track ghost = Line(14, 0, 9, 300);
  ghost.points[6].position.y() += 5.0;
  Track switched = Line(15, 0, 4, 400);
  for (const TrackPoint& p : Line(0, 5, 9, 500).points) switched.points.push_back(p);
  const TrackSet tracks = Set({Line(11, 0, 9, 0), Line(12, 0, 4, 100), Line(13, 6, 9, 100),
                               Line(16, 3, 9, 200), ghost, switched});
  const EvaluationResult r = Evaluate(truth, tracks, UnitKappa());
  ASSERT_EQ(r.truth_diagnoses.size(), 6u);
  const auto& d = r.truth_diagnoses;
  EXPECT_EQ(d[0].outcome, TruthOutcome::kComplete);
  EXPECT_EQ(d[0].missing_start + d[0].missing_middle + d[0].missing_end, 0);
  EXPECT_EQ(d[1].outcome, TruthOutcome::kFragmented);
  EXPECT_EQ(d[1].pieces, 2);
  EXPECT_EQ(d[1].missing_middle, 1);
  EXPECT_EQ(d[1].middle_runs, 1);
  EXPECT_EQ(d[2].outcome, TruthOutcome::kPartial);
  EXPECT_EQ(d[2].missing_start, 3);
  EXPECT_EQ(d[3].outcome, TruthOutcome::kGhostFrames);
  EXPECT_EQ(d[3].wrong_tracks, 1);
  EXPECT_EQ(d[3].missing_start, 10);  // nothing credited
  EXPECT_EQ(d[4].outcome, TruthOutcome::kSwitch);
  // The switching track is as close to truths 5 and 6 (five frames each);
  // the tie goes to the lower id, so it follows truth 5 and truth 6 is missed.
  EXPECT_EQ(d[5].outcome, TruthOutcome::kMissed);
  const std::string table = FormatTruthDiagnosisTable(r);
  EXPECT_NE(table.find("fragmented"), std::string::npos);
  EXPECT_NE(table.find("all"), std::string::npos);
}

TEST(EvaluationTest, FaultsSayWhatGoesWrongInPlainWords) {
  // Truths far apart in y (0, 100, ..., 400), frames 0-9 each:
  //   11 follows 1 throughout; 12 covers frames 3-9 of 2; 13 copies frames
  //   2-5 of 1 (a duplicate of 11); 14 follows 3 but is off it at frames 6
  //   and 8; 15 is on 4 for frames 0-3, near nothing at 4, then on 5;
  //   16 is nowhere near any truth.
  const TrackSet truth = Set({Line(1, 0, 9, 0), Line(2, 0, 9, 100), Line(3, 0, 9, 200),
                              Line(4, 0, 9, 300), Line(5, 0, 9, 400)});
  Track stray = Line(14, 0, 9, 200);
  stray.points[6].position.y() += 5.0;
  stray.points[8].position.y() += 5.0;
  Track switched = Line(15, 0, 3, 300);
  switched.points.push_back(WorldPoint(4, 40, 350));
  for (const TrackPoint& p : Line(0, 5, 9, 400).points) switched.points.push_back(p);
  const TrackSet tracks = Set({Line(11, 0, 9, 0), Line(12, 3, 9, 100), Line(13, 2, 5, 0, 0.1),
                               stray, switched, Line(16, 0, 6, 1000)});
  const EvaluationResult r = Evaluate(truth, tracks, UnitKappa());

  const TrackDiagnosis& complete = DiagnosisOf(r, 11);
  EXPECT_EQ(complete.fault, TrackFault::kNone);
  EXPECT_FALSE(complete.fault_frame.has_value());
  EXPECT_EQ(complete.truth_length, 10);

  const TrackDiagnosis& incomplete = DiagnosisOf(r, 12);
  EXPECT_EQ(incomplete.verdict, TrackVerdict::kCorrect);
  EXPECT_EQ(incomplete.fault, TrackFault::kNone);
  EXPECT_EQ(incomplete.length, 7);  // "covers 7 of 10 frames"
  EXPECT_EQ(incomplete.truth_length, 10);

  const TrackDiagnosis& duplicate = DiagnosisOf(r, 13);
  EXPECT_EQ(duplicate.fault, TrackFault::kDuplicate);
  EXPECT_EQ(duplicate.duplicate_of, 11);
  EXPECT_EQ(duplicate.fault_frame, 2);

  // Not "false" like a ghost: on its object on 8 of 10 frames.
  const TrackDiagnosis& strays = DiagnosisOf(r, 14);
  EXPECT_EQ(strays.verdict, TrackVerdict::kFalse);
  EXPECT_EQ(strays.fault, TrackFault::kStray);
  EXPECT_EQ(strays.fault_frame, 6);
  EXPECT_EQ(strays.stray_frames, 2);
  EXPECT_EQ(strays.switches, 0);
  EXPECT_EQ(strays.matched_frames, 8);

  // The switch is where it is on the other object, after the frame near none.
  const TrackDiagnosis& switches = DiagnosisOf(r, 15);
  EXPECT_EQ(switches.fault, TrackFault::kSwitch);
  EXPECT_EQ(switches.fault_frame, 5);
  EXPECT_EQ(switches.switch_from, 4);
  EXPECT_EQ(switches.switch_to, 5);
  EXPECT_EQ(switches.switches, 1);
  EXPECT_EQ(switches.stray_frames, 1);

  const TrackDiagnosis& ghost = DiagnosisOf(r, 16);
  EXPECT_EQ(ghost.fault, TrackFault::kGhost);
  EXPECT_FALSE(ghost.truth_id.has_value());
  EXPECT_EQ(ghost.truth_length, 0);
  EXPECT_EQ(ghost.fault_frame, 0);

  const nlohmann::json json = EvaluationToJson(r);
  for (const nlohmann::json& d : json.at("diagnoses")) {
    if (d.at("track_id") == 15) {
      EXPECT_EQ(d.at("fault"), "switch");
      EXPECT_EQ(d.at("fault_frame"), 5);
    }
    if (d.at("track_id") == 11) {
      EXPECT_TRUE(d.at("fault_frame").is_null());
    }
  }
}

TEST(EvaluationTest, SwitchKeepsTheObjectWhileStillClose) {
  // Truths 1 (y = 0) and 2 (y = 1.5) run side by side. The track is on 1 at
  // frames 0-2, passes nearer to 2 at frames 3-4 while still within kappa of
  // 1, and is near 2 only from frame 5 on: one switch, at frame 5 (not at 3,
  // where the nearest object changed).
  const TrackSet truth = Set({Line(1, 0, 9, 0), Line(2, 0, 9, 1.5)});
  Track track = Line(9, 0, 9, 0);
  for (int f : {3, 4}) track.points[f].position.y() = 0.8;
  for (int f : {5, 6}) track.points[f].position.y() = 1.2;
  for (int f = 7; f <= 9; ++f) track.points[f].position.y() = 1.5;
  const EvaluationResult r = Evaluate(truth, Set({track}), UnitKappa());
  const TrackDiagnosis& d = DiagnosisOf(r, 9);
  EXPECT_EQ(d.verdict, TrackVerdict::kFalse);
  EXPECT_EQ(d.fault, TrackFault::kSwitch);
  EXPECT_EQ(d.fault_frame, 5);
  EXPECT_EQ(d.switch_from, 1);
  EXPECT_EQ(d.switch_to, 2);
  EXPECT_EQ(d.switches, 1);
  EXPECT_EQ(d.stray_frames, 0);
}

TEST(EvaluationTest, PerfectReconstructionScoresOne) {
  const TrackSet truth = Set({Line(1, 0, 9, 0), Line(2, 3, 7, 100)});
  const EvaluationResult r = Evaluate(truth, truth, UnitKappa());
  EXPECT_EQ(r.ct, 1);
  EXPECT_EQ(r.cp, 1);
  EXPECT_EQ(r.pr, 1);
  EXPECT_EQ(r.mota, 1);
  EXPECT_EQ(r.motp, 0);
  EXPECT_EQ(r.idf1, 1);
  EXPECT_EQ(r.id_switches, 0);
  EXPECT_EQ(r.fragmentations, 0);
  EXPECT_EQ(r.truth_length, 15);
  EXPECT_EQ(r.complete_tracks, 2);
  EXPECT_EQ(DiagnosisOf(r, 2).verdict, TrackVerdict::kComplete);
  EXPECT_FALSE(DiagnosisOf(r, 2).first_error_frame.has_value());
}

TEST(EvaluationTest, DuplicateCoveringCreditedFramesIsFalse) {
  // Truth A (0..9, y=0) and B (0..9, y=100). r1 = A, r3 = B exactly; r2 is a
  // copy of A on frames 2..5, 0.1 off. Longest first: r1 claims A, so r2 is a
  // duplicate. L_g = 20, L_r = 24, L_c = 20: CT 1, CP 1, PR 20/24.
  // CLEAR-MOT: r2 is a false positive on 4 frames: MOTA = 1 - 4/20 = 0.8.
  // IDF1: A-r1 10 + B-r3 10 = 20; 2*20 / (20 + 24) = 40/44.
  const TrackSet truth = Set({Line(10, 0, 9, 0), Line(11, 0, 9, 100)});
  const TrackSet tracks = Set({Line(1, 0, 9, 0), Line(2, 2, 5, 0, 0.1), Line(3, 0, 9, 100)});
  const EvaluationResult r = Evaluate(truth, tracks, UnitKappa());
  EXPECT_DOUBLE_EQ(r.ct, 1.0);
  EXPECT_DOUBLE_EQ(r.cp, 1.0);
  EXPECT_DOUBLE_EQ(r.pr, 20.0 / 24.0);
  EXPECT_EQ(r.duplicate_tracks, 1);
  EXPECT_EQ(r.correct_tracks, 2);
  EXPECT_EQ(r.false_positives, 4);
  EXPECT_EQ(r.misses, 0);
  EXPECT_DOUBLE_EQ(r.mota, 0.8);
  EXPECT_DOUBLE_EQ(r.motp, 0.0);
  EXPECT_DOUBLE_EQ(r.idf1, 40.0 / 44.0);
  const TrackDiagnosis& d = DiagnosisOf(r, 2);
  EXPECT_EQ(d.verdict, TrackVerdict::kDuplicate);
  EXPECT_EQ(d.truth_id, 10);
  EXPECT_EQ(d.first_error_frame, 2);
}

TEST(EvaluationTest, LongerDuplicateWinsTheCredit) {
  // Same truth; the shorter track 1 (frames 0..4) has the lower id, the
  // longer track 2 (0..9) claims first, so 1 is the duplicate:
  // L_c = 10, CT 10/10, CP 1/1, PR 10/15.
  const TrackSet truth = Set({Line(10, 0, 9, 0)});
  const TrackSet tracks = Set({Line(1, 0, 4, 0, 0.2), Line(2, 0, 9, 0, 0.3)});
  const EvaluationResult r = Evaluate(truth, tracks, UnitKappa());
  EXPECT_DOUBLE_EQ(r.ct, 1.0);
  EXPECT_DOUBLE_EQ(r.cp, 1.0);
  EXPECT_DOUBLE_EQ(r.pr, 10.0 / 15.0);
  EXPECT_EQ(DiagnosisOf(r, 1).verdict, TrackVerdict::kDuplicate);
  EXPECT_EQ(DiagnosisOf(r, 2).verdict, TrackVerdict::kComplete);
}

TEST(EvaluationTest, IdentitySwapMakesBothTracksFalse) {
  // r1 follows A on 0..4 then B on 5..9; r2 the opposite.
  // Paper: neither stays on one truth: CT = CP = PR = 0.
  // CLEAR-MOT: at frame 5 both truths change track: IDSW 2, MOTA 1 - 2/20.
  // IDF1: any one-to-one pairing shares 5 + 5 frames: 2*10 / 40 = 0.5.
  const TrackSet truth = Set({Line(10, 0, 9, 0), Line(11, 0, 9, 100)});
  Track r1 = Line(1, 0, 4, 0);
  Track r1_tail = Line(1, 5, 9, 100);
  r1.points.insert(r1.points.end(), r1_tail.points.begin(), r1_tail.points.end());
  Track r2 = Line(2, 0, 4, 100);
  Track r2_tail = Line(2, 5, 9, 0);
  r2.points.insert(r2.points.end(), r2_tail.points.begin(), r2_tail.points.end());
  const EvaluationResult r = Evaluate(truth, Set({r1, r2}), UnitKappa());
  EXPECT_EQ(r.ct, 0);
  EXPECT_EQ(r.cp, 0);
  EXPECT_EQ(r.pr, 0);
  EXPECT_EQ(r.false_tracks, 2);
  EXPECT_EQ(r.id_switches, 2);
  EXPECT_EQ(r.fragmentations, 0);
  EXPECT_DOUBLE_EQ(r.mota, 0.9);
  EXPECT_DOUBLE_EQ(r.idf1, 0.5);
  EXPECT_EQ(r.idtp, 10);
  const TrackDiagnosis& d = DiagnosisOf(r, 1);
  EXPECT_EQ(d.verdict, TrackVerdict::kFalse);
  EXPECT_EQ(d.truth_id, 10);  // 5 frames with each; the tie goes to the lower id
  EXPECT_EQ(d.matched_frames, 5);
  EXPECT_EQ(d.first_error_frame, 5);
}

TEST(EvaluationTest, FragmentedIntoTwoTracks) {
  // Truth A 0..9; r1 covers 0..3, r2 covers 6..9. Both correct, neither
  // complete: CT 8/10, CP 0, PR 1. CLEAR-MOT: FN 2, IDSW 1 (A moves to r2),
  // FRAG 1: MOTA = 1 - 3/10. IDF1: one partner, 4 frames: 8 / 18.
  const TrackSet truth = Set({Line(10, 0, 9, 0)});
  const TrackSet tracks = Set({Line(1, 0, 3, 0), Line(2, 6, 9, 0)});
  const EvaluationResult r = Evaluate(truth, tracks, UnitKappa());
  EXPECT_DOUBLE_EQ(r.ct, 0.8);
  EXPECT_EQ(r.cp, 0);
  EXPECT_EQ(r.pr, 1);
  EXPECT_EQ(r.correct_tracks, 2);
  EXPECT_EQ(r.misses, 2);
  EXPECT_EQ(r.id_switches, 1);
  EXPECT_EQ(r.fragmentations, 1);
  EXPECT_DOUBLE_EQ(r.mota, 0.7);
  EXPECT_DOUBLE_EQ(r.idf1, 8.0 / 18.0);
}

TEST(EvaluationTest, TrackWithGapIsCorrectButIncomplete) {
  // One track id with frames 0..3 and 6..9: correct (every frame of r is
  // within kappa) but its frames differ from A's. CT 0.8, CP 0, PR 1;
  // FN 2, no switch, FRAG 1: MOTA 0.8; IDF1 16/18.
  const TrackSet truth = Set({Line(10, 0, 9, 0)});
  Track r = Line(1, 0, 9, 0);
  r.RemovePoint(4);
  r.RemovePoint(5);
  const EvaluationResult result = Evaluate(truth, Set({r}), UnitKappa());
  EXPECT_DOUBLE_EQ(result.ct, 0.8);
  EXPECT_EQ(result.cp, 0);
  EXPECT_EQ(result.pr, 1);
  EXPECT_EQ(DiagnosisOf(result, 1).verdict, TrackVerdict::kCorrect);
  EXPECT_EQ(result.id_switches, 0);
  EXPECT_EQ(result.fragmentations, 1);
  EXPECT_DOUBLE_EQ(result.mota, 0.8);
  EXPECT_DOUBLE_EQ(result.idf1, 16.0 / 18.0);
}

TEST(EvaluationTest, TrackLongerThanItsTruthIsFalse) {
  // r exists at frame 10 where A does not: not "g exists at every t of r".
  const TrackSet truth = Set({Line(10, 0, 9, 0)});
  const EvaluationResult r = Evaluate(truth, Set({Line(1, 0, 10, 0)}), UnitKappa());
  EXPECT_EQ(r.ct, 0);
  EXPECT_EQ(r.false_tracks, 1);
  EXPECT_EQ(DiagnosisOf(r, 1).first_error_frame, 10);
  EXPECT_EQ(r.false_positives, 1);
}

TEST(EvaluationTest, SlightlyBeyondKappa) {
  // Default kappa 0.015. Truth A (y = 0) and B (y = 1), 5 frames each.
  // r1 is 0.0149 off A everywhere: complete. r2 equals B but is 0.0151 off
  // at frame 3: false. CT 5/10, CP 1/2, PR 5/10.
  // CLEAR-MOT: frame 3 has FN 1 and FP 1, B is fragmented once: MOTA 0.8;
  // MOTP = 5 * 0.0149 / 9. IDF1 = 2 * (5 + 4) / 20.
  const EvaluationOptions options;
  Track a = Line(10, 0, 4, 0);
  Track b = Line(11, 0, 4, 1);
  Track r1 = Line(1, 0, 4, 0, 0.0149);
  Track r2 = b;
  r2.id = 2;
  r2.points[3].position.x() += 0.0151;
  const EvaluationResult r = Evaluate(Set({a, b}), Set({r1, r2}), options);
  EXPECT_DOUBLE_EQ(r.ct, 0.5);
  EXPECT_DOUBLE_EQ(r.cp, 0.5);
  EXPECT_DOUBLE_EQ(r.pr, 0.5);
  EXPECT_EQ(r.misses, 1);
  EXPECT_EQ(r.false_positives, 1);
  EXPECT_EQ(r.fragmentations, 1);
  EXPECT_EQ(r.id_switches, 0);
  EXPECT_DOUBLE_EQ(r.mota, 0.8);
  EXPECT_NEAR(r.motp, 5 * 0.0149 / 9, 1e-12);
  EXPECT_DOUBLE_EQ(r.idf1, 0.9);
  const TrackDiagnosis& d = DiagnosisOf(r, 2);
  EXPECT_EQ(d.verdict, TrackVerdict::kFalse);
  EXPECT_EQ(d.truth_id, 11);
  EXPECT_EQ(d.matched_frames, 4);
  EXPECT_EQ(d.first_error_frame, 3);
  EXPECT_EQ(DiagnosisOf(r, 1).verdict, TrackVerdict::kComplete);
}

TEST(EvaluationTest, ClearMotKeepsPreviousMatchWhileValid) {
  // Frame 0: A at x=0, r1 at 0.5 -> r1-A. Frame 1: A at 0, B at 0.6, r1 at
  // 0.55, r2 at 0. The cheapest assignment would be r1-B, r2-A (0.05) and
  // switch A; keeping r1-A (still within kappa 1) gives r2-B and no switch.
  // MOTP = (0.5 + 0.55 + 0.6) / 3.
  Track a;
  a.id = 10;
  a.points = {WorldPoint(0, 0, 0), WorldPoint(1, 0, 0)};
  Track b;
  b.id = 11;
  b.points = {WorldPoint(1, 0.6, 0)};
  Track r1;
  r1.id = 1;
  r1.points = {WorldPoint(0, 0.5, 0), WorldPoint(1, 0.55, 0)};
  Track r2;
  r2.id = 2;
  r2.points = {WorldPoint(1, 0, 0)};
  const EvaluationResult r = Evaluate(Set({a, b}), Set({r1, r2}), UnitKappa());
  EXPECT_EQ(r.id_switches, 0);
  EXPECT_EQ(r.matches, 3);
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
  EXPECT_NEAR(r.motp, (0.5 + 0.55 + 0.6) / 3, 1e-12);
}

TEST(EvaluationTest, ClearMotPrefersMoreMatchesOverSmallerDistance) {
  // A at 0, B at 1.5; r1 at 0.9 (0.9 from A, 0.6 from B), r2 at 0.1 (near A
  // only). Matching r1-B and r2-A (2 matches) beats r1-... any single match.
  Track a;
  a.id = 10;
  a.points = {WorldPoint(0, 0, 0)};
  Track b;
  b.id = 11;
  b.points = {WorldPoint(0, 1.5, 0)};
  Track r1;
  r1.id = 1;
  r1.points = {WorldPoint(0, 0.9, 0)};
  Track r2;
  r2.id = 2;
  r2.points = {WorldPoint(0, 0.1, 0)};
  const EvaluationResult r = Evaluate(Set({a, b}), Set({r1, r2}), UnitKappa());
  EXPECT_EQ(r.matches, 2);
  EXPECT_EQ(r.misses, 0);
  EXPECT_NEAR(r.motp, (0.6 + 0.1) / 2, 1e-12);
}

TEST(EvaluationTest, EmptyInputsDefineZeroOverZero) {
  const TrackSet empty;
  const TrackSet truth = Set({Line(10, 0, 9, 0)});
  const TrackSet tracks = Set({Line(1, 0, 4, 50)});

  const EvaluationResult both = Evaluate(empty, empty, UnitKappa());
  EXPECT_EQ(both.ct, 1);
  EXPECT_EQ(both.cp, 1);
  EXPECT_EQ(both.pr, 1);
  EXPECT_EQ(both.mota, 1);
  EXPECT_EQ(both.motp, 0);
  EXPECT_EQ(both.idf1, 1);

  // No truth, 5 false points: CT, CP vacuously 1; PR 0; MOTA 1 - 5/max(0,1).
  const EvaluationResult no_truth = Evaluate(empty, tracks, UnitKappa());
  EXPECT_EQ(no_truth.ct, 1);
  EXPECT_EQ(no_truth.cp, 1);
  EXPECT_EQ(no_truth.pr, 0);
  EXPECT_EQ(no_truth.mota, -4);
  EXPECT_EQ(no_truth.idf1, 0);
  EXPECT_EQ(no_truth.false_tracks, 1);
  EXPECT_EQ(DiagnosisOf(no_truth, 1).first_error_frame, 0);
  EXPECT_FALSE(DiagnosisOf(no_truth, 1).truth_id.has_value());

  // No tracks: nothing found (CT, CP 0), nothing false (PR 1); MOTA 1 - 10/10.
  const EvaluationResult no_tracks = Evaluate(truth, empty, UnitKappa());
  EXPECT_EQ(no_tracks.ct, 0);
  EXPECT_EQ(no_tracks.cp, 0);
  EXPECT_EQ(no_tracks.pr, 1);
  EXPECT_EQ(no_tracks.mota, 0);
  EXPECT_EQ(no_tracks.idf1, 0);
}

TrackPoint ImagePoint(FrameIndex frame, double x, double y, double right_dx) {
  TrackPoint p;
  p.frame = frame;
  p.left = Eigen::Vector2d(x, y);
  p.right = Eigen::Vector2d(x + right_dx, y);
  return p;
}

TEST(EvaluationTest, ImageSpaceUsesTheLargerOfBothViews) {
  // kappa_px 3. r1 is 2 px off on the left and 2.5 px off on the right
  // (max 2.5: within). r2 is exact on the left but 3.5 px off on the right
  // (max 3.5: beyond, although the sum of views would also fail and the
  // mean 1.75 would pass).
  Track a, b, r1, r2;
  a.id = 10;
  b.id = 11;
  r1.id = 1;
  r2.id = 2;
  for (FrameIndex f = 0; f < 4; ++f) {
    a.points.push_back(ImagePoint(f, 10 * f, 100, 0));
    b.points.push_back(ImagePoint(f, 10 * f, 300, 0));
    TrackPoint p = ImagePoint(f, 10 * f + 2, 100, 0);
    p.right.x() = 10 * f + 2.5;
    r1.points.push_back(p);
    r2.points.push_back(ImagePoint(f, 10 * f, 300, f == 2 ? 3.5 : 0));
  }
  const TrackSet truth = Set({a, b});
  const TrackSet tracks = Set({r1, r2});
  EXPECT_EQ(ChooseEvaluationSpace(truth, tracks), EvaluationSpace::kImage);
  EvaluationOptions options;
  options.space = EvaluationSpace::kImage;
  const EvaluationResult r = Evaluate(truth, tracks, options);
  EXPECT_EQ(r.space, EvaluationSpace::kImage);
  EXPECT_EQ(r.kappa, 3.0);
  EXPECT_DOUBLE_EQ(r.ct, 0.5);
  EXPECT_EQ(DiagnosisOf(r, 1).verdict, TrackVerdict::kComplete);
  EXPECT_EQ(DiagnosisOf(r, 2).first_error_frame, 2);
  EXPECT_NEAR(DiagnosisOf(r, 1).mean_distance, 2.5, 1e-12);

  // The same sets lack 3D positions, which world evaluation needs.
  try {
    Evaluate(truth, tracks, EvaluationOptions());
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kValidation);
    EXPECT_NE(std::string(error.what()).find("no 3D position"), std::string::npos);
  }
}

TEST(EvaluationTest, ManyObjectsUseTheGridCorrectly) {
  // 200 tracks on a lattice with spacing 0.05 (> kappa) in 3D; each track is
  // reconstructed 0.01 off along a diagonal, crossing grid cell borders.
  std::vector<Track> truth_tracks, rec_tracks;
  for (int i = 0; i < 200; ++i) {
    Track g;
    g.id = i;
    Track r;
    r.id = 1000 + i;
    for (FrameIndex f = 0; f < 5; ++f) {
      TrackPoint p;
      p.frame = f;
      p.position = Eigen::Vector3d(0.05 * (i % 6), 0.05 * ((i / 6) % 6), 0.05 * (i / 36)) +
                   Eigen::Vector3d::Constant(0.003 * f);
      g.points.push_back(p);
      p.position += Eigen::Vector3d::Constant(0.01 / std::sqrt(3.0));
      r.points.push_back(p);
    }
    truth_tracks.push_back(g);
    rec_tracks.push_back(r);
  }
  const EvaluationResult r = Evaluate(Set(truth_tracks), Set(rec_tracks), EvaluationOptions());
  EXPECT_DOUBLE_EQ(r.ct, 1.0);
  EXPECT_DOUBLE_EQ(r.cp, 1.0);
  EXPECT_DOUBLE_EQ(r.idf1, 1.0);
  EXPECT_EQ(r.matches, 1000);
  EXPECT_NEAR(r.motp, 0.01, 1e-12);
}

TEST(EvaluationTest, InvalidOptionsAreRejected) {
  EvaluationOptions options;
  options.kappa = 0;
  options.kappa_px = std::nan("");
  EXPECT_EQ(options.Validate().size(), 2u);
  EXPECT_THROW(Evaluate(TrackSet(), TrackSet(), options), Error);
  EXPECT_TRUE(EvaluationOptions().Validate().empty());
}

TEST(EvaluationTest, SummaryTableAndJsonCarryTheFigures) {
  const TrackSet truth = Set({Line(10, 0, 9, 0)});
  const EvaluationResult r = Evaluate(truth, Set({Line(1, 0, 3, 0)}), UnitKappa());
  const std::string summary = FormatEvaluationSummary(r);
  EXPECT_NE(summary.find("CT 0.400 CP 0.000 PR 1.000"), std::string::npos) << summary;
  EXPECT_EQ(summary.find('\n'), std::string::npos);
  const std::string table = FormatEvaluationTable(r);
  EXPECT_NE(table.find("L_c 4 / L_g 10"), std::string::npos) << table;
  const nlohmann::json json = EvaluationToJson(r);
  EXPECT_DOUBLE_EQ(json.at("ct").get<double>(), 0.4);
  EXPECT_EQ(json.at("misses").get<int64_t>(), 6);
  ASSERT_EQ(json.at("diagnoses").size(), 1u);
  EXPECT_EQ(json.at("diagnoses")[0].at("verdict"), "correct");
  EXPECT_EQ(json.at("diagnoses")[0].at("truth_id"), 10);
  EXPECT_TRUE(json.at("diagnoses")[0].at("first_error_frame").is_null());
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(EvaluationTest, ReadTracksForEvaluationRejectsUnknownColumns) {
  const std::string good = WriteTemp("eval_good.csv", "track_id,frame,x,y,z\n1,0,0,0,0\n");
  EXPECT_EQ(ReadTracksForEvaluation(good).size(), 1u);
  const std::string typo = WriteTemp("eval_typo.csv", "track_id,frame,x,y,z,colour\n1,0,0,0,0,r\n");
  try {
    ReadTracksForEvaluation(typo);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse);
    EXPECT_EQ(error.location().file, typo);
    EXPECT_NE(std::string(error.what()).find("unknown column 'colour'"), std::string::npos);
  }
  const std::string twice = WriteTemp("eval_twice.csv", "track_id,frame,x,y,z,x\n1,0,0,0,0,0\n");
  EXPECT_THROW(ReadTracksForEvaluation(twice), Error);
  const std::string duplicate =
      WriteTemp("eval_dup.csv", "track_id,frame,x,y,z\n1,0,0,0,0\n1,0,0,0,0\n");
  EXPECT_THROW(ReadTracksForEvaluation(duplicate), Error);
}

}  // namespace
}  // namespace swarmtrack

#include "core/tracks/track_edits.h"

#include "core/base/error.h"
#include "core/geometry/protocol_rig.h"
#include "core/geometry/test_rigs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace swarmtrack {
namespace {

// A point on a smooth path inside the protocol cube, with its projections.
TrackPoint MakePoint(const StereoRig& rig, TrackId id, FrameIndex frame) {
  TrackPoint point;
  point.frame = frame;
  const double t = 0.05 * frame + 0.7 * static_cast<double>(id);
  point.position = Eigen::Vector3d(0.5 + 0.3 * std::cos(t), 0.5 + 0.3 * std::sin(1.3 * t),
                                   0.5 + 0.2 * std::sin(0.7 * t + id));
  point.left = rig.left.Project(point.position);
  point.right = rig.right.Project(point.position);
  return point;
}

Track MakeTrack(const StereoRig& rig, TrackId id, FrameIndex first, FrameIndex last,
                std::string label = "") {
  Track track{id, std::move(label), {}};
  for (FrameIndex f = first; f <= last; ++f) track.points.push_back(MakePoint(rig, id, f));
  return track;
}

// The invariants every edit must keep.
void ExpectInvariants(const TrackSet& tracks, const StereoRig& rig) {
  EXPECT_TRUE(tracks.CheckInvariants().empty()) << tracks.CheckInvariants().front();
  for (const Track& track : tracks.tracks()) {
    EXPECT_FALSE(track.empty()) << "track " << track.id;
    for (const TrackPoint& point : track.points) {
      if (!point.HasPosition() || point.HasFlag(kFlagInterpolated)) continue;
      if (point.HasLeft()) {
        EXPECT_LT((rig.left.Project(point.position) - point.left).norm(), 1e-3)
            << "track " << track.id << " frame " << point.frame;
      }
      if (point.HasRight()) {
        EXPECT_LT((rig.right.Project(point.position) - point.right).norm(), 1e-3)
            << "track " << track.id << " frame " << point.frame;
      }
    }
  }
}

class TrackEditsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    rig_ = MakeProtocolRig();
    tracks_.Add(MakeTrack(rig_, 1, 0, 9, "fly"));
    tracks_.Add(MakeTrack(rig_, 2, 5, 14));
    tracks_.Add(MakeTrack(rig_, 4, 20, 24));
    original_ = tracks_;
  }

  // Applies an edit, checks the invariants, undoes it and checks the exact
  // original is back, then redoes it; returns the edited set.
  TrackSet ApplyUndoRedo(const TrackEdit& edit) {
    EXPECT_EQ(tracks_, original_) << "the edit function changed nothing yet";
    ApplyEdit(&tracks_, edit);
    ExpectInvariants(tracks_, rig_);
    const TrackSet edited = tracks_;
    RevertEdit(&tracks_, edit);
    EXPECT_EQ(tracks_, original_);
    ApplyEdit(&tracks_, edit.Inverse().Inverse());
    EXPECT_EQ(tracks_, edited);
    ApplyEdit(&tracks_, edit.Inverse());
    EXPECT_EQ(tracks_, original_);
    ApplyEdit(&tracks_, edit);
    return edited;
  }

  void ExpectInvalid(const std::function<void()>& request, const std::string& words) {
    try {
      request();
      ADD_FAILURE() << "expected Error(kInvalidArgument) mentioning '" << words << "'";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ErrorCode::kInvalidArgument);
      EXPECT_NE(error.message().find(words), std::string::npos) << error.message();
    }
    EXPECT_EQ(tracks_, original_);
  }

  StereoRig rig_;
  TrackSet tracks_;
  TrackSet original_;
};

TEST_F(TrackEditsTest, SplitMakesTwoTracksWithTheNextFreeIdOrAGivenOne) {
  const TrackEdit edit = SplitTrack(tracks_, 1, 4);
  EXPECT_EQ(edit.AffectedIds(), (std::vector<TrackId>{1, 5}));
  const TrackSet edited = ApplyUndoRedo(edit);
  ASSERT_EQ(edited.size(), 4u);
  EXPECT_EQ(edited.Find(1)->FirstFrame(), 0);
  EXPECT_EQ(edited.Find(1)->LastFrame(), 3);
  EXPECT_EQ(edited.Find(5)->FirstFrame(), 4);
  EXPECT_EQ(edited.Find(5)->LastFrame(), 9);
  EXPECT_EQ(edited.Find(5)->label, "fly");
  EXPECT_EQ(*edited.Find(5)->At(7), original_.Find(1)->points[7]);

  tracks_ = original_;
  const TrackSet given = ApplyUndoRedo(SplitTrack(tracks_, 1, 9, 3));
  EXPECT_EQ(given.Find(3)->size(), 1u);
}

TEST_F(TrackEditsTest, SplitRejectsBadRequests) {
  ExpectInvalid([&] { SplitTrack(tracks_, 1, 0); }, "after its first frame 0");
  ExpectInvalid([&] { SplitTrack(tracks_, 1, 10); }, "at most its last frame 9");
  ExpectInvalid([&] { SplitTrack(tracks_, 7, 3); }, "there is no track 7");
  ExpectInvalid([&] { SplitTrack(tracks_, 1, 3, 2); }, "already used");
}

TEST_F(TrackEditsTest, MergeResolvesOverlapsByChoice) {
  // Tracks 1 (0-9) and 2 (5-14) overlap on 5-9.
  const TrackSet keep_a = ApplyUndoRedo(MergeTracks(tracks_, 1, 2, {MergeOverlap::kKeepA}));
  ASSERT_EQ(keep_a.size(), 2u);
  EXPECT_EQ(keep_a.Find(2), nullptr);
  const Track& merged_a = *keep_a.Find(1);
  EXPECT_EQ(merged_a.size(), 15u);
  EXPECT_EQ(merged_a.label, "fly");
  EXPECT_EQ(*merged_a.At(7), *original_.Find(1)->At(7));
  EXPECT_EQ(*merged_a.At(12), *original_.Find(2)->At(12));

  tracks_ = original_;
  const TrackSet keep_b = ApplyUndoRedo(MergeTracks(tracks_, 1, 2, {MergeOverlap::kKeepB}));
  EXPECT_EQ(*keep_b.Find(1)->At(7), *original_.Find(2)->At(7));

  tracks_ = original_;
  const TrackSet average =
      ApplyUndoRedo(MergeTracks(tracks_, 1, 2, {MergeOverlap::kAverage}, &rig_));
  const TrackPoint& mean = *average.Find(1)->At(7);
  const TrackPoint& pa = *original_.Find(1)->At(7);
  const TrackPoint& pb = *original_.Find(2)->At(7);
  EXPECT_LT((mean.position - 0.5 * (pa.position + pb.position)).norm(), 1e-15);
  EXPECT_EQ(mean.left, rig_.left.Project(mean.position));
  EXPECT_EQ(mean.right, rig_.right.Project(mean.position));
  EXPECT_EQ(mean.left_index, -1);
}

TEST_F(TrackEditsTest, MergeJoinsTheGapBetweenTheTracksByInterpolation) {
  // Track 2 ends at 14, track 4 starts at 20: frames 15-19 are filled.
  MergeOptions options;
  options.join_gaps = true;
  const TrackSet edited = ApplyUndoRedo(MergeTracks(tracks_, 2, 4, options, &rig_));
  const Track& merged = *edited.Find(2);
  EXPECT_EQ(merged.size(), 20u);
  for (FrameIndex f = 15; f <= 19; ++f) {
    const TrackPoint* point = merged.At(f);
    ASSERT_NE(point, nullptr) << f;
    EXPECT_TRUE(point->HasFlag(kFlagInterpolated));
    const double u = (f - 14) / 6.0;
    const Eigen::Vector3d expected =
        (1 - u) * original_.Find(2)->At(14)->position + u * original_.Find(4)->At(20)->position;
    EXPECT_LT((point->position - expected).norm(), 1e-12);
    EXPECT_LT((rig_.left.Project(point->position) - point->left).norm(), 1e-9);
  }
  ExpectInvalid([&] { MergeTracks(tracks_ = original_, 2, 2, {}); }, "with itself");
}

TEST_F(TrackEditsTest, SwapExchangesThePointsFromAFrameOn) {
  const TrackSet edited = ApplyUndoRedo(SwapTracks(tracks_, 1, 2, 8));
  const Track& one = *edited.Find(1);
  const Track& two = *edited.Find(2);
  EXPECT_EQ(one.label, "fly");
  EXPECT_EQ(one.FirstFrame(), 0);
  EXPECT_EQ(one.LastFrame(), 14);
  EXPECT_EQ(*one.At(7), *original_.Find(1)->At(7));
  EXPECT_EQ(*one.At(8), *original_.Find(2)->At(8));
  EXPECT_EQ(two.FirstFrame(), 5);
  EXPECT_EQ(two.LastFrame(), 9);
  EXPECT_EQ(*two.At(9), *original_.Find(1)->At(9));
  ExpectInvalid([&] { SwapTracks(tracks_ = original_, 1, 2, 30); }, "neither has a point");
}

TEST_F(TrackEditsTest, SwapThatEmptiesATrackRemovesIt) {
  // Track 4 starts at 20: swapping from 0 with track 1 moves all of 4 into 1 and all of 1 into 4.
  const TrackSet edited = ApplyUndoRedo(SwapTracks(tracks_, 1, 4, 0));
  EXPECT_EQ(edited.Find(1)->FirstFrame(), 20);
  EXPECT_EQ(edited.Find(4)->LastFrame(), 9);
  tracks_ = original_;
  const TrackSet emptied = ApplyUndoRedo(SwapTracks(tracks_, 1, 4, 15));
  EXPECT_EQ(emptied.Find(4), nullptr);
  EXPECT_EQ(emptied.Find(1)->size(), 15u);
}

TEST_F(TrackEditsTest, RelabelChangesIdAndLabelAndRefusesDuplicates) {
  const TrackSet edited = ApplyUndoRedo(RelabelTrack(tracks_, 2, 9, std::string("bee")));
  EXPECT_EQ(edited.Find(2), nullptr);
  EXPECT_EQ(edited.Find(9)->label, "bee");
  EXPECT_EQ(edited.Find(9)->points, original_.Find(2)->points);
  ExpectInvalid([&] { RelabelTrack(tracks_ = original_, 2, 4, std::nullopt); },
                "another track already has it");
  ExpectInvalid([&] { RelabelTrack(tracks_, 2, -3, std::nullopt); }, ">= 0");
}

TEST_F(TrackEditsTest, DeleteATrackOrARangeOfPoints) {
  EXPECT_EQ(ApplyUndoRedo(DeleteTrack(tracks_, 2)).size(), 2u);
  tracks_ = original_;
  const TrackSet edited = ApplyUndoRedo(DeletePoints(tracks_, 1, 3, 5));
  EXPECT_EQ(edited.Find(1)->size(), 7u);
  EXPECT_EQ(edited.Find(1)->At(4), nullptr);
  tracks_ = original_;
  EXPECT_EQ(ApplyUndoRedo(DeletePoints(tracks_, 4, 0, 100)).Find(4), nullptr);
  ExpectInvalid([&] { DeletePoints(tracks_ = original_, 4, 0, 19); }, "no point in frames");
}

TEST_F(TrackEditsTest, VerifyAllOrARange) {
  const TrackSet all = ApplyUndoRedo(SetVerified(tracks_, 1, true));
  for (const TrackPoint& point : all.Find(1)->points) EXPECT_TRUE(point.HasFlag(kFlagVerified));
  tracks_ = original_;
  const TrackSet range = ApplyUndoRedo(SetVerified(tracks_, 2, true, 6, 7));
  EXPECT_FALSE(range.Find(2)->At(5)->HasFlag(kFlagVerified));
  EXPECT_TRUE(range.Find(2)->At(6)->HasFlag(kFlagVerified));
  EXPECT_TRUE(range.Find(2)->At(7)->HasFlag(kFlagVerified));
  EXPECT_FALSE(range.Find(2)->At(8)->HasFlag(kFlagVerified));
  ExpectInvalid([&] { SetVerified(tracks_ = original_, 2, true, 30, 40); }, "no point in frames");
}

TEST_F(TrackEditsTest, CorrectPointRetriangulatesSnapsAndReportsTheError) {
  // Move track 1's point at frame 3 to where another 3D point projects.
  const Eigen::Vector3d target(0.4, 0.6, 0.45);
  const Eigen::Vector2d left = rig_.left.Project(target);
  const Eigen::Vector2d right = rig_.right.Project(target);
  const PointEditResult moved_left =
      CorrectPoint(tracks_, rig_, 1, 3, View::kLeft, left, nullptr, {});
  // The right view still sees the old point: the error is large but reported.
  EXPECT_GT(moved_left.left_error_px + moved_left.right_error_px, 1.0);
  ApplyEdit(&tracks_, moved_left.edit);
  std::vector<Detection> detections(3);
  detections[0] = {right.x() + 30, right.y(), 5, 0.5, false};
  detections[1] = {right.x() + 1.5, right.y() - 1.0, 5, 0.5, false};
  detections[2] = {right.x() - 4, right.y(), 5, 0.5, false};
  PointEditOptions options;
  options.snap_radius_px = 3.0;
  const PointEditResult moved_right = CorrectPoint(
      tracks_, rig_, 1, 3, View::kRight, right + Eigen::Vector2d(1.4, -0.9), &detections, options);
  EXPECT_EQ(moved_right.right_snapped, 1);
  EXPECT_EQ(moved_right.point.right_index, 1);
  EXPECT_EQ(moved_right.point.right, Eigen::Vector2d(detections[1].x, detections[1].y));
  EXPECT_TRUE(moved_right.point.HasFlag(kFlagManual));
  const Triangulation expected = Triangulate(rig_, left, moved_right.point.right);
  EXPECT_LT((moved_right.point.position - expected.point).norm(), 1e-12);
  EXPECT_NEAR(moved_right.left_error_px, expected.left_error_px, 1e-12);
  // Snapped 1.8 px away from the true projection: the residual is small but not zero.
  EXPECT_GT(moved_right.left_error_px + moved_right.right_error_px, 0.01);
  EXPECT_LT(moved_right.left_error_px + moved_right.right_error_px, 2.0);

  // Exactly consistent positions give a zero error, and undo restores the point.
  tracks_ = original_;
  const PointEditResult exact =
      CorrectPoint(tracks_, rig_, 2, 5, View::kLeft, original_.Find(2)->At(5)->left, nullptr, {});
  EXPECT_LT(exact.left_error_px, 1e-6);
  EXPECT_EQ(exact.point.left_index, -1);
  ApplyUndoRedo(exact.edit);

  ExpectInvalid(
      [&] { CorrectPoint(tracks_ = original_, rig_, 1, 15, View::kLeft, left, nullptr, {}); },
      "no point at frame 15");
  ExpectInvalid(
      [&] { CorrectPoint(tracks_, rig_, 1, 2, View::kLeft, Eigen::Vector2d(NAN, 1), nullptr, {}); },
      "not finite");
}

TEST_F(TrackEditsTest, CorrectPointInAWeakRigKeepsNo3D) {
  StereoRig weak = rig_;
  weak.weak = true;
  const PointEditResult result =
      CorrectPoint(tracks_, weak, 1, 3, View::kLeft, Eigen::Vector2d(100, 200), nullptr, {});
  EXPECT_FALSE(result.point.HasPosition());
  EXPECT_TRUE(std::isnan(result.left_error_px));
  ApplyUndoRedo(result.edit);
}

TEST_F(TrackEditsTest, AddPointSnapsTheRightClickNearTheEpipolarCurve) {
  const StereoRig rig = MakeDistortedProtocolRig();
  const Eigen::Vector3d target(0.55, 0.45, 0.5);
  const Eigen::Vector2d left = rig.left.Project(target);
  const Eigen::Vector2d right = rig.right.Project(target);
  std::vector<Detection> right_detections(2);
  // Nearest to the click but 6 px off the epipolar curve: not a candidate.
  const Eigen::Vector2d off = right + Eigen::Vector2d(-0.3, 6.0);
  right_detections[0] = {off.x(), off.y(), 4, 0.5, false};
  right_detections[1] = {right.x(), right.y(), 4, 0.5, false};
  PointEditOptions options;
  options.snap_radius_px = 8.0;
  options.epipolar_tolerance_px = 2.0;
  const Eigen::Vector2d click = right + Eigen::Vector2d(-0.3, 4.5);
  ASSERT_LT((off - click).norm(), (right - click).norm());
  const PointEditResult added =
      AddPoint(tracks_, rig, 4, 25, left, click, nullptr, &right_detections, options);
  EXPECT_EQ(added.right_snapped, 1);
  EXPECT_LT((added.point.position - target).norm(), 1e-6);
  EXPECT_TRUE(added.point.HasFlag(kFlagManual));
  EXPECT_LT(added.left_error_px, 1e-4);
  ApplyEdit(&tracks_, added.edit);
  EXPECT_EQ(tracks_.Find(4)->LastFrame(), 25);
  RevertEdit(&tracks_, added.edit);
  EXPECT_EQ(tracks_, original_);

  // Without an id: a new track.
  const PointEditResult created =
      AddPoint(tracks_, rig, std::nullopt, 3, left, right, nullptr, nullptr, options);
  EXPECT_EQ(created.edit.AffectedIds(), (std::vector<TrackId>{5}));
  ApplyEdit(&tracks_, created.edit);
  EXPECT_EQ(tracks_.Find(5)->size(), 1u);
  RevertEdit(&tracks_, created.edit);
  EXPECT_EQ(tracks_, original_);

  ExpectInvalid([&] { AddPoint(tracks_, rig, 1, 3, left, right, nullptr, nullptr, {}); },
                "already has a point at frame 3");
  // Image positions of a point behind both cameras.
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  const Eigen::Vector3d behind =
      centre + 2.0 * (0.5 * (rig.left.Center() + rig.right.Center()) - centre);
  const Eigen::Vector2d behind_left = rig.left.Project(behind);
  const Eigen::Vector2d behind_right = rig.right.Project(behind);
  ExpectInvalid(
      [&] { AddPoint(tracks_, rig, 1, 30, behind_left, behind_right, nullptr, nullptr, {}); },
      "do not triangulate");
}

TEST_F(TrackEditsTest, InterpolateAGapLinearAndCubic) {
  // Remove frames 3-6 of track 1, then fill them back.
  ApplyEdit(&tracks_, DeletePoints(tracks_, 1, 3, 6));
  original_ = tracks_;
  const TrackSet linear =
      ApplyUndoRedo(InterpolateGap(tracks_, 1, 4, InterpolationMethod::kLinear, &rig_));
  const TrackSet catmull =
      (tracks_ = original_,
       ApplyUndoRedo(InterpolateGap(tracks_, 1, 5, InterpolationMethod::kCatmullRom, &rig_)));
  const TrackSet natural =
      (tracks_ = original_,
       ApplyUndoRedo(InterpolateGap(tracks_, 1, 3, InterpolationMethod::kNaturalCubic, &rig_)));
  const Track truth = MakeTrack(rig_, 1, 0, 9);
  double error[3] = {0, 0, 0};
  int method = 0;
  for (const TrackSet* set : {&linear, &catmull, &natural}) {
    const Track& track = *set->Find(1);
    ASSERT_EQ(track.size(), 10u);
    for (FrameIndex f = 3; f <= 6; ++f) {
      const TrackPoint& point = *track.At(f);
      EXPECT_TRUE(point.HasFlag(kFlagInterpolated));
      EXPECT_LT((rig_.right.Project(point.position) - point.right).norm(), 1e-9);
      error[method] = std::max(error[method], (point.position - truth.At(f)->position).norm());
    }
    ++method;
  }
  // The path curves: the cubic fits beat the straight line.
  EXPECT_GT(error[0], 1e-3);
  EXPECT_LT(error[1], 0.5 * error[0]);
  EXPECT_LT(error[2], 0.5 * error[0]);
  // Linear interpolation is exact at the endpoints' mean.
  ExpectInvalid([&] { InterpolateGap(tracks_ = original_, 1, 2, InterpolationMethod::kLinear); },
                "not inside a gap");
  ExpectInvalid([&] { InterpolateGap(tracks_, 1, 12, InterpolationMethod::kLinear); },
                "not inside a gap");
}

TEST_F(TrackEditsTest, InterpolateWithoutARigLeavesImagePositionsUnknown) {
  ApplyEdit(&tracks_, DeletePoints(tracks_, 2, 8, 8));
  original_ = tracks_;
  const TrackSet edited =
      ApplyUndoRedo(InterpolateGap(tracks_, 2, 8, InterpolationMethod::kLinear, nullptr));
  EXPECT_TRUE(edited.Find(2)->At(8)->HasPosition());
  EXPECT_FALSE(edited.Find(2)->At(8)->HasLeft());
}

TEST_F(TrackEditsTest, InterpolateImagePositionsInAWeakProject) {
  TrackSet weak_tracks;
  Track track{3, "", {}};
  for (FrameIndex f : {0, 4}) {
    TrackPoint point;
    point.frame = f;
    point.left = Eigen::Vector2d(10.0 * f, 20.0);
    point.right = Eigen::Vector2d(5.0, 2.0 * f);
    track.points.push_back(point);
  }
  weak_tracks.Add(track);
  const TrackEdit edit = InterpolateGap(weak_tracks, 3, 1, InterpolationMethod::kCatmullRom);
  ApplyEdit(&weak_tracks, edit);
  const TrackPoint& point = *weak_tracks.Find(3)->At(1);
  EXPECT_FALSE(point.HasPosition());
  EXPECT_NEAR(point.left.x(), 10.0, 1e-12);
  EXPECT_NEAR(point.right.y(), 2.0, 1e-12);
}

TEST_F(TrackEditsTest, ApplyRefusesAnEditOfAnotherState) {
  const TrackEdit split = SplitTrack(tracks_, 1, 4);
  ApplyEdit(&tracks_, split);
  const TrackSet after = tracks_;
  try {
    ApplyEdit(&tracks_, split);
    ADD_FAILURE() << "applying twice must fail";
  } catch (const Error& error) {
    EXPECT_NE(error.message().find("has changed"), std::string::npos) << error.message();
  }
  EXPECT_EQ(tracks_, after);
}

TEST_F(TrackEditsTest, ComposedEditsUndoAsOne) {
  // A drag of the left point in three steps along the right point's ray (so
  // 2D and 3D stay consistent), then a split of the dragged track.
  const Eigen::Vector3d centre = rig_.right.Center();
  const Eigen::Vector3d start = original_.Find(1)->At(3)->position;
  const auto left_at = [&](double s) { return rig_.left.Project(centre + s * (start - centre)); };
  TrackEdit composed =
      CorrectPoint(tracks_, rig_, 1, 3, View::kLeft, left_at(0.98), nullptr, {}).edit;
  TrackSet scratch = tracks_;
  ApplyEdit(&scratch, composed);
  for (const double s : {1.01, 1.04}) {
    const TrackEdit step =
        CorrectPoint(scratch, rig_, 1, 3, View::kLeft, left_at(s), nullptr, {}).edit;
    ApplyEdit(&scratch, step);
    composed = ComposeEdits(composed, step);
  }
  const TrackEdit split = SplitTrack(scratch, 1, 5);
  ApplyEdit(&scratch, split);
  composed = ComposeEdits(composed, split);
  EXPECT_EQ(composed.AffectedIds(), (std::vector<TrackId>{1, 5}));
  const TrackSet edited = ApplyUndoRedo(composed);
  EXPECT_EQ(edited, scratch);
  EXPECT_EQ(edited.Find(1)->At(3)->left, left_at(1.04));
  EXPECT_LT((edited.Find(1)->At(3)->position - (centre + 1.04 * (start - centre))).norm(), 1e-6);
}

// One random valid-or-invalid request on a random track.
TrackEdit RandomEdit(const TrackSet& tracks, const StereoRig& rig, std::mt19937& random) {
  const auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
  const auto pick_id = [&]() -> TrackId {
    if (tracks.empty() || pick(20) == 0) return 1000 + pick(5);  // sometimes unknown
    return tracks.tracks()[pick(static_cast<int>(tracks.size()))].id;
  };
  const auto frame_of = [&](TrackId id) -> FrameIndex {
    const Track* track = tracks.Find(id);
    if (track == nullptr) return pick(50);
    return track->FirstFrame() + pick(track->LastFrame() - track->FirstFrame() + 3) - 1;
  };
  const TrackId a = pick_id();
  const TrackId b = pick_id();
  const FrameIndex f = frame_of(a);
  switch (pick(11)) {
    case 0:
      return SplitTrack(tracks, a, f);
    case 1: {
      MergeOptions options;
      options.overlap = static_cast<MergeOverlap>(pick(3));
      options.join_gaps = pick(2) == 0;
      options.gap_method = static_cast<InterpolationMethod>(pick(3));
      return MergeTracks(tracks, a, b, options, &rig);
    }
    case 2:
      return SwapTracks(tracks, a, b, f);
    case 3:
      return RelabelTrack(tracks, a, pick(3) == 0 ? std::optional<TrackId>(pick(60)) : std::nullopt,
                          "label " + std::to_string(pick(4)));
    case 4:
      return pick(4) == 0 ? DeleteTrack(tracks, a) : DeletePoints(tracks, a, f, f + pick(3));
    case 5:
      return SetVerified(tracks, a, pick(2) == 0, f, f + pick(10));
    case 6: {
      const Eigen::Vector3d target(0.2 + 0.6 * pick(100) / 100.0, 0.3 + 0.4 * pick(100) / 100.0,
                                   0.5);
      const View view = pick(2) == 0 ? View::kLeft : View::kRight;
      // A consistent move: put both views on the target, one edit each.
      const PointEditResult first =
          CorrectPoint(tracks, rig, a, f, view, CameraOf(rig, view).Project(target), nullptr, {});
      TrackSet scratch;
      scratch.Add(first.edit.added.front());
      const PointEditResult second =
          CorrectPoint(scratch, rig, a, f, OtherView(view),
                       CameraOf(rig, OtherView(view)).Project(target), nullptr, {});
      return ComposeEdits(first.edit, second.edit);
    }
    case 7: {
      const Eigen::Vector3d target(0.3 + 0.4 * pick(100) / 100.0, 0.5, 0.4);
      return AddPoint(tracks, rig, pick(4) == 0 ? std::nullopt : std::optional<TrackId>(a),
                      frame_of(a) + 2, rig.left.Project(target), rig.right.Project(target), nullptr,
                      nullptr, {})
          .edit;
    }
    default:
      return InterpolateGap(tracks, a, f, static_cast<InterpolationMethod>(pick(3)), &rig);
  }
}

TEST(TrackEditsSequence, ThousandRandomEditsUndoAndRedoExactly) {
  const StereoRig rig = MakeProtocolRig();
  TrackSet tracks;
  std::mt19937 random(20261212);
  for (TrackId id = 0; id < 12; ++id) {
    Track track =
        MakeTrack(rig, id, static_cast<FrameIndex>(id * 3), static_cast<FrameIndex>(id * 3 + 25));
    // Gaps to interpolate.
    track.points.erase(track.points.begin() + 8, track.points.begin() + 11);
    tracks.Add(track);
  }
  const TrackSet original = tracks;
  std::vector<TrackEdit> history;
  int refused = 0;
  while (history.size() < 1000) {
    const TrackSet before = tracks;
    try {
      const TrackEdit edit = RandomEdit(tracks, rig, random);
      ASSERT_EQ(tracks, before);
      ApplyEdit(&tracks, edit);
      history.push_back(edit);
    } catch (const Error& error) {
      ASSERT_EQ(error.code(), ErrorCode::kInvalidArgument) << error.what();
      ASSERT_EQ(tracks, before) << "a refused edit changed the set: " << error.what();
      ++refused;
    }
    if (history.size() % 100 == 0) ExpectInvariants(tracks, rig);
  }
  EXPECT_GT(refused, 50) << "the sequence should exercise invalid requests too";
  ExpectInvariants(tracks, rig);
  const TrackSet final_set = tracks;
  ASSERT_NE(final_set, original);
  for (size_t i = history.size(); i-- > 0;) RevertEdit(&tracks, history[i]);
  EXPECT_EQ(tracks, original);
  for (const TrackEdit& edit : history) ApplyEdit(&tracks, edit);
  EXPECT_EQ(tracks, final_set);
}

}  // namespace
}  // namespace swarmtrack

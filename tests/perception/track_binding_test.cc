// Which tracker track is which robot's object (perception/track_binding.h): the nearest free confirmed track of the
// object's class near its start, no track shared (the earlier object first), a lost binding re-made around the last
// estimate within a radius that grows with the time since it was last seen, and Reset back to the start.
#include "perception/track_binding.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace perception {
namespace {

// Config used throughout: capture 0.6 m, growing at 0.5 m/s while lost.
TrackBindingConfig Config() { return TrackBindingConfig{0.6, 0.5, 0.3}; }

Track MakeTrack(int id, const std::string& cls, double x, double y, bool confirmed = true) {
  Track t;
  t.id = id;
  t.class_name = cls;
  t.pose = {x, y, 0.0};
  t.confirmed = confirmed;
  return t;
}

BoundObject Chair(double x, double y) { return {"chair", {x, y, 0.0}}; }

TEST(TrackBinding, TakesTheNearestConfirmedTrackWithinTheCaptureRadiusOfTheStart) {
  TrackBinding binding({Chair(1.0, 2.0)}, Config());
  // Track 3 lies 0.65 m from the start (outside 0.6); 1, 2 and 4 lie 0.5, 0.2236 and 0.55 m away.
  const std::vector<Track> tracks = {MakeTrack(1, "chair", 1.5, 2.0), MakeTrack(2, "chair", 1.2, 2.1),
                                     MakeTrack(4, "chair", 1.0, 2.55), MakeTrack(3, "chair", 1.0, 1.35)};
  binding.Update(tracks, 0.0);
  EXPECT_EQ(binding.track_id(0), 2);

  // Only tracks beyond the capture radius: nothing is bound.
  TrackBinding far({Chair(1.0, 2.0)}, Config());
  far.Update({MakeTrack(3, "chair", 1.0, 1.35), MakeTrack(5, "chair", 0.3, 2.0)}, 0.0);
  EXPECT_EQ(far.track_id(0), -1);
}

TEST(TrackBinding, IgnoresUnconfirmedAndWrongClassTracks) {
  TrackBinding binding({Chair(0.0, 0.0)}, Config());
  // The two nearest tracks are a table and an unconfirmed chair; the confirmed chair 0.4 m away is the one.
  const std::vector<Track> tracks = {MakeTrack(1, "table", 0.0, 0.0), MakeTrack(2, "chair", 0.05, 0.0, false),
                                     MakeTrack(3, "chair", 0.4, 0.0)};
  binding.Update(tracks, 0.0);
  EXPECT_EQ(binding.track_id(0), 3);

  // With only the table and the unconfirmed chair, nothing is bound.
  TrackBinding none({Chair(0.0, 0.0)}, Config());
  none.Update({MakeTrack(1, "table", 0.0, 0.0), MakeTrack(2, "chair", 0.05, 0.0, false)}, 0.0);
  EXPECT_EQ(none.track_id(0), -1);
  EXPECT_EQ(none.TrackOf(0, tracks), nullptr);
}

TEST(TrackBinding, TwoObjectsNeverShareATrackAndTheFirstObjectTakesFirst) {
  // Both starts have track 1 (0.1 m from each) as their nearest; track 2 is 0.5 m from A and 0.3 m from B.
  const BoundObject a = Chair(0.0, 0.0), b = Chair(0.2, 0.0);
  const std::vector<Track> tracks = {MakeTrack(1, "chair", 0.1, 0.0), MakeTrack(2, "chair", 0.5, 0.0)};

  TrackBinding a_first({a, b}, Config());
  a_first.Update(tracks, 0.0);
  EXPECT_EQ(a_first.track_id(0), 1);
  EXPECT_EQ(a_first.track_id(1), 2);

  TrackBinding b_first({b, a}, Config());
  b_first.Update(tracks, 0.0);
  EXPECT_EQ(b_first.track_id(0), 1);  // b
  EXPECT_EQ(b_first.track_id(1), 2);  // a
}

TEST(TrackBinding, KeepsItsTrackWhileItIsConfirmedHoweverFarItMoves) {
  TrackBinding binding({Chair(0.0, 0.0)}, Config());
  binding.Update({MakeTrack(1, "chair", 0.1, 0.0)}, 0.0);
  ASSERT_EQ(binding.track_id(0), 1);
  // Track 1 is now 2 m from the start; a fresh track sits right on the start. The binding stays on 1.
  binding.Update({MakeTrack(1, "chair", 2.0, 0.0), MakeTrack(5, "chair", 0.0, 0.0)}, 1.0);
  EXPECT_EQ(binding.track_id(0), 1);
}

TEST(TrackBinding, LostBindingIsRemadeAroundTheLastEstimateWithinARadiusGrowingSinceLastSeen) {
  TrackBinding binding({Chair(0.0, 0.0)}, Config());
  binding.Update({MakeTrack(1, "chair", 0.1, 0.0)}, 0.0);
  binding.Update({MakeTrack(1, "chair", 2.0, 0.0)}, 1.0);  // last seen at (2, 0), t = 1 s
  ASSERT_EQ(binding.track_id(0), 1);

  // t = 3 s, track 1 gone: the radius is 0.6 + 0.5 * (3 - 1) = 1.6 m around (2, 0). Track 5 sits on the start
  // (1.95 m from the last estimate), track 7 is 1.7 m from it: neither is taken.
  const Track on_start = MakeTrack(5, "chair", 0.05, 0.0);
  binding.Update({on_start, MakeTrack(7, "chair", 3.7, 0.0)}, 3.0);
  EXPECT_EQ(binding.track_id(0), -1);

  // t = 3.5 s, still lost since t = 1: the radius is 0.6 + 0.5 * 2.5 = 1.85 m, so track 7 (1.7 m) is taken.
  binding.Update({on_start, MakeTrack(7, "chair", 3.7, 0.0)}, 3.5);
  EXPECT_EQ(binding.track_id(0), 7);
}

TEST(TrackBinding, LostBindingIsRemadeToTheNearestCandidateOfTheLastEstimate) {
  TrackBinding binding({Chair(0.0, 0.0)}, Config());
  binding.Update({MakeTrack(1, "chair", 0.1, 0.0)}, 0.0);
  binding.Update({MakeTrack(1, "chair", 2.0, 0.0)}, 1.0);
  ASSERT_EQ(binding.track_id(0), 1);
  // Lost at t = 2 s (radius 1.1 m around (2, 0)): track 8 is 1.0 m away, track 9 0.3 m away.
  binding.Update({MakeTrack(8, "chair", 1.0, 0.0), MakeTrack(9, "chair", 2.0, 0.3)}, 2.0);
  EXPECT_EQ(binding.track_id(0), 9);
}

TEST(TrackBinding, TrackOfReturnsTheBoundTrack) {
  TrackBinding binding({Chair(0.0, 0.0), Chair(3.0, 0.0)}, Config());
  const std::vector<Track> tracks = {MakeTrack(4, "chair", 3.1, 0.0), MakeTrack(6, "chair", 0.2, 0.1)};
  binding.Update(tracks, 0.0);
  const Track* first = binding.TrackOf(0, tracks);
  const Track* second = binding.TrackOf(1, tracks);
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first, &tracks[1]);
  EXPECT_EQ(second, &tracks[0]);
  // The bound track absent from the list handed over: none.
  EXPECT_EQ(binding.TrackOf(0, {MakeTrack(4, "chair", 3.1, 0.0)}), nullptr);
}

TEST(TrackBinding, ResetForgetsTheBindingAndItsLastEstimate) {
  TrackBinding binding({Chair(0.0, 0.0)}, Config());
  binding.Update({MakeTrack(1, "chair", 0.1, 0.0)}, 0.0);
  binding.Update({MakeTrack(1, "chair", 2.0, 0.0)}, 1.0);
  ASSERT_EQ(binding.track_id(0), 1);

  binding.Reset();
  EXPECT_EQ(binding.track_id(0), -1);
  // Bound afresh around the start, not the last estimate: track 5 on the start, not track 1 at (2, 0).
  binding.Update({MakeTrack(1, "chair", 2.0, 0.0), MakeTrack(5, "chair", 0.05, 0.0)}, 1.5);
  EXPECT_EQ(binding.track_id(0), 5);

  // After a Reset a lost track 1 is looked for around the start again (capture radius only, no growth).
  binding.Reset();
  binding.Update({MakeTrack(1, "chair", 2.0, 0.0)}, 10.0);
  EXPECT_EQ(binding.track_id(0), -1);
}

TEST(TrackBinding, NeverTakesALookAlikeMeasuredBesideItsObject) {
  // A static chair (track 7) stands 0.8 m from the robot's chair (track 1); both are measured in the same frames.
  TrackBinding binding({Chair(0.0, 0.0)}, Config());
  binding.Update({MakeTrack(1, "chair", 0.0, 0.0), MakeTrack(7, "chair", 0.8, 0.0)}, 0.0);
  ASSERT_EQ(binding.track_id(0), 1);
  // The robot's chair is lost behind the static one; 1 s later the static chair's track is within the grown radius
  // (0.6 + 0.5 m) but is another object; a new track born where the robot's chair reappears is taken.
  binding.Update({MakeTrack(7, "chair", 0.8, 0.0)}, 1.0);
  EXPECT_EQ(binding.track_id(0), -1);
  binding.Update({MakeTrack(7, "chair", 0.8, 0.0), MakeTrack(9, "chair", 0.9, 0.5)}, 1.2);
  EXPECT_EQ(binding.track_id(0), 9);
}

TEST(TrackBinding, ACoastingBoundTrackDoesNotMarkTheOthers) {
  // While the bound track coasts (no measurement this frame), a track measured elsewhere may still be the same
  // object, e.g. a new track started after a jump: it is not ruled out.
  TrackBinding binding({Chair(0.0, 0.0)}, Config());
  binding.Update({MakeTrack(1, "chair", 0.0, 0.0)}, 0.0);
  Track coasting = MakeTrack(1, "chair", 0.1, 0.0);
  coasting.missed_frames = 3;
  binding.Update({coasting, MakeTrack(5, "chair", 0.6, 0.0)}, 0.2);
  EXPECT_EQ(binding.track_id(0), 1);
  binding.Update({MakeTrack(5, "chair", 0.6, 0.0)}, 0.4);  // track 1 deleted
  EXPECT_EQ(binding.track_id(0), 5);
}

}  // namespace
}  // namespace perception

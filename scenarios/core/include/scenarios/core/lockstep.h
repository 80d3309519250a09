// The lockstep multi-rate schedule of a closed-loop run: physics at the scene's timestep, each loop (camera,
// control) every k-th physics step, k = round(1 / (rate * timestep)) and at least 1, for round(duration /
// timestep) steps. Results depend on the seed alone, never on how fast the host is.
#pragma once

namespace scenarios {

class LockstepSchedule {
 public:
  LockstepSchedule(double timestep_s, double duration_s);
  // Physics steps per tick of a loop running at rate_hz.
  int StepsPer(double rate_hz) const;
  int total_steps() const { return total_steps_; }
  double timestep_s() const { return timestep_s_; }

 private:
  double timestep_s_;
  int total_steps_;
};

}  // namespace scenarios

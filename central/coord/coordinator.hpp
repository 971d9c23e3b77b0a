// Coordinator: the Global King layer (PECMAN Phase 4, narrow-corridor
// coordination), one call per control step.
//
//   King selection  the highest-priority active agent (Params::weights);
//                   priorities within tie_tolerance of the best are a tie,
//                   broken by a seeded draw. The King keeps the crown until
//                   it reaches its goal (becomes inactive); then the next is
//                   crowned.
//   King            kKing: follows its own path ignoring other robots. If an
//                   agent is in the way of its next step, that blocker is
//                   pushed ahead along the King's heading (kPushed), and each
//                   agent the pushed one would then touch is pushed in turn
//                   (chain push). If any agent of the chain would be pushed
//                   into a wall, the first blocker is scattered sideways
//                   instead (scatter_step per step) and the King holds while
//                   it is still in the way.
//   Near the King   a non-King agent within flee_radius of the King that is
//                   inside the tube around the King's path ahead flees: to
//                   its side of the path, the other side, or the first
//                   direction (most away from the King first) whose probe is
//                   free of walls (kFlee), preferring probes free of other
//                   agents. Once clear of the tube it holds (kHold). An agent
//                   in the way of a fleeing agent is made to flee the same
//                   way (inheritance). Last, a guard: a fleeing agent whose
//                   predicted next position would overlap (and close in on)
//                   another agent's holds instead.
//   Far from it     kFollow: its own path, other robots as dynamic obstacles
//                   (the planner's job).
//   Standoffs       two agents close together that have both stalled for
//                   standoff_s (followers face to face; the King and an
//                   agent holding inside its stop zone): one yields (never
//                   the King; else the lower priority) — it flees out of
//                   the other's path and to standoff_radius, then holds,
//                   until the other has passed.
// The layer changes positions/targets only; it never touches a planning
// tree (a pushed agent's planner replans from where it ends up).
//
// Pure: no threads, no clocks (time is passed in), no IO. Not thread-safe
// (one Coordinator per coordinator thread). Scratch buffers are kept between
// calls, so a steady fleet size allocates nothing after the first steps.
#pragma once

#include <span>
#include <vector>

#include "central/coord/params.hpp"
#include "central/coord/types.hpp"
#include "shared/core/fleet_types.hpp"
#include "shared/core/result.hpp"
#include "shared/core/rng.hpp"

namespace pecman::coord {

class Coordinator {
 public:
  /// Fails (naming the field) if the parameters are invalid.
  static core::Result<Coordinator> create(const Params& params);

  /// One step: writes one command per agent into `out` (same order as
  /// in.agents). Errors (nothing written): out.size() != agents.size(),
  /// dt not finite/positive, an agent with a non-finite position, goal or
  /// velocity, a non-positive radius or max speed, or a duplicate id.
  core::Result<StepReport> step(const Input& in, std::span<core::CoordCommand> out);

  /// Id of the current King, -1 if none yet.
  int kingId() const { return king_id_; }
  const Params& params() const { return params_; }
  /// The priority an agent gets under these parameters.
  double priority(const AgentState& a) const;

 private:
  explicit Coordinator(const Params& params) : params_(params), rng_(params.seed) {}

  struct Motion {           // the King's predicted motion this step
    Vec2 from{0.0, 0.0};
    Vec2 to{0.0, 0.0};
    Vec2 dir{0.0, 0.0};     // unit heading; zero if the King does not move
    bool moving = false;
  };
  struct Move {             // a planned displacement of one agent
    int idx = -1;
    Vec2 target{0.0, 0.0};
  };

  core::Result<void> check(const Input& in, std::size_t n_out) const;
  int selectKing(const Input& in, bool& crowned);
  Motion kingMotion(const AgentState& king, double dt) const;
  /// True if a disc of radius r swept along `sweep` touches a parked
  /// (inactive) agent other than `self`.
  bool hitsParked(const Input& in, int self, const core::Segment& sweep, double r) const;
  void buildTube(const AgentState& king);

  // push.cpp
  void resolvePushes(const Input& in, int king, const Motion& m, std::span<core::CoordCommand> out,
                     StepReport& rep);
  // out: this step's commands so far (agents pushed earlier this step are
  // kPushed, at their targets).
  bool planChain(const Input& in, int king, int first, const Motion& m,
                 std::span<const core::CoordCommand> out);
  bool scatter(const Input& in, int king, int first, const Motion& m,
               std::span<const core::CoordCommand> out, Vec2& target) const;

  // flee.cpp
  void planFlees(const Input& in, int king, std::span<core::CoordCommand> out, StepReport& rep);
  bool fleeDirection(const Input& in, int king, int i, Vec2& dir) const;
  /// Flee directions in order of preference (q, t: closest point and tangent
  /// of the King's path; ref: the retreat direction). Returns the count; the
  /// first `sideways` of them are across the King's path.
  std::size_t fleeCandidates(const Input& in, int i, const Vec2& q, const Vec2& t, const Vec2& ref,
                             std::span<Vec2> cands, std::size_t& sideways) const;
  void inheritFlees(const Input& in, int king, std::span<core::CoordCommand> out, StepReport& rep);
  /// Where agent i will be after this step under command c (a prediction:
  /// King and followers move max_speed * dt along their paths).
  Vec2 nextPosition(const Input& in, int i, const core::CoordCommand& c) const;
  void guardMotions(const Input& in, std::span<core::CoordCommand> out, StepReport& rep);

  // standoff.cpp
  void resolveStandoffs(const Input& in, int king, std::span<core::CoordCommand> out, StepReport& rep);
  int indexOf(const Input& in, int id) const;

  Params params_;
  core::Rng rng_;
  int king_id_ = -1;
  // Per-agent state kept across steps, indexed like the input (rebuilt when
  // the ids change): the last flee direction (hysteresis).
  std::vector<int> ids_;
  std::vector<Vec2> flee_dir_;
  std::vector<double> stall_s_;  // how long it has moved slower than stall_speed [s]
  std::vector<int> yield_to_;    // id of the follower it yields to (-1: none)
  std::vector<double> yield_s_;  // how long it has been yielding [s]
  // scratch
  std::vector<Vec2> tube_;       // the King's path ahead (King position first)
  std::vector<Move> chain_;
  std::vector<int> ties_;
  std::vector<int> blockers_;
  std::vector<char> pushed_;     // per agent: displaced by a push this step
  std::vector<Vec2> next_;       // predicted positions after this step
  Vec2 king_next_{0.0, 0.0};     // the King's predicted position (its own if it waits)
};

}  // namespace pecman::coord

#include "lgc/targeting/aimpoint_job.hpp"

#include <memory>

#include "lgc/exec/context.hpp"

namespace lgc::targeting {

JobSpec make_aimpoint_job(const AimpointInputs& in, const AimpointConfig& cfg, AimpointDone on_done, int priority) {
  struct State {
    AimpointInputs in;
    AimpointConfig cfg;
    AimpointDone done;
    AimpointResult result;
  };
  auto st = std::make_shared<State>(State{in, cfg, std::move(on_done), {}});
  JobFn fn = [st](Context& ctx) -> Step {
    const bool above = st->cfg.family != FamilySearch::below, below = st->cfg.family != FamilySearch::above;
    AimpointConfig one = st->cfg;
    if (ctx.step() == 0) {
      one.family = FamilySearch::above;
      if (above) {
        const AimpointResult r = run_aimpoint_flight_here(st->in, one);
        st->result = r;  // header fields and the above family
      }
      if (below) return Step::next(1);
    } else {
      one.family = FamilySearch::below;
      const AimpointResult r = run_aimpoint_flight_here(st->in, one);
      if (!above) st->result = r;
      st->result.below = r.below;
    }
    auto keep = st;
    ctx.at_completion([keep](sim::time_ns t) {
      if (keep->done) keep->done(keep->result, t);
    });
    return Step::done();
  };
  return JobSpec{"AIMPOINT", priority, false, std::move(fn), 0};
}

}  // namespace lgc::targeting

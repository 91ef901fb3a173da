#pragma once
// The LEM's landing judged from the truth, for summary.json's `lem_touchdown`: the contact seen
// on LEM_TOUCHDOWN (speeds relative to the surface, the contact point) against the landing site
// sim.lem.site, and what is left after the crew's engine stop. Truth only: what the LGC's landing
// program reports of itself belongs in a section of its own.
#include <optional>

#include <nlohmann/json.hpp>

#include "lgcb/touchdown_t.hpp"
#include "sim/truth/moon.hpp"
#include "sim/truth/sim_config.hpp"

namespace bench {

class TouchdownReport {
 public:
  TouchdownReport(sim::MoonProfile moon, sim::SurfaceSite site) : moon_(std::move(moon)), site_(site) {}
  // The last record wins: a later one carries the engine stop's mass and propellant.
  void on_touchdown(const lgcb::touchdown_t& m) { last_ = m; }
  bool enabled() const { return last_.has_value(); }
  // t_s, vertical_fps, horizontal_fps, latitude_deg, longitude_deg, the miss from the site
  // (distance_ft, north_ft, east_ft, and downrange_ft / crossrange_ft along the track at contact
  // when it has one), engine_stop_t_s, descent_propellant_lb, mass_lb.
  nlohmann::ordered_json json() const;

 private:
  sim::MoonProfile moon_;
  sim::SurfaceSite site_;
  std::optional<lgcb::touchdown_t> last_;
};

}  // namespace bench

#include "controllers/vergence_params.h"

#include "core/error.h"

namespace smart {

void validate(const VergenceParams& p) {
  require(p.control_period_s > 0 && p.control_period_s <= 1,
          "vergence: control period must be in (0, 1] s");
  require(p.convergence.max_frames >= 1, "vergence: max frames per fixation must be >= 1");
  require(p.neck.search_max_speed_rad_s > 0 && p.neck.search_max_turn_deg > 0,
          "vergence: the neck speed and turn the search waits for must be > 0 (infinity: never)");
  require(p.neck.search_max_wait_frames >= 0,
          "vergence: the frames the search waits for the neck must be >= 0");
  require(p.acceptance.rim_share > 0, "vergence: rim_share must be > 0 (infinity: never)");
}

}  // namespace smart

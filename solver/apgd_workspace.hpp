#pragma once
// The buffers of the APGD solve (solver/apgd.cpp), kept by the ContactSolver so that a step allocates
// nothing once sizes settle. Per contact: three impulse rows (n, t1, t2) of each iterate and their gradients;
// per solver body: the velocities of each iterate; the body -> contact incidence lists.
#include "kernels/buffer.hpp"

#include <cstdint>

namespace icetank {

struct ApgdWorkspace {
  // Per contact (rows n, t1, t2): gamma_k, y_k, the trial x, the best iterate, the step x - y, and gradients.
  Vec3Buffer gamma{"solver.apgd.gamma", 0}, y{"solver.apgd.y", 0}, x{"solver.apgd.x", 0}, best{"solver.apgd.best", 0};
  Vec3Buffer delta{"solver.apgd.delta", 0};
  Vec3Buffer g_gamma{"solver.apgd.g_gamma", 0}, g_y{"solver.apgd.g_y", 0}, g_x{"solver.apgd.g_x", 0};
  Buffer<std::int64_t> contact_a{"solver.apgd.contact_a", 0}, contact_b{"solver.apgd.contact_b", 0};
  // Per solver body: velocities at gamma_k, y_k, x and the best iterate.
  Vec3Buffer v_gamma{"solver.apgd.v_gamma", 0}, w_gamma{"solver.apgd.w_gamma", 0};
  Vec3Buffer v_y{"solver.apgd.v_y", 0}, w_y{"solver.apgd.w_y", 0};
  Vec3Buffer v_x{"solver.apgd.v_x", 0}, w_x{"solver.apgd.w_x", 0};
  Vec3Buffer v_best{"solver.apgd.v_best", 0}, w_best{"solver.apgd.w_best", 0};
  // Incidence: contacts of body k are incidence[incidence_offset[k] .. incidence_offset[k+1]), as 2 i + side.
  Buffer<std::int64_t> incidence_offset{"solver.apgd.incidence_offset", 0};
  Buffer<std::int64_t> incidence{"solver.apgd.incidence", 0};
  Buffer<std::int64_t> fill{"solver.apgd.fill", 0};

  // Grows every buffer to hold `contacts` contacts and `bodies` solver bodies (contents are not kept).
  void resize(std::int64_t contacts, std::int64_t bodies);
};

}  // namespace icetank

#pragma once
// CALCGA: the IMU gimbal angles that put the body in a desired attitude, written once over the
// arithmetic policy (lgc/fixed/arith.hpp). The attitude is given as R-446 6.3 flies the ascent:
// body +X (the thrust axis) along the commanded thrust direction, body +Y along minus the target
// plane's normal (so body +Z, the LEM's forward axis, points downrange and the pitch-over turns
// about body Y), in reference (MCI) axes; REFSMMAT takes it to stable-member axes.
//
// Gimbal order (imu_model/gimbal.hpp): C_body_to_sm = Ry(inner) Rz(middle) Rx(outer), so with
// x, y, z the body axes in SM coordinates:
//   middle = asin(x_2),  outer = atan2(-z_2, y_2),  inner = atan2(-x_3, x_1)   (1-based rows)
// The interpreter had no ATAN2; as Luminary's ARCTRIG did, it is ARCCOS of the normalised cosine
// with the sign of the sine.
#include "lgc/fixed/arith.hpp"
#include "lgc/guidance/scaled_ops.hpp"

namespace lgc::programs {

namespace fx = lgc::fixed;

template <class A>
struct GimbalCommand {
  typename A::template Q<0, fx::dim::Rev> outer{}, inner{}, middle{};
};

// atan2(s, c) in revolutions, (-1/2, 1/2]; 0 when both are (numerically) zero.
template <class A>
typename A::template Q<0, fx::dim::Rev> arctan2(typename A::template Q<1> s, typename A::template Q<1> c) {
  using guidance::div;
  const auto r = fx::sqrt(fx::rescale<2>(s * s + c * c));  // B1
  if (!(r > A::template q<1>(1e-6))) return A::template q<0, fx::dim::Rev>(0.0);
  const auto cos_a = div<1>(c, r);
  const auto a = fx::arccos(cos_a);  // [0, 1/2] rev
  return s < A::template q<1>(0.0) ? -a : a;
}

template <class A>
GimbalCommand<A> calcga(const typename A::template V<1>& u_ref, const typename A::template V<1>& n_plane,
                        const typename A::template M<1>& refsmmat) {
  const auto x = fx::unit(u_ref);
  // y = -(n - (n.x) x), normalised: the plane normal's part across the thrust axis.
  const auto nx = fx::rescale<1>(fx::dot(n_plane, x));
  const auto across = n_plane - fx::rescale<1>(x * nx);
  const auto y = -fx::unit(across);
  const auto z = fx::rescale<1>(fx::cross(x, y));
  const auto xs = fx::rescale<1>(fx::mxv(refsmmat, x));
  const auto ys = fx::rescale<1>(fx::mxv(refsmmat, y));
  const auto zs = fx::rescale<1>(fx::mxv(refsmmat, z));
  GimbalCommand<A> g;
  g.middle = fx::arcsin(xs[1]);
  g.outer = arctan2<A>(-zs[1], ys[1]);
  g.inner = arctan2<A>(-xs[2], xs[0]);
  return g;
}

}  // namespace lgc::programs

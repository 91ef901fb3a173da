// The negative twin of p20_flight_path.cpp: the same poison, and a flight-path-like template that
// takes a policy value to double. It must not compile (on the poisoned identifier), so the positive
// test cannot pass because the poison does nothing.
#include "lgc/fixed/arith.hpp"

#pragma GCC poison double float to_double value frexp ldexp hypot atan2 asin acos fabs pow2 Eigen

template <class A>
auto leak(typename A::template Q<0> x) {
  return A::value(x) * 2;
}

int main() { return leak<lgc::fixed::FlightArith>(lgc::fixed::FlightArith::q<0>(0.25)) > 0 ? 0 : 1; }

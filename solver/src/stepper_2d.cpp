// The 2D steppers of the solver's orders, compiled once here (stepper.hpp declares them extern).
#include "wcbsmpm/stepper.hpp"

namespace wcbsmpm {

template class Stepper<2, 1>;
template class Stepper<2, 2>;
template class Stepper<2, 3>;
template class Stepper<2, 4>;
template class Stepper<2, 5>;

}  // namespace wcbsmpm

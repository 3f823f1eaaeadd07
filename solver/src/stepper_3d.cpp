// The 3D steppers of the solver's orders, compiled once here (stepper.hpp declares them extern).
#include "wcbsmpm/stepper.hpp"

namespace wcbsmpm {

template class Stepper<3, 1>;
template class Stepper<3, 2>;
template class Stepper<3, 3>;
template class Stepper<3, 4>;
template class Stepper<3, 5>;

}  // namespace wcbsmpm

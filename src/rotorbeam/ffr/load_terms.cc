#include "rotorbeam/ffr/load_terms.h"

namespace rotorbeam {

Vector16d CalcPointLoad(const BeamElement& el, double x, const Eigen::Vector3d& F,
                        const Eigen::Vector3d& M) {
  const ShapeMatrix S = ShapeFunctionsAt(el, x);
  return S.topRows<3>().transpose() * F + S.bottomRows<3>().transpose() * M;  // eq. (16)
}

}  // namespace rotorbeam

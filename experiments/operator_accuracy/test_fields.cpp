// The analytic test fields of the operator-accuracy study, k = 2 pi / B, X = x / B, Y = y / B,
// Z = z / B:
//
//   2-D  sin        p = sin kx sin ky,                    u = (sin kx cos ky, cos kx sin ky)
//        quadratic  p = X^2 - XY + 2Y^2 + X,              u = (X^2, XY)
//   3-D  sin        p = sin kx sin ky sin kz,
//                   u = (sin kx cos ky cos kz, cos kx sin ky cos kz, cos kx cos ky sin kz)
//        quadratic  p = X^2 - XY + 2Y^2 + X + 3Z^2 - 2YZ, u = (X^2, XY, YZ)
//
// so lap p = -d k^2 p and div u = d k prod_m cos k x_m for `sin` (d the dimension), and
// lap p = 6 / B^2 (2-D), 12 / B^2 (3-D), div u = 3X / B (2-D), (3X + Y) / B (3-D) for
// `quadratic`: each 3-D field has every second derivative of its 2-D form and cross terms in z.
#include "operator_accuracy.hpp"

#include <cmath>
#include <numbers>

namespace mpslab::operator_accuracy {
namespace {

std::vector<Field<2>> fields_2d(double B) {
  const double k = 2.0 * std::numbers::pi / B;
  using V = Vec<2>;
  Field<2> wave{
      "sin",
      [=](const V& x) { return std::sin(k * x.x()) * std::sin(k * x.y()); },
      [=](const V& x) {
        return V(k * std::cos(k * x.x()) * std::sin(k * x.y()),
                 k * std::sin(k * x.x()) * std::cos(k * x.y()));
      },
      [=](const V& x) { return -2.0 * k * k * std::sin(k * x.x()) * std::sin(k * x.y()); },
      [=](const V& x) {
        return V(std::sin(k * x.x()) * std::cos(k * x.y()),
                 std::cos(k * x.x()) * std::sin(k * x.y()));
      },
      [=](const V& x) { return 2.0 * k * std::cos(k * x.x()) * std::cos(k * x.y()); }};
  Field<2> quadratic{"quadratic",
                     [=](const V& x) {
                       const double X = x.x() / B, Y = x.y() / B;
                       return X * X - X * Y + 2.0 * Y * Y + X;
                     },
                     [=](const V& x) {
                       const double X = x.x() / B, Y = x.y() / B;
                       return V((2.0 * X - Y + 1.0) / B, (-X + 4.0 * Y) / B);
                     },
                     [=](const V&) { return 6.0 / (B * B); },
                     [=](const V& x) {
                       const double X = x.x() / B, Y = x.y() / B;
                       return V(X * X, X * Y);
                     },
                     [=](const V& x) { return 3.0 * x.x() / (B * B); }};
  return {wave, quadratic};
}

std::vector<Field<3>> fields_3d(double B) {
  const double k = 2.0 * std::numbers::pi / B;
  using V = Vec<3>;
  auto s = [=](const V& x, int m) { return std::sin(k * x[m]); };
  auto c = [=](const V& x, int m) { return std::cos(k * x[m]); };
  Field<3> wave{"sin",
                [=](const V& x) { return s(x, 0) * s(x, 1) * s(x, 2); },
                [=](const V& x) {
                  return V(k * c(x, 0) * s(x, 1) * s(x, 2), k * s(x, 0) * c(x, 1) * s(x, 2),
                           k * s(x, 0) * s(x, 1) * c(x, 2));
                },
                [=](const V& x) { return -3.0 * k * k * s(x, 0) * s(x, 1) * s(x, 2); },
                [=](const V& x) {
                  return V(s(x, 0) * c(x, 1) * c(x, 2), c(x, 0) * s(x, 1) * c(x, 2),
                           c(x, 0) * c(x, 1) * s(x, 2));
                },
                [=](const V& x) { return 3.0 * k * c(x, 0) * c(x, 1) * c(x, 2); }};
  Field<3> quadratic{"quadratic",
                     [=](const V& x) {
                       const double X = x.x() / B, Y = x.y() / B, Z = x.z() / B;
                       return X * X - X * Y + 2.0 * Y * Y + X + 3.0 * Z * Z - 2.0 * Y * Z;
                     },
                     [=](const V& x) {
                       const double X = x.x() / B, Y = x.y() / B, Z = x.z() / B;
                       return V((2.0 * X - Y + 1.0) / B, (-X + 4.0 * Y - 2.0 * Z) / B,
                                (6.0 * Z - 2.0 * Y) / B);
                     },
                     [=](const V&) { return 12.0 / (B * B); },
                     [=](const V& x) {
                       const double X = x.x() / B, Y = x.y() / B, Z = x.z() / B;
                       return V(X * X, X * Y, Y * Z);
                     },
                     [=](const V& x) { return (3.0 * x.x() + x.y()) / (B * B); }};
  return {wave, quadratic};
}

} // namespace

template <int D>
std::vector<Field<D>> test_fields(double B) {
  if constexpr (D == 2)
    return fields_2d(B);
  else
    return fields_3d(B);
}

template std::vector<Field<2>> test_fields<2>(double);
template std::vector<Field<3>> test_fields<3>(double);

} // namespace mpslab::operator_accuracy

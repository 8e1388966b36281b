#include "envs/fetch/euler.h"

#include <cmath>

#include <gtest/gtest.h>

namespace optionher::fetch {
namespace {

using Matrix = std::array<double, 9>;

Matrix Multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) m[r * 3 + c] += a[r * 3 + k] * b[k * 3 + c];
    }
  }
  return m;
}

Matrix RotX(double a) { return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)}; }
Matrix RotY(double a) { return {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)}; }
Matrix RotZ(double a) { return {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1}; }

void ExpectAngles(const Vec3& got, double ex, double ey, double ez) {
  EXPECT_NEAR(got[0], ex, 1e-12);
  EXPECT_NEAR(got[1], ey, 1e-12);
  EXPECT_NEAR(got[2], ez, 1e-12);
}

TEST(MatToEuler, IdentityIsZero) { ExpectAngles(MatToEuler(RotZ(0.0)), 0, 0, 0); }

TEST(MatToEuler, SingleAxisRotations) {
  ExpectAngles(MatToEuler(RotX(0.4)), 0.4, 0, 0);
  ExpectAngles(MatToEuler(RotY(-0.7)), 0, -0.7, 0);
  ExpectAngles(MatToEuler(RotZ(2.5)), 0, 0, 2.5);
}

// The reference's convention: the angles (a, b, c) of Rx(a)·Ry(b)·Rz(c), for |b| < π/2.
TEST(MatToEuler, InvertsTheXyzComposition) {
  ExpectAngles(MatToEuler(Multiply(RotX(0.3), Multiply(RotY(-0.2), RotZ(1.1)))), 0.3, -0.2, 1.1);
  ExpectAngles(MatToEuler(Multiply(RotX(-2.0), Multiply(RotY(1.2), RotZ(-0.5)))), -2.0, 1.2, -0.5);
}

// At b = ±π/2 x and z turn about the same axis; the whole turn is then reported in z.
TEST(MatToEuler, GimbalLockPutsTheTurnInZ) {
  const Vec3 e = MatToEuler(Multiply(RotY(M_PI / 2), RotZ(0.6)));
  EXPECT_EQ(e[0], 0.0);
  EXPECT_NEAR(e[1], M_PI / 2, 1e-7);
  EXPECT_NEAR(e[2], 0.6, 1e-7);
}

}  // namespace
}  // namespace optionher::fetch

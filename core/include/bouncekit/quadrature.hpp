#pragma once
// Fixed quadrature rules shared by the libraries.
#include <array>

namespace bouncekit {

// 8-point Gauss-Legendre on [-1, 1]: nodes and weights (Abramowitz & Stegun
// Table 25.4), exact for polynomials of degree 15.
inline constexpr std::array<double, 8> kGauss8X = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                                   -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                                   0.7966664774136267,  0.9602898564975363};
inline constexpr std::array<double, 8> kGauss8W = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                                   0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                                   0.2223810344533745, 0.1012285362903763};

}  // namespace bouncekit

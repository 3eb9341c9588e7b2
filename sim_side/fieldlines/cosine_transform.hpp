#pragma once
// The orthonormal DCT-II and its inverse (DCT-III) of any length, in O(n log n): what the
// flux-function solve needs to invert the Neumann graph Laplacian of a grid exactly
// (flux_function.hpp). Built on a complex FFT (radix 2, Bluestein for other lengths).
//
//   forward  X_k = s_k sum_i x_i cos(pi k (i + 1/2) / n),   s_0 = sqrt(1/n), s_k = sqrt(2/n)
//   inverse  x_i = sum_k s_k X_k cos(pi k (i + 1/2) / n)
#include <complex>
#include <vector>

namespace helio {

// In-place complex DFT of any length: X_k = sum_m x_m exp(-+ 2 pi i k m / L) (minus for
// forward, plus for inverse), unnormalized.
void dft(std::vector<std::complex<double>>& x, bool inverse);

// A reusable plan for one length (scratch and twiddles are kept between calls).
class CosineTransform {
 public:
  explicit CosineTransform(int n);
  int size() const { return n_; }
  void forward(double* x, int stride) const;  // n values at x[0], x[stride], ...
  void inverse(double* x, int stride) const;

 private:
  int n_;
  std::vector<std::complex<double>> twiddle_;  // exp(-i pi k / (2n))
  mutable std::vector<std::complex<double>> work_;
};

}  // namespace helio

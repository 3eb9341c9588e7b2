#include "sim_side/fieldlines/cosine_transform.hpp"

#include <cmath>
#include <numbers>

namespace helio {
namespace {


bool power_of_two(std::size_t n) { return n > 0 && (n & (n - 1)) == 0; }

void fft_radix2(std::vector<std::complex<double>>& a, bool inverse) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = 2.0 * std::numbers::pi / static_cast<double>(len) * (inverse ? 1.0 : -1.0);
    for (std::size_t i = 0; i < n; i += len)
      for (std::size_t k = 0; k < len / 2; ++k) {
        // Twiddles straight from sin/cos (not by repeated multiplication) keep the error flat.
        const std::complex<double> w(std::cos(ang * k), std::sin(ang * k));
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
  }
}

// Bluestein: the DFT of length L as a convolution with a chirp, done by radix-2 FFTs.
void fft_bluestein(std::vector<std::complex<double>>& x, bool inverse) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  const double sign = inverse ? 1.0 : -1.0;
  std::vector<std::complex<double>> w(n), a(m), b(m);
  for (std::size_t k = 0; k < n; ++k) {
    // k^2 mod 2n keeps the angle small and exact for large k.
    const double k2 = static_cast<double>((k * k) % (2 * n));
    w[k] = std::complex<double>(std::cos(std::numbers::pi * k2 / n), sign * std::sin(std::numbers::pi * k2 / n));
  }
  for (std::size_t k = 0; k < n; ++k) a[k] = x[k] * w[k];
  b[0] = std::conj(w[0]);
  for (std::size_t k = 1; k < n; ++k) b[k] = b[m - k] = std::conj(w[k]);
  fft_radix2(a, false);
  fft_radix2(b, false);
  for (std::size_t k = 0; k < m; ++k) a[k] *= b[k];
  fft_radix2(a, true);
  for (std::size_t k = 0; k < n; ++k) x[k] = a[k] * w[k] / static_cast<double>(m);
}

}  // namespace

void dft(std::vector<std::complex<double>>& x, bool inverse) {
  if (x.size() <= 1) return;
  if (power_of_two(x.size())) fft_radix2(x, inverse);
  else fft_bluestein(x, inverse);
}

CosineTransform::CosineTransform(int n) : n_(n < 1 ? 1 : n), twiddle_(static_cast<std::size_t>(n_)) {
  for (int k = 0; k < n_; ++k) twiddle_[k] = std::polar(1.0, -std::numbers::pi * k / (2.0 * n_));
}

// Through the length-2n DFT of the mirrored sequence: sum_i x_i cos(pi k (i + 1/2) / n) =
// Re(exp(-i pi k / 2n) Y_k) / 2 with Y = DFT(x_0 .. x_{n-1}, x_{n-1} .. x_0).
void CosineTransform::forward(double* x, int stride) const {
  const int n = n_;
  if (n == 1) return;  // s_0 = 1
  work_.assign(static_cast<std::size_t>(2 * n), {0.0, 0.0});
  for (int i = 0; i < n; ++i) work_[i] = work_[2 * n - 1 - i] = x[static_cast<std::ptrdiff_t>(i) * stride];
  dft(work_, false);
  const double s0 = std::sqrt(1.0 / n), s = std::sqrt(2.0 / n);
  for (int k = 0; k < n; ++k)
    x[static_cast<std::ptrdiff_t>(k) * stride] = (k == 0 ? s0 : s) * 0.5 * (twiddle_[k] * work_[k]).real();
}

// x_i = Re(sum_k Z_k exp(2 pi i k i / 2n)) with Z_k = s_k X_k exp(i pi k / 2n), Z = 0 beyond n.
void CosineTransform::inverse(double* x, int stride) const {
  const int n = n_;
  if (n == 1) return;
  work_.assign(static_cast<std::size_t>(2 * n), {0.0, 0.0});
  const double s0 = std::sqrt(1.0 / n), s = std::sqrt(2.0 / n);
  for (int k = 0; k < n; ++k) work_[k] = (k == 0 ? s0 : s) * x[static_cast<std::ptrdiff_t>(k) * stride] * std::conj(twiddle_[k]);
  dft(work_, true);
  for (int i = 0; i < n; ++i) x[static_cast<std::ptrdiff_t>(i) * stride] = work_[i].real();
}

}  // namespace helio

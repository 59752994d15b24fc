#include "image/flip.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace motorka {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec3 = std::array<double, 3>;

// A three-channel float image.
struct Planes {
  uint32_t w = 0, h = 0;
  std::vector<Vec3> px;
  Vec3& at(uint32_t x, uint32_t y) { return px[size_t(y) * w + x]; }
};

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// The 256 values an 8-bit channel decodes to, computed once.
const std::array<double, 256>& srgbTable() {
  static const std::array<double, 256> table = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(i / 255.0);
    return t;
  }();
  return table;
}

// Linear sRGB to CIE XYZ (D65) as FLIP's authors define it: the matrix in exact fractions, and
// its inverse. The reference white is the image of (1, 1, 1): (0.950428545, 1, 1.088900371).
Vec3 linearToXyz(const Vec3& c) {
  return {(10135552.0 * c[0] + 8788810.0 * c[1] + 4435075.0 * c[2]) / 24577794.0,
          (2613072.0 * c[0] + 8788810.0 * c[1] + 887015.0 * c[2]) / 12288897.0,
          (1425312.0 * c[0] + 8788810.0 * c[1] + 70074185.0 * c[2]) / 73733382.0};
}

Vec3 xyzToLinear(const Vec3& c) {
  return {3.241003275 * c[0] - 1.537398934 * c[1] - 0.498615861 * c[2],
          -0.969224334 * c[0] + 1.875930071 * c[1] + 0.041554224 * c[2],
          0.055639423 * c[0] - 0.204011202 * c[1] + 1.057148933 * c[2]};
}

const Vec3 kWhite = linearToXyz({1.0, 1.0, 1.0});  // D65, the reference white

Vec3 xyzToYcxcz(const Vec3& c) {
  double x = c[0] / kWhite[0], y = c[1] / kWhite[1], z = c[2] / kWhite[2];
  return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Vec3 ycxczToXyz(const Vec3& c) {
  double y = (c[0] + 16.0) / 116.0;
  return {(y + c[1] / 500.0) * kWhite[0], y * kWhite[1], (y - c[2] / 200.0) * kWhite[2]};
}

Vec3 xyzToLab(const Vec3& c) {
  auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : t * (24389.0 / 27.0) / 116.0 + 16.0 / 116.0; };
  double fx = f(c[0] / kWhite[0]), fy = f(c[1] / kWhite[1]), fz = f(c[2] / kWhite[2]);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// Hunt-adjusted L*a*b* of a linear RGB colour (clamped to the displayable range).
Vec3 huntLab(Vec3 linear) {
  for (double& v : linear) v = std::clamp(v, 0.0, 1.0);
  Vec3 lab = xyzToLab(linearToXyz(linear));
  return {lab[0], 0.01 * lab[0] * lab[1], 0.01 * lab[0] * lab[2]};
}

double hyab(const Vec3& a, const Vec3& b) {
  return std::abs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]);
}

// Runs fn(first, end) over [0, rows) split across the machine's threads: the metric runs while
// the device is idle, so the benchmark's error frames need not wait on one core.
template <typename Fn>
void parallelRows(uint32_t rows, Fn fn) {
  const uint32_t threads = std::clamp(std::thread::hardware_concurrency(), 1u, 16u);
  if (threads == 1 || rows < 64) return fn(0u, rows);
  std::vector<std::thread> pool;
  const uint32_t step = (rows + threads - 1) / threads;
  for (uint32_t first = step; first < rows; first += step) pool.emplace_back(fn, first, std::min(rows, first + step));
  fn(0u, std::min(rows, step));
  for (std::thread& t : pool) t.join();
}

// One 1D pass of a centred, odd-length kernel along x or y, borders replicated. Along x the
// interior skips the clamping; along y whole rows are accumulated, one kernel tap at a time, so
// that the pass reads memory in order (a column walk was most of the metric's time).
void convolvePass(const std::vector<double>& kernel, const std::vector<double>& in, std::vector<double>& out, uint32_t w,
                  uint32_t h, bool alongX) {
  const int r = int(kernel.size() / 2);
  out.resize(in.size());
  if (!alongX) {
    parallelRows(h, [&](uint32_t y0, uint32_t y1) {
      for (uint32_t y = y0; y < y1; ++y) {
        double* row = &out[size_t(y) * w];
        std::fill(row, row + w, 0.0);
        for (int k = -r; k <= r; ++k) {
          const double c = kernel[size_t(k + r)];
          const double* src = &in[size_t(std::clamp(int(y) + k, 0, int(h) - 1)) * w];
          for (uint32_t x = 0; x < w; ++x) row[x] += c * src[x];
        }
      }
    });
    return;
  }
  const int n = int(w);
  parallelRows(h, [&](uint32_t y0, uint32_t y1) {
    for (uint32_t y = y0; y < y1; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        const int i = int(x);
        const size_t line = size_t(y) * w;  // the first sample of this row
        double sum = 0;
        if (i >= r && i + r < n) {
          const double* p = &in[line + size_t(i - r)];
          for (int k = 0; k <= 2 * r; ++k) sum += kernel[size_t(k)] * p[k];
        } else {
          for (int k = -r; k <= r; ++k) sum += kernel[size_t(k + r)] * in[line + size_t(std::clamp(i + k, 0, n - 1))];
        }
        out[size_t(y) * w + x] = sum;
      }
  });
}

// Separable convolution: kx along x, then ky along y, into `out`. The intermediate buffer is
// kept per thread: fresh multi-megabyte buffers cost more in page faults than the passes do.
void convolve(const std::vector<double>& kx, const std::vector<double>& ky, const std::vector<double>& in, uint32_t w,
              uint32_t h, std::vector<double>& out) {
  thread_local std::vector<double> tmp;
  convolvePass(kx, in, tmp, w, h, true);
  convolvePass(ky, tmp, out, w, h, false);
}

// The largest of the CSFs' b parameters sets one kernel radius for all three channels, as in the
// authors' implementation: three standard deviations of the widest Gaussian.
constexpr double kWidestB = 0.04;

// The contrast sensitivity function of one channel as a sum of two Gaussians (the paper's
// a1, b1, a2, b2, x in degrees), applied as separable Gaussians and normalized to sum to one.
std::vector<double> csfFilter(const std::vector<double>& channel, uint32_t w, uint32_t h, double a1, double b1, double a2,
                              double b2, double ppd) {
  const int radius = int(std::ceil(3.0 * std::sqrt(kWidestB / (2.0 * kPi * kPi)) * ppd));
  std::vector<double> result(channel.size(), 0.0), part;
  double total = 0;
  std::vector<std::pair<double, std::vector<double>>> terms;
  for (auto [a, b] : {std::pair{a1, b1}, std::pair{a2, b2}}) {
    if (a == 0) continue;
    std::vector<double> g(size_t(2 * radius + 1));
    double sum = 0;
    for (int i = -radius; i <= radius; ++i) {
      double x = i / ppd;
      g[size_t(i + radius)] = std::exp(-kPi * kPi * x * x / b);
      sum += g[size_t(i + radius)];
    }
    double weight = a * std::sqrt(kPi / b);
    total += weight * sum * sum;  // the 2D kernel's sum
    terms.push_back({weight, g});
  }
  for (auto& [weight, g] : terms) {
    convolve(g, g, channel, w, h, part);
    for (size_t i = 0; i < result.size(); ++i) result[i] += weight * part[i];
  }
  for (double& v : result) v /= total;
  return result;
}

// Edge (first derivative) and point (second derivative) magnitudes of the achromatic channel.
struct Features {
  std::vector<double> edges, points;
};

Features detectFeatures(const std::vector<double>& y, uint32_t w, uint32_t h, double ppd) {
  const double sigma = 0.5 * 0.082 * ppd;  // the paper's feature width of 0.082 degrees
  const int radius = int(std::ceil(3.0 * sigma));
  const size_t n = size_t(2 * radius + 1);
  std::vector<double> g(n), d1(n), d2(n);
  double gsum = 0;
  for (int i = -radius; i <= radius; ++i) {
    double x = i, e = std::exp(-x * x / (2 * sigma * sigma));
    g[size_t(i + radius)] = e;
    d1[size_t(i + radius)] = -x * e;
    d2[size_t(i + radius)] = (x * x / (sigma * sigma) - 1.0) * e;
    gsum += e;
  }
  for (double& v : g) v /= gsum;
  // Derivative kernels: positive weights sum to 1, negative ones to -1.
  auto balance = [](std::vector<double>& k) {
    double pos = 0, neg = 0;
    for (double v : k) (v > 0 ? pos : neg) += v;
    for (double& v : k) v = v > 0 ? v / pos : (v < 0 ? v / -neg : 0.0);
  };
  balance(d1);
  balance(d2);
  Features f;
  std::vector<double> along, across;
  for (auto [k, magnitude] : {std::pair{&d1, &f.edges}, std::pair{&d2, &f.points}}) {
    convolve(*k, g, y, w, h, along);
    convolve(g, *k, y, w, h, across);
    magnitude->resize(y.size());
    for (size_t i = 0; i < y.size(); ++i) (*magnitude)[i] = std::hypot(along[i], across[i]);
  }
  return f;
}

// Hunt-adjusted L*a*b* after the CSF filtering, and the edge and point magnitudes.
FlipReference::Data prepare(const Image8& image, double ppd) {
  const uint32_t w = image.width, h = image.height;
  const size_t n = size_t(w) * h;
  std::vector<double> ch[3];
  for (auto& c : ch) c.resize(n);
  FlipReference::Data p;
  std::vector<double> achro(n);  // normalized achromatic channel, for the features
  for (size_t i = 0; i < n; ++i) {
    const std::array<double, 256>& decode = srgbTable();
    Vec3 linear{decode[image.rgba[i * 4]], decode[image.rgba[i * 4 + 1]], decode[image.rgba[i * 4 + 2]]};
    Vec3 ycc = xyzToYcxcz(linearToXyz(linear));
    for (int k = 0; k < 3; ++k) ch[k][i] = ycc[size_t(k)];
    achro[i] = (ycc[0] + 16.0) / 116.0;
  }
  // The paper's CSF parameters (a1, b1, a2, b2) for the achromatic, red-green and blue-yellow channels.
  std::vector<double> yy = csfFilter(ch[0], w, h, 1.0, 0.0047, 0.0, 1e-5, ppd);
  std::vector<double> cx = csfFilter(ch[1], w, h, 1.0, 0.0053, 0.0, 1e-5, ppd);
  std::vector<double> cz = csfFilter(ch[2], w, h, 34.1, 0.04, 13.5, 0.025, ppd);
  p.lab.resize(n);
  parallelRows(h, [&](uint32_t y0, uint32_t y1) {
    for (size_t i = size_t(y0) * w; i < size_t(y1) * w; ++i) p.lab[i] = huntLab(xyzToLinear(ycxczToXyz({yy[i], cx[i], cz[i]})));
  });
  Features f = detectFeatures(achro, w, h, ppd);
  p.edges = std::move(f.edges);
  p.points = std::move(f.points);
  return p;
}

}  // namespace

FlipReference::FlipReference(const Image8& reference, double ppd)
    : width_(reference.width), height_(reference.height), ppd_(ppd), data_(prepare(reference, ppd)) {}

FlipResult FlipReference::compare(const Image8& test) const {
  if (test.width != width_ || test.height != height_ || width_ == 0) {
    throw std::invalid_argument("FLIP needs two images of the same, non-zero size");
  }
  const size_t n = size_t(width_) * height_;
  const Data& r = data_;
  const Data t = prepare(test, ppd_);

  constexpr double qc = 0.7, pc = 0.4, pt = 0.95, qf = 0.5;
  const double cmax = std::pow(hyab(huntLab({0, 1, 0}), huntLab({0, 0, 1})), qc);
  FlipResult result;
  result.perPixel.resize(n);
  parallelRows(height_, [&](uint32_t y0, uint32_t y1) {
    for (size_t i = size_t(y0) * width_; i < size_t(y1) * width_; ++i) {
      double dc = std::pow(hyab(r.lab[i], t.lab[i]), qc);
      // Compress: differences up to pc * cmax map to [0, pt], the rest to [pt, 1].
      double colour = dc < pc * cmax ? dc * pt / (pc * cmax) : pt + (dc - pc * cmax) / (cmax - pc * cmax) * (1.0 - pt);
      colour = std::min(colour, 1.0);
      double feature = std::pow(std::max(std::abs(r.edges[i] - t.edges[i]), std::abs(r.points[i] - t.points[i])) /
                                    std::sqrt(2.0),
                                qf);
      result.perPixel[i] = float(std::pow(colour, 1.0 - feature));
    }
  });
  double sum = 0;
  for (float e : result.perPixel) sum += e;
  result.mean = sum / double(n);
  return result;
}

FlipResult flip(const Image8& reference, const Image8& test, double ppd) {
  if (reference.width != test.width || reference.height != test.height || reference.width == 0) {
    throw std::invalid_argument("FLIP needs two images of the same, non-zero size");
  }
  return FlipReference(reference, ppd).compare(test);
}

}  // namespace motorka

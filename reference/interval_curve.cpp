#include "reference/interval_curve.hpp"

#include "reference/qpoly.hpp"

namespace gsm {

namespace {
std::vector<Rational> derivative(const std::vector<Rational>& c, const Rational& scale) {
  std::vector<Rational> d;
  for (std::size_t k = 1; k < c.size(); ++k) d.push_back(c[k] * Rational(static_cast<long>(k)) * scale);
  if (d.empty()) d.push_back(Rational(0));
  return d;
}

template <class I, class From>
CurveTable<I> make_table(const ExactTable& ex, From from) {
  CurveTable<I> t;
  t.n = ex.n;
  t.p = ex.p;
  auto convert = [&](const std::vector<std::array<std::vector<Rational>, 2>>& src,
                     std::vector<std::array<std::vector<I>, 2>>& dst) {
    dst.resize(src.size());
    for (std::size_t j = 0; j < src.size(); ++j)
      for (int a = 0; a < 2; ++a)
        for (const auto& q : src[j][a]) dst[j][a].push_back(from(q));
  };
  convert(ex.pos, t.pos);
  convert(ex.du, t.du);
  convert(ex.duu, t.duu);
  auto convert1 = [&](const std::vector<std::vector<Rational>>& src, std::vector<std::vector<I>>& dst) {
    dst.resize(src.size());
    for (std::size_t j = 0; j < src.size(); ++j)
      for (const auto& q : src[j]) dst[j].push_back(from(q));
  };
  convert1(ex.kcross, t.kcross);
  convert1(ex.kM, t.kM);
  convert1(ex.kMs, t.kMs);
  return t;
}
}  // namespace

ExactTable make_exact_table(const std::vector<RationalSpan>& spans) {
  ExactTable ex;
  ex.n = static_cast<int>(spans.size());
  ex.p = spans.empty() ? 0 : static_cast<int>(spans[0].coeff[0].size()) - 1;
  ex.period = 0;
  for (const auto& sp : spans) {
    const Rational h = sp.t1 - sp.t0;
    ex.t0.push_back(sp.t0);
    ex.h.push_back(h);
    ex.period += h;
    std::array<std::vector<Rational>, 2> pos, du, duu;
    for (int a = 0; a < 2; ++a) {
      pos[a] = sp.coeff[a];
      du[a] = derivative(pos[a], Rational(1) / h);
      duu[a] = derivative(du[a], Rational(1) / h);
    }
    ex.pos.push_back(pos);
    ex.du.push_back(du);
    ex.duu.push_back(duu);
    const QPoly x(pos[0]), y(pos[1]);
    const QPoly x1 = x.derivative(), y1 = y.derivative(), x2 = x1.derivative(), y2 = y1.derivative();
    const QPoly x3 = x2.derivative(), y3 = y2.derivative();
    const QPoly cross = x1 * y2 - y1 * x2;
    const QPoly M = (x1 * y3 - y1 * x3) * (x1 * x1 + y1 * y1) - Rational(3) * cross * (x1 * x2 + y1 * y2);
    auto coeffs = [](const QPoly& q) { return q.c.empty() ? std::vector<Rational>{Rational(0)} : q.c; };
    ex.kcross.push_back(coeffs(cross));
    ex.kM.push_back(coeffs(M));
    ex.kMs.push_back(coeffs(M.derivative()));
  }
  return ex;
}

CurveTable<Ivl> make_ivl_table(const ExactTable& ex) {
  return make_table<Ivl>(ex, [](const Rational& q) { return Ivl::of(q); });
}
CurveTable<Mp> make_mp_table(const ExactTable& ex) {
  return make_table<Mp>(ex, [](const Rational& q) { return Mp::of(q); });
}

}  // namespace gsm

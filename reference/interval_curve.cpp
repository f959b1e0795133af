#include "reference/interval_curve.hpp"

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

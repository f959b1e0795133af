#include "reference/certification/interval_curve.hpp"

#include "reference/numbers/qpoly.hpp"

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
  t.layout = ex.layout;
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
  t.kjump = ex.kjump;
  t.kM_in = ex.kM_in;
  t.kM_exact = std::make_shared<const std::vector<std::vector<Rational>>>(ex.kM);
  t.kM_changes = ex.kM_changes;
  t.kcross_roots = ex.kcross_roots;
  t.kcross_in = ex.kcross_in;
  return t;
}
}  // namespace

SpanLayout SpanLayout::of(const std::vector<int>& counts) {
  SpanLayout l;
  l.first.clear();
  l.count = counts;
  l.offset.clear();
  int largest = 0, stored = 0;
  for (int c : counts) largest = std::max(largest, c);
  l.stride = counts.size() == 1 ? 0 : 4L * largest + 4;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    l.first.push_back(stored);
    l.offset.push_back(static_cast<long>(c) * l.stride);
    stored += counts[c];
  }
  return l;
}

ExactTable make_exact_table(const std::vector<RationalSpan>& spans, bool curvature,
                            const std::vector<int>& curve_counts) {
  ExactTable ex;
  ex.n = static_cast<int>(spans.size());
  ex.layout = SpanLayout::of(curve_counts.empty() ? std::vector<int>{ex.n} : curve_counts);
  for (int c = 0; c < ex.layout.curves(); ++c) {
    Rational period = 0;
    for (int j = 0; j < ex.layout.count[static_cast<std::size_t>(c)]; ++j) {
      const auto& sp = spans[static_cast<std::size_t>(ex.layout.first[static_cast<std::size_t>(c)] + j)];
      period += sp.t1 - sp.t0;
    }
    ex.curve_period.push_back(period);
  }
  ex.p = spans.empty() ? 0 : static_cast<int>(spans[0].coeff[0].size()) - 1;
  for (const auto& sp : spans) {
    const Rational h = sp.t1 - sp.t0;
    ex.t0.push_back(sp.t0);
    ex.h.push_back(h);
    std::array<std::vector<Rational>, 2> pos, du, duu;
    for (int a = 0; a < 2; ++a) {
      pos[a] = sp.coeff[a];
      du[a] = derivative(pos[a], Rational(1) / h);
      duu[a] = derivative(du[a], Rational(1) / h);
    }
    ex.pos.push_back(pos);
    ex.du.push_back(du);
    ex.duu.push_back(duu);
    if (!curvature) continue;
    const QPoly x(pos[0]), y(pos[1]);
    const QPoly x1 = x.derivative(), y1 = y.derivative(), x2 = x1.derivative(), y2 = y1.derivative();
    const QPoly x3 = x2.derivative(), y3 = y2.derivative();
    const QPoly cross = x1 * y2 - y1 * x2;
    const QPoly M = (x1 * y3 - y1 * x3) * (x1 * x1 + y1 * y1) - Rational(3) * cross * (x1 * x2 + y1 * y2);
    auto coeffs = [](const QPoly& q) { return q.c.empty() ? std::vector<Rational>{Rational(0)} : q.c; };
    ex.kcross.push_back(coeffs(cross));
    ex.kM.push_back(coeffs(M));
    ex.kMs.push_back(coeffs(M.derivative()));
    ex.kM_in.push_back({M.is_zero() ? 0 : sign_right_of(M, Rational(0)), M.is_zero() ? 0 : sign_left_of(M, Rational(1))});
    ex.kcross_in.push_back(cross.is_zero() ? 0 : sign_right_of(cross, Rational(0)));
    // Isolated roots in (0, 1), refined to about 2^-70, rounded outward to doubles.
    const Rational fine(mpz_class(1), mpz_class(1) << 70);
    auto enclose = [&](const QPoly& sf, IsolatingInterval r) {
      refine(sf, r, fine);
      return std::array<double, 2>{to_double_down(r.lo), to_double_up(r.hi)};
    };
    std::vector<std::array<double, 2>> changes, croots;
    if (!M.is_zero() && M.degree() >= 1) {
      const QPoly sf = square_free(M);
      for (const auto& r : isolate_roots(sf, Rational(0), Rational(1))) {
        const int before = r.lo == r.hi ? sign_left_of(M, r.lo) : sign(M(r.lo));
        const int after = r.lo == r.hi ? sign_right_of(M, r.hi) : sign(M(r.hi));
        if (before != after) changes.push_back(enclose(sf, r));
      }
    }
    if (!cross.is_zero() && cross.degree() >= 1) {
      const QPoly sf = square_free(cross);
      for (const auto& r : isolate_roots(sf, Rational(0), Rational(1))) croots.push_back(enclose(sf, r));
    }
    ex.kM_changes.push_back(std::move(changes));
    ex.kcross_roots.push_back(std::move(croots));
  }
  // Curvature jumps at the knots: κ^2 = cross^2 / speed2^3 is rational, signs and squares decide.
  for (int j = 0; curvature && j < ex.n; ++j) {
    const int i = ex.layout.span_of(static_cast<long>(ex.layout.w_of_span(j)) - 1);  // the span before, on j's curve
    auto at = [](const std::vector<Rational>& c, const Rational& s) -> Rational {
      Rational r = 0;
      for (auto it = c.rbegin(); it != c.rend(); ++it) r = r * s + *it;
      return r;
    };
    auto speed2 = [&](int k, const Rational& s) -> Rational {
      const Rational a = at(ex.du[k][0], s), b = at(ex.du[k][1], s);
      return a * a + b * b;
    };
    // cross of C_s divided by h^3 gives the cross of C_u: κ = cross_u / |C_u|^3.
    const Rational cl = at(ex.kcross[i], Rational(1)) / (ex.h[i] * ex.h[i] * ex.h[i]);
    const Rational cr = at(ex.kcross[j], Rational(0)) / (ex.h[j] * ex.h[j] * ex.h[j]);
    const Rational vl = speed2(i, Rational(1)), vr = speed2(j, Rational(0));
    const int sl = sign(cl), sr = sign(cr);
    int jump;
    if (sl != sr) jump = sl < sr ? 1 : -1;
    else if (sl == 0) jump = 0;
    else {
      const Rational kl2 = cl * cl / (vl * vl * vl), kr2 = cr * cr / (vr * vr * vr);
      const int mag = kr2 > kl2 ? 1 : (kr2 < kl2 ? -1 : 0);
      jump = sl > 0 ? mag : -mag;
    }
    ex.kjump.push_back(jump);
  }
  return ex;
}

CurveTable<Ivl> make_ivl_table(const ExactTable& ex) {
  return make_table<Ivl>(ex, [](const Rational& q) { return ivl_of(q); });
}
CurveTable<Mp> make_mp_table(const ExactTable& ex) {
  return make_table<Mp>(ex, [](const Rational& q) { return Mp::of(q); });
}

}  // namespace gsm

// Nelder-Mead simplex minimiser and central-difference Hessian.
#include "stats/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace rainslide::stats {

namespace {

double safe_eval(const Objective& f, const Eigen::VectorXd& x, std::size_t& evaluations) {
  ++evaluations;
  const double v = f(x);
  return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
}

// One Nelder-Mead run; returns the best vertex.
NelderMeadResult run_simplex(const Objective& f, const Eigen::VectorXd& x0,
                             const NelderMeadParams& p, std::size_t budget) {
  const Eigen::Index d = x0.size();
  std::vector<Eigen::VectorXd> vertex(static_cast<std::size_t>(d + 1), x0);
  std::vector<double> value(static_cast<std::size_t>(d + 1));
  NelderMeadResult r;
  for (Eigen::Index i = 0; i < d; ++i) vertex[static_cast<std::size_t>(i + 1)](i) += p.initial_step;
  for (std::size_t i = 0; i < vertex.size(); ++i) value[i] = safe_eval(f, vertex[i], r.evaluations);

  std::vector<std::size_t> order(vertex.size());
  while (true) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return value[a] < value[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[order.size() - 2];

    double size = 0.0;
    for (const auto& v : vertex) size = std::max(size, (v - vertex[best]).cwiseAbs().maxCoeff());
    const double spread = value[worst] - value[best];
    if (std::isfinite(value[best]) && spread <= p.f_tolerance && size <= p.x_tolerance) {
      r.converged = true;
      break;
    }
    if (r.evaluations >= budget) break;

    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(d);
    for (std::size_t i : order)
      if (i != worst) centroid += vertex[i];
    centroid /= static_cast<double>(d);

    const Eigen::VectorXd reflected = centroid + (centroid - vertex[worst]);
    const double f_reflected = safe_eval(f, reflected, r.evaluations);
    if (f_reflected < value[best]) {
      const Eigen::VectorXd expanded = centroid + 2.0 * (centroid - vertex[worst]);
      const double f_expanded = safe_eval(f, expanded, r.evaluations);
      if (f_expanded < f_reflected) {
        vertex[worst] = expanded;
        value[worst] = f_expanded;
      } else {
        vertex[worst] = reflected;
        value[worst] = f_reflected;
      }
      continue;
    }
    if (f_reflected < value[second]) {
      vertex[worst] = reflected;
      value[worst] = f_reflected;
      continue;
    }
    // Contract towards the better of the worst point and its reflection.
    const bool outside = f_reflected < value[worst];
    const Eigen::VectorXd contracted =
        outside ? Eigen::VectorXd(centroid + 0.5 * (reflected - centroid))
                : Eigen::VectorXd(centroid + 0.5 * (vertex[worst] - centroid));
    const double f_contracted = safe_eval(f, contracted, r.evaluations);
    if (f_contracted < std::min(f_reflected, value[worst])) {
      vertex[worst] = contracted;
      value[worst] = f_contracted;
      continue;
    }
    for (std::size_t i = 0; i < vertex.size(); ++i) {
      if (i == best) continue;
      vertex[i] = vertex[best] + 0.5 * (vertex[i] - vertex[best]);
      value[i] = safe_eval(f, vertex[i], r.evaluations);
    }
  }
  const auto best =
      static_cast<std::size_t>(std::min_element(value.begin(), value.end()) - value.begin());
  r.x = vertex[best];
  r.f = value[best];
  return r;
}

}  // namespace

NelderMeadResult nelder_mead(const Objective& f, const Eigen::VectorXd& x0,
                             const NelderMeadParams& params) {
  if (x0.size() == 0) throw std::invalid_argument("nelder_mead: empty start point");
  if (!x0.allFinite()) throw std::invalid_argument("nelder_mead: start point is not finite");
  if (!(params.initial_step > 0.0))
    throw std::invalid_argument("nelder_mead: initial_step must be positive");
  NelderMeadResult result = run_simplex(f, x0, params, params.max_evaluations);
  for (std::size_t k = 0; k < params.restarts && result.evaluations < params.max_evaluations; ++k) {
    NelderMeadParams again = params;
    again.initial_step = params.initial_step * 0.1;
    NelderMeadResult next =
        run_simplex(f, result.x, again, params.max_evaluations - result.evaluations);
    next.evaluations += result.evaluations;
    const bool moved = next.f < result.f - params.f_tolerance;
    if (next.f <= result.f) {
      result.x = next.x;
      result.f = next.f;
    }
    result.evaluations = next.evaluations;
    result.converged = next.converged;
    if (!moved) break;  // the restart found nothing better: a genuine minimum
  }
  return result;
}

Eigen::MatrixXd numeric_hessian(const Objective& f, const Eigen::VectorXd& x, double step) {
  const Eigen::Index d = x.size();
  Eigen::VectorXd h(d);
  for (Eigen::Index i = 0; i < d; ++i) h(i) = step * std::max(1.0, std::fabs(x(i)));
  Eigen::MatrixXd hess(d, d);
  const double f0 = f(x);
  for (Eigen::Index i = 0; i < d; ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp(i) += h(i);
    xm(i) -= h(i);
    hess(i, i) = (f(xp) - 2.0 * f0 + f(xm)) / (h(i) * h(i));
    for (Eigen::Index j = 0; j < i; ++j) {
      Eigen::VectorXd pp = x, pm = x, mp = x, mm = x;
      pp(i) += h(i);
      pp(j) += h(j);
      pm(i) += h(i);
      pm(j) -= h(j);
      mp(i) -= h(i);
      mp(j) += h(j);
      mm(i) -= h(i);
      mm(j) -= h(j);
      hess(i, j) = hess(j, i) = (f(pp) - f(pm) - f(mp) + f(mm)) / (4.0 * h(i) * h(j));
    }
  }
  return hess;
}

}  // namespace rainslide::stats

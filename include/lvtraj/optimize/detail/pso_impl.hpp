#pragma once
/// \file particle_swarm<P>::solve, the swarm's iteration (declared, with its algorithms documented, in pso.hpp).
#include <lvtraj/optimize/pso.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace lvtraj::optimize {

template <constrained_problem P>
template <class Progress>
  requires std::invocable<Progress&, int, double, double>
typename particle_swarm<P>::summary particle_swarm<P>::solve(const P& problem, Progress&& progress) const {
  const options& o = opts_;
  detail::validate_options(o);

  // ---- sizes (run-time ones read here, concepts.hpp) and bounds ----
  const int n = optimize::variable_count(problem);
  const int m = optimize::constraint_count(problem);
  if (!(n >= 1)) throw invalid_input("variable_count()", n, ">= 1");
  if (!(m >= 0)) throw invalid_input("constraint_count()", m, ">= 0");
  const vector_x lo = problem.lower_bounds();
  const vector_x hi = problem.upper_bounds();
  if (lo.size() != n) throw invalid_input("lower_bounds().size()", static_cast<double>(lo.size()), "variable_count()");
  if (hi.size() != n) throw invalid_input("upper_bounds().size()", static_cast<double>(hi.size()), "variable_count()");
  detail::check_bounds(lo, hi, true);
  vector_c c_scale = o.c_scale;
  if constexpr (num_constraints == Eigen::Dynamic) {
    if (c_scale.size() == 0) c_scale.setOnes(m);
    else if (c_scale.size() != m)
      throw invalid_input("particle_swarm::options::c_scale.size()", static_cast<double>(c_scale.size()),
                          "constraint_count() (or 0: ones)");
  }
  const vector_x range = hi - lo;
  const vector_x vmax = std::isinf(o.velocity_clamp) ? vector_x::Constant(n, std::numeric_limits<double>::infinity())
                                                      : vector_x(o.velocity_clamp * range);

  // ---- storage, allocated once ----
  const int S = o.swarm_size;
  const int K = o.informants;
  const auto uS = static_cast<std::size_t>(S);
  std::vector<particle> swarm(uS);
  std::vector<int> nb(uS);  // index of the best informant of each particle (its "l")
  std::vector<int> links(o.topology == neighbourhood::adaptive_random ? uS * static_cast<std::size_t>(K) : 0);
  std::vector<double> scratch(uS);
  std::vector<char> ok(uS);
  for (int i = 0; i < S; ++i) {
    particle& q = swarm[static_cast<std::size_t>(i)];
    q.rng = detail::xoshiro256ss(o.seed, static_cast<std::uint64_t>(i));
    for (auto* v : {&q.x, &q.v, &q.p, &q.g, &q.dir, &q.xp}) v->resize(n);  // no-ops for fixed sizes
    q.c.resize(m);
  }
  detail::xoshiro256ss topo_rng(o.seed, static_cast<std::uint64_t>(-1));  // stream distinct from every particle's

  const int T = std::min(o.threads, S);
  detail::static_thread_pool pool(T);
  // Particles are handed out one at a time from a shared counter (dynamic scheduling): flights of different
  // lengths balance across threads. Each particle's work reads only its own state, its own RNG stream and the
  // others' bests of the previous iteration, so who computes it does not change a bit of the result.
  std::atomic<int> next_particle{0};
  const auto for_each_particle = [&](auto&& body) {
    for (int i = next_particle.fetch_add(1, std::memory_order_relaxed); i < S;
         i = next_particle.fetch_add(1, std::memory_order_relaxed))
      body(i);
  };

  // ---- parallel phases: only particle i's own state (and read-only bests of others) is touched for particle i ----
  auto init_job = [&](int /*thread*/) {
    for_each_particle([&](int i) {
      particle& q = swarm[static_cast<std::size_t>(i)];
      // Clerc 2012, initialisation: x ~ U(l, u), v ~ U(l - x, u - x).
      for (int d = 0; d < n; ++d) q.x[d] = q.rng.uniform(lo[d], hi[d]);
      for (int d = 0; d < n; ++d) {
        q.v[d] = std::clamp(q.rng.uniform(lo[d] - q.x[d], hi[d] - q.x[d]), -vmax[d], vmax[d]);
      }
      ok[static_cast<std::size_t>(i)] = evaluate(problem, q.x, q.now, q.c, c_scale);
    });
  };

  auto move_job = [&](int /*thread*/) {
    for_each_particle([&](int i) {
      particle& q = swarm[static_cast<std::size_t>(i)];
      const int li = nb[static_cast<std::size_t>(i)];
      const vector_x& p = q.p;
      const vector_x& l = swarm[static_cast<std::size_t>(li)].p;
      if (o.rule == update_rule::spso2011) {
        // Clerc 2012, SPSO-2011: p' = x + c1 U(0,1) (p - x), l' = x + c2 U(0,1) (l - x) (one U per coordinate),
        // G = (x + p' + l') / 3, or G = (x + p') / 2 when the particle is its own best informant.
        vector_x& g = q.g;
        if (li == i) {
          for (int d = 0; d < n; ++d) g[d] = q.x[d] + o.c1 * q.rng.uniform() * (p[d] - q.x[d]) / 2.0;
        } else {
          for (int d = 0; d < n; ++d) {
            const double r1 = q.rng.uniform(), r2 = q.rng.uniform();
            g[d] = q.x[d] + (o.c1 * r1 * (p[d] - q.x[d]) + o.c2 * r2 * (l[d] - q.x[d])) / 3.0;
          }
        }
        // Clerc 2012: x' ~ uniform in the hypersphere H(G, |G - x|); v <- w v + x' - x.
        const double radius = (g - q.x).norm();
        vector_x& dir = q.dir;
        for (int d = 0; d < n; d += 2) {
          const auto [a, b] = q.rng.normal_pair();
          dir[d] = a;
          if (d + 1 < n) dir[d + 1] = b;
        }
        const double dn = dir.norm();
        const double r = radius * std::pow(q.rng.uniform(), 1.0 / n);  // uniform in volume
        if (dn > 0.0) q.xp = g + (r / dn) * dir;
        else q.xp = g;
        q.v = o.w * q.v + (q.xp - q.x);
      } else {
        // Clerc & Kennedy 2002: v <- chi (v + phi1 r1 (p - x) + phi2 r2 (l - x)), r ~ U(0,1) per coordinate,
        // written as w v + c1 r1 (p - x) + c2 r2 (l - x) with w = chi, c = chi phi / 2.
        for (int d = 0; d < n; ++d) {
          const double r1 = q.rng.uniform(), r2 = q.rng.uniform();
          q.v[d] = o.w * q.v[d] + o.c1 * r1 * (p[d] - q.x[d]) + o.c2 * r2 * (l[d] - q.x[d]);
        }
      }
      // Eberhart & Shi 2000: |v_d| <= V_max,d.
      q.v = q.v.cwiseMax(-vmax).cwiseMin(vmax);
      q.x += q.v;
      // Clerc 2012, confinement: x_d <- bound, v_d <- -0.5 v_d.
      for (int d = 0; d < n; ++d) {
        if (q.x[d] < lo[d]) {
          q.x[d] = lo[d];
          q.v[d] *= -0.5;
        } else if (q.x[d] > hi[d]) {
          q.x[d] = hi[d];
          q.v[d] *= -0.5;
        }
      }
      ok[static_cast<std::size_t>(i)] = evaluate(problem, q.x, q.now, q.c, c_scale);
    });
  };

  // ---- serial helpers (calling thread, particle index order) ----
  summary out;
  out.x.setConstant(n, std::numeric_limits<double>::quiet_NaN());
  out.c.setConstant(m, std::numeric_limits<double>::quiet_NaN());
  rank best;  // rank of out.x (reported best; Deb at constraint_tolerance, or phi)
  long long successes = 0;
  const double tol = o.constraint_tolerance;

  const auto count_and_archive = [&] {
    for (int i = 0; i < S; ++i) {
      const particle& q = swarm[static_cast<std::size_t>(i)];
      ++out.evaluations;
      if (!ok[static_cast<std::size_t>(i)]) {
        ++out.failed_evaluations;
        continue;
      }
      ++successes;
      if (better(q.now, best, tol)) {
        best = q.now;
        out.x = q.x;
        out.c = q.c;
      }
    }
  };

  const auto best_of = [&](int a, int b, double eps) {  // ties to the first argument
    return better(swarm[static_cast<std::size_t>(b)].best, swarm[static_cast<std::size_t>(a)].best, eps) ? b : a;
  };

  const auto draw_links = [&] {
    for (auto& j : links) j = topo_rng.index(S);
  };

  // Neighbourhood bests for the next move (ties go to the lower index through the scan order).
  const auto update_neighbourhoods = [&](double eps) {
    switch (o.topology) {
      case neighbourhood::global: {
        int g = 0;
        for (int i = 1; i < S; ++i) g = best_of(g, i, eps);
        std::fill(nb.begin(), nb.end(), g);
        break;
      }
      case neighbourhood::ring:
        for (int i = 0; i < S; ++i) {
          int b = best_of((i + S - 1) % S, i, eps);
          nb[static_cast<std::size_t>(i)] = best_of(b, (i + 1) % S, eps);
        }
        break;
      case neighbourhood::adaptive_random:
        // Clerc 2012: particle m informs itself and K random particles; l_i = best p among i's informants.
        for (int i = 0; i < S; ++i) nb[static_cast<std::size_t>(i)] = i;
        for (int m = 0; m < S; ++m) {
          for (int k = 0; k < K; ++k) {
            int& target = nb[static_cast<std::size_t>(links[static_cast<std::size_t>(m * K + k)])];
            target = best_of(target, m, eps);
          }
        }
        break;
    }
  };

  const auto swarm_best = [&](double eps) {
    int g = 0;
    for (int i = 1; i < S; ++i) g = best_of(g, i, eps);
    return swarm[static_cast<std::size_t>(g)].best;
  };

  // ---- initial swarm ----
  next_particle.store(0, std::memory_order_relaxed);  // published to the workers by the pool's barrier
  pool.run(init_job);
  count_and_archive();
  for (auto& q : swarm) {
    q.p = q.x;
    q.best = q.now;
  }

  // Takahama & Sakai 2006: eps_0 = viol of the theta-th best initial point, theta = 0.2 S (successful points only).
  const bool use_eps = m > 0 && o.constraints == constraint_handling::feasibility_rules &&
                       o.epsilon_fraction > 0.0;
  const int t_c = use_eps ? std::min(o.epsilon_max_iterations,
                                     static_cast<int>(std::ceil(o.epsilon_fraction * o.max_iterations)))
                          : 0;
  double eps0 = tol;
  if (use_eps) {
    std::size_t m = 0;
    for (const auto& q : swarm) {
      if (std::isfinite(q.now.viol)) scratch[m++] = q.now.viol;
    }
    if (m > 0) {
      const auto th = static_cast<std::ptrdiff_t>(static_cast<double>(m - 1) * 0.2);
      std::nth_element(scratch.begin(), scratch.begin() + th, scratch.begin() + static_cast<std::ptrdiff_t>(m));
      eps0 = std::max(tol, scratch[static_cast<std::size_t>(th)]);
    }
  }
  const auto epsilon = [&](int k) {
    if (k >= t_c) return tol;
    return std::max(tol, eps0 * std::pow(1.0 - static_cast<double>(k) / t_c, o.epsilon_exponent));
  };

  if (o.topology == neighbourhood::adaptive_random) draw_links();
  update_neighbourhoods(epsilon(0));
  rank gbest = swarm_best(epsilon(0));

  const auto finish = [&](status s) {
    out.status = s;
    for (int i = 0; i < S; ++i) nb[static_cast<std::size_t>(i)] = i;  // nb is free now: reused as the order
    std::stable_sort(nb.begin(), nb.end(), [&](int a, int b) {
      return better(swarm[static_cast<std::size_t>(a)].best, swarm[static_cast<std::size_t>(b)].best, tol);
    });
    out.personal_bests.reserve(uS);
    for (const int i : nb) out.personal_bests.push_back(swarm[static_cast<std::size_t>(i)].p);
    out.f = best.f;
    out.violation = best.viol;
    out.feasible = successes > 0 && best.viol <= tol;
    if (successes == 0) out.status = status::evaluation_failed;
    else if (!out.feasible && s == status::converged) out.status = status::stagnated_infeasible;
    else if (!out.feasible && s == status::iteration_limit) out.status = status::infeasible;
    return out;
  };

  if (successes == 0 && o.max_failed_iterations == 0) return finish(status::evaluation_failed);

  int stagnant = 0;
  for (int k = 1; k <= o.max_iterations; ++k) {
    next_particle.store(0, std::memory_order_relaxed);
    pool.run(move_job);
    const rank before = best;
    count_and_archive();
    out.iterations = k;

    const double eps = epsilon(k);
    for (auto& q : swarm) {
      if (better(q.now, q.best, eps)) {
        q.p = q.x;
        q.best = q.now;
      }
    }
    const rank g = swarm_best(eps);
    if (o.topology == neighbourhood::adaptive_random && !better(g, gbest, eps)) draw_links();  // Clerc 2012
    const bool swarm_improved = improved(g, gbest, eps);
    gbest = g;
    update_neighbourhoods(eps);

    progress(k, best.f, best.viol);

    if (successes == 0) {
      if (k >= o.max_failed_iterations) return finish(status::evaluation_failed);
      continue;
    }
    // Stagnation: neither the reported best nor the swarm's best (which may still be approaching a thin feasible
    // set while the reported best is an isolated feasible point) improved; counted once eps = tolerance (k > T_c):
    // a swarm settled inside a still-wide eps band is only waiting for the band to reach it. T_c is bounded by
    // epsilon_max_iterations, so every run ends by stagnation within a bounded number of iterations.
    stagnant = (k <= t_c || improved(best, before, tol) || swarm_improved) ? 0 : stagnant + 1;
    if (o.stagnation_iterations > 0 && stagnant >= o.stagnation_iterations) return finish(status::converged);
  }
  return finish(status::iteration_limit);
}

}  // namespace lvtraj::optimize

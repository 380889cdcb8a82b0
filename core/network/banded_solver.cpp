// Band LU of the RCM-reordered system matrix (linear_solver.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>

#include <hydronet/network/linear_solver.hpp>

namespace hydronet {

namespace {

// Neighbours of each unknown in the symmetrised pattern (no self loops), in CSR form.
struct Graph {
  std::vector<int> start, adj;
};

Graph symmetric_graph(const SparsePattern& p) {
  std::vector<int> degree(static_cast<std::size_t>(p.n) + 1, 0);
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      const int r = p.row_idx[k];
      if (r == c) continue;
      ++degree[r];
      ++degree[c];
    }
  Graph g;
  g.start.assign(static_cast<std::size_t>(p.n) + 1, 0);
  for (int i = 0; i < p.n; ++i) g.start[i + 1] = g.start[i] + degree[i];
  g.adj.resize(static_cast<std::size_t>(g.start[p.n]));
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      const int r = p.row_idx[k];
      if (r == c) continue;
      g.adj[fill[r]++] = c;
      g.adj[fill[c]++] = r;
    }
  // Sorted and unique: (r, c) and (c, r) both in the pattern give one edge.
  for (int i = 0; i < p.n; ++i) {
    auto b = g.adj.begin() + g.start[i], e = g.adj.begin() + g.start[i + 1];
    std::sort(b, e);
    degree[i] = static_cast<int>(std::unique(b, e) - b);
  }
  Graph out;
  out.start.assign(static_cast<std::size_t>(p.n) + 1, 0);
  for (int i = 0; i < p.n; ++i) out.start[i + 1] = out.start[i] + degree[i];
  out.adj.resize(static_cast<std::size_t>(out.start[p.n]));
  for (int i = 0; i < p.n; ++i)
    std::copy(g.adj.begin() + g.start[i], g.adj.begin() + g.start[i] + degree[i],
              out.adj.begin() + out.start[i]);
  return out;
}

int degree_of(const Graph& g, int i) { return g.start[i + 1] - g.start[i]; }

// Breadth-first levels from `root` over unvisited-in-`mark` vertices: the vertices
// in visiting order, and the last level's start in `last_level`.
void bfs_levels(const Graph& g, int root, std::vector<int>& stamp, int tag, std::vector<int>& order,
                std::size_t& last_level, int& depth) {
  order.clear();
  order.push_back(root);
  stamp[root] = tag;
  std::size_t level_begin = 0;
  depth = 0;
  last_level = 0;
  while (level_begin < order.size()) {
    const std::size_t level_end = order.size();
    last_level = level_begin;
    for (std::size_t k = level_begin; k < level_end; ++k) {
      const int v = order[k];
      for (int a = g.start[v]; a < g.start[v + 1]; ++a) {
        const int w = g.adj[a];
        if (stamp[w] != tag) {
          stamp[w] = tag;
          order.push_back(w);
        }
      }
    }
    if (order.size() > level_end) ++depth;
    level_begin = level_end;
  }
}

}  // namespace

std::vector<int> reverse_cuthill_mckee(const SparsePattern& pattern) {
  const int n = pattern.n;
  const Graph g = symmetric_graph(pattern);
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  std::vector<char> placed(static_cast<std::size_t>(n), 0);
  std::vector<int> stamp(static_cast<std::size_t>(n), -1), level;
  int tag = 0;
  for (int seed = 0; seed < n; ++seed) {
    if (placed[seed]) continue;
    // A pseudo-peripheral start (George and Liu): move to a vertex of least
    // degree in the last BFS level while that deepens the level structure.
    int root = seed;
    std::size_t last = 0;
    int depth = 0;
    bfs_levels(g, root, stamp, tag++, level, last, depth);
    for (int tries = 0; tries < 8; ++tries) {
      int best = level[last];
      for (std::size_t k = last; k < level.size(); ++k)
        if (degree_of(g, level[k]) < degree_of(g, best)) best = level[k];
      int new_depth = 0;
      std::vector<int> trial;
      std::size_t trial_last = 0;
      bfs_levels(g, best, stamp, tag++, trial, trial_last, new_depth);
      if (new_depth <= depth) break;
      root = best;
      depth = new_depth;
      level.swap(trial);
      last = trial_last;
    }
    // Cuthill-McKee from root: neighbours in increasing degree (then index).
    const std::size_t begin = order.size();
    order.push_back(root);
    placed[root] = 1;
    std::vector<int> next;
    for (std::size_t k = begin; k < order.size(); ++k) {
      const int v = order[k];
      next.clear();
      for (int a = g.start[v]; a < g.start[v + 1]; ++a)
        if (!placed[g.adj[a]]) next.push_back(g.adj[a]);
      std::sort(next.begin(), next.end(), [&](int x, int y) {
        return degree_of(g, x) != degree_of(g, y) ? degree_of(g, x) < degree_of(g, y) : x < y;
      });
      for (int w : next) {
        placed[w] = 1;
        order.push_back(w);
      }
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

Bandwidth bandwidth(const SparsePattern& p, const std::vector<int>& position) {
  Bandwidth b;
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      const int d = position[p.row_idx[k]] - position[c];
      b.lower = std::max(b.lower, d);
      b.upper = std::max(b.upper, -d);
    }
  return b;
}

// Row-major band storage of the permuted matrix: row i holds columns
// i - kl .. i + ku + kl (the extra kl for the fill of row interchanges), so a
// row swap and a row update each touch one contiguous run.
struct BandedSolver::Impl {
  int n = 0, kl = 0, ku = 0, width = 0;
  std::vector<int> order;     // order[new] = old unknown
  std::vector<int> position;  // position[old] = new
  std::vector<int> slot;      // pattern position -> index into band
  std::vector<cplx> band;     // n * width
  std::vector<double> row_scale;
  std::vector<int> pivot;
  std::vector<cplx> work;  // one right-hand side in the new order
  bool factored = false;
  const SparsePattern* pattern = nullptr;
  // A zero pivot here may be the band LU's, not the matrix's: entries that
  // differ by more than double's range underflow in the row equilibration.
  // KLU (its own scaling and pivoting) then decides, for this frequency only:
  // a fresh analysis and factorisation, so no pivot history is carried over.
  std::unique_ptr<KluSolver> rescue;
  bool rescued = false;
  bool non_finite = false;  // the matrix held inf or nan: so does every solution

  cplx& at(int i, int j) { return band[static_cast<std::size_t>(i) * width + (j - i + kl)]; }
};

BandedSolver::BandedSolver() : impl_(std::make_unique<Impl>()) {}
BandedSolver::~BandedSolver() = default;

Bandwidth BandedSolver::band() const { return {impl_->kl, impl_->ku}; }

void BandedSolver::analyze(const SparsePattern& p) {
  Impl& m = *impl_;
  m.n = p.n;
  m.pattern = &p;
  m.order = reverse_cuthill_mckee(p);
  m.position.assign(static_cast<std::size_t>(p.n), 0);
  for (int k = 0; k < p.n; ++k) m.position[m.order[k]] = k;
  const Bandwidth b = bandwidth(p, m.position);
  m.kl = b.lower;
  m.ku = b.upper;
  m.width = 2 * m.kl + m.ku + 1;
  m.slot.resize(p.row_idx.size());
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      const int i = m.position[p.row_idx[k]], j = m.position[c];
      m.slot[k] = i * m.width + (j - i + m.kl);
    }
  m.band.assign(static_cast<std::size_t>(p.n) * static_cast<std::size_t>(m.width), cplx(0.0));
  m.row_scale.assign(static_cast<std::size_t>(p.n), 1.0);
  m.pivot.assign(static_cast<std::size_t>(p.n), 0);
  m.work.assign(static_cast<std::size_t>(p.n), cplx(0.0));
  m.factored = false;
}

namespace {
// |re| + |im|: the pivot measure of LAPACK's izamax (no square root).
inline double abs1(cplx z) { return std::abs(z.real()) + std::abs(z.imag()); }
// 1/z by Smith's scaling: no overflow of re^2 + im^2, and without the
// C99 Annex G special cases of std::complex division (__divdc3), which cost
// as much as the whole elimination. z is a non-zero pivot.
inline cplx reciprocal(cplx z) {
  const double a = z.real(), b = z.imag();
  if (std::abs(a) >= std::abs(b)) {
    const double r = b / a, d = a + b * r;
    return {1.0 / d, -r / d};
  }
  const double r = a / b, d = b + a * r;
  return {r / d, -1.0 / d};
}
}  // namespace

FactorStatus BandedSolver::factor(const cplx* values) {
  Impl& m = *impl_;
  FactorStatus st;
  m.factored = false;
  m.rescued = false;
  const int n = m.n, kl = m.kl, w = m.width;
  std::fill(m.band.begin(), m.band.end(), cplx(0.0));
  for (std::size_t k = 0; k < m.slot.size(); ++k) m.band[m.slot[k]] += values[k];
  auto singular = [&](int) {
    m.rescue = std::make_unique<KluSolver>();
    m.rescue->analyze(*m.pattern);
    FactorStatus klu = m.rescue->factor(values);
    if (!klu.ok) return klu;
    m.rescued = m.factored = true;
    return st;
  };
  // Equilibrate rows (pressures and flows differ by ten orders of magnitude)
  // so that partial pivoting compares like with like. A non-finite entry
  // (parameters beyond double range) makes the solution non-finite, as KLU's
  // would be: the caller's finiteness check then names the result.
  m.non_finite = false;
  for (int i = 0; i < n; ++i) {
    cplx* row = &m.band[static_cast<std::size_t>(i) * w];
    double big = 0.0;
    for (int k = 0; k < w; ++k) big = std::max({big, std::abs(row[k].real()), std::abs(row[k].imag())});
    if (!std::isfinite(big)) {
      m.non_finite = true;
      m.factored = true;
      return st;
    }
    if (big == 0.0) return singular(i);
    const double s = 1.0 / big;
    m.row_scale[i] = s;
    for (int k = 0; k < w; ++k) row[k] *= s;
  }
  int ju = 0;  // last column any not-yet-eliminated row can reach
  for (int j = 0; j < n; ++j) {
    const int last_row = std::min(n - 1, j + kl);
    int p = j;
    double best = abs1(m.at(j, j));
    for (int i = j + 1; i <= last_row; ++i) {
      const double a = abs1(m.at(i, j));
      if (a > best) {
        best = a;
        p = i;
      }
    }
    m.pivot[j] = p;
    if (best == 0.0) return singular(j);
    ju = std::max(ju, std::min(n - 1, p + m.ku));
    if (p != j) std::swap_ranges(&m.at(j, j), &m.at(j, ju) + 1, &m.at(p, j));
    const cplx inv = reciprocal(m.at(j, j));
    m.at(j, j) = inv;  // U's diagonal is kept inverted for the solve
    for (int i = j + 1; i <= last_row; ++i) {
      cplx& lij = m.at(i, j);
      if (lij == cplx(0.0)) continue;
      lij *= inv;
      const cplx l = lij;
      const cplx* src = &m.at(j, j + 1);
      cplx* dst = &m.at(i, j + 1);
      for (int c = 0; c < ju - j; ++c) dst[c] -= l * src[c];
    }
  }
  for (int j = 0; j < n; ++j)  // 1/u_jj: not finite when the pivot underflowed
    if (!std::isfinite(m.at(j, j).real()) || !std::isfinite(m.at(j, j).imag())) return singular(j);
  m.factored = true;
  return st;
}

void BandedSolver::solve(cplx* rhs, int nrhs) {
  Impl& m = *impl_;
  const int n = m.n, kl = m.kl;
  if (n == 0) return;
  if (!m.factored) throw std::logic_error("BandedSolver::solve before a successful factor");
  if (m.rescued) {
    m.rescue->solve(rhs, nrhs);
    return;
  }
  if (m.non_finite) {
    std::fill(rhs, rhs + static_cast<std::size_t>(n) * nrhs, cplx(std::numeric_limits<double>::infinity()));
    return;
  }
  const int reach = m.ku + m.kl;  // columns right of the diagonal U can hold
  for (int r = 0; r < nrhs; ++r) {
    cplx* b = rhs + static_cast<std::size_t>(r) * n;
    cplx* y = m.work.data();
    for (int i = 0; i < n; ++i) y[i] = b[m.order[i]] * m.row_scale[i];
    for (int j = 0; j < n; ++j) {
      if (m.pivot[j] != j) std::swap(y[j], y[m.pivot[j]]);
      const cplx yj = y[j];
      if (yj == cplx(0.0)) continue;
      const int last_row = std::min(n - 1, j + kl);
      for (int i = j + 1; i <= last_row; ++i) y[i] -= m.at(i, j) * yj;
    }
    for (int i = n - 1; i >= 0; --i) {
      cplx sum = y[i];
      const int last_col = std::min(n - 1, i + reach);
      const cplx* u = &m.at(i, i);
      for (int c = 1; c <= last_col - i; ++c) sum -= u[c] * y[i + c];
      y[i] = sum * u[0];
    }
    for (int i = 0; i < n; ++i) b[m.order[i]] = y[i];
  }
}

}  // namespace hydronet

// arap/system.cpp — ARAP's step 4: each vertex's triangles, the cotangent
// stiffness matrix K of the initial mesh over the free vertices, and its
// Cholesky factorisation with every pivot checked (arap/arap.h,
// ArapInterpolation::create); the triangular solves on the factor.
//
// The factor is CHOLMOD's supernodal L·Lᵀ (SuiteSparse, through its C API:
// the failing column, L->minor, names the vertex of a pivot that is not
// positive, and the factor's own storage is solved in place). Its dense
// kernels are the system's BLAS and LAPACK (packages.txt: Debian's serial
// OpenBLAS, single-threaded). That BLAS is built without locking and is not
// safe for concurrent calls (two factorisations at once failed at random, or
// gave other bits: tests/engine/arap_keys_test.cpp
// ConcurrentFactorisationsSucceedAndAgree), so one factorisation runs at a
// time in the process (kFactorisation below); CHOLMOD 3's own OpenMP loops
// only scatter and copy (each entry written by one thread), so the factor
// does not depend on threads. The solves are written here rather than taken
// from cholmod_solve, whose multi-column path is BLAS's dtrsm/dgemm: here
// every right-hand side column goes through the same operations in the same
// order whatever the number of columns, whichever BLAS is installed, which is
// what makes ArapInterpolation::shapes() equal shape() bit for bit.
#include <cholmod.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <thread>
#include <utility>

#include "arap/arap_model.h"
#include "stages/parallel.h"

namespace morph::arap_detail {

SparseFactor::~SparseFactor() { release(); }

SparseFactor::SparseFactor(SparseFactor&& other) noexcept
    : factor_(std::exchange(other.factor_, nullptr)), position_(std::move(other.position_)) {}

SparseFactor& SparseFactor::operator=(SparseFactor&& other) noexcept {
  if (this != &other) {
    release();
    factor_ = std::exchange(other.factor_, nullptr);
    position_ = std::move(other.position_);
  }
  return *this;
}

void SparseFactor::release() {
  if (!factor_) return;
  cholmod_common c;
  cholmod_l_start(&c);
  cholmod_l_free_factor(&factor_, &c);
  cholmod_l_finish(&c);
  factor_ = nullptr;
  position_.clear();
}

namespace {

// CHOLMOD 3's OpenMP loops (scattering and copying within the numeric
// factorisation) each ask for CHOLMOD_OMP_NUM_THREADS = 4 threads, whatever
// the cores and whatever threads the caller runs. So `work` runs on a thread
// of its own whose OpenMP max-active-levels is 0: every parallel region
// started from it runs on that one thread (the value is per thread since
// OpenMP 5.0, libgomp 11; it never leaks to the caller's threads). The
// runtime is the one CHOLMOD loaded, looked up by name: there is nothing to
// bound when there is none.
template <typename Work>
void onOneThread(Work work) {
  using SetLevels = void (*)(int);
  static const SetLevels set_levels = [] {
    void* f = dlsym(RTLD_DEFAULT, "omp_set_max_active_levels");
    if (void* gomp = f ? nullptr : dlopen("libgomp.so.1", RTLD_LAZY | RTLD_NOLOAD)) {
      f = dlsym(gomp, "omp_set_max_active_levels");
      dlclose(gomp);  // still loaded: CHOLMOD needs it
    }
    return reinterpret_cast<SetLevels>(f);
  }();
  std::thread thread([&] {
    if (set_levels) set_levels(0);
    work();
  });
  thread.join();
}

// The first column of the supernodal factor `l` whose diagonal is not a
// positive finite number, or −1.
int64_t firstBadPivot(const cholmod_factor& l) {
  const auto* super = static_cast<const int64_t*>(l.super);
  const auto* pi = static_cast<const int64_t*>(l.pi);
  const auto* px = static_cast<const int64_t*>(l.px);
  const auto* x = static_cast<const double*>(l.x);
  for (size_t s = 0; s < l.nsuper; ++s) {
    const int64_t nsrow = pi[s + 1] - pi[s];
    for (int64_t j = 0; j < super[s + 1] - super[s]; ++j) {
      const double d = x[px[s] + j * nsrow + j];
      if (!(d > 0.0) || !std::isfinite(d)) return super[s] + j;
    }
  }
  return -1;
}

}  // namespace

bool SparseFactor::factorise(size_t rows, const std::vector<int64_t>& start, const std::vector<int64_t>& row,
                             const std::vector<double>& value, int64_t* bad, int* status) {
  release();
  *bad = -1;
  cholmod_common c;
  cholmod_l_start(&c);
  c.print = 0;                          // failures are reported by the caller, in one line
  c.supernodal = CHOLMOD_SUPERNODAL;    // even for small matrices: one code path
  // AMD, postordered. METIS's nested dissection needs fewer flops (2.9e10
  // against 8.4e10 at 1M vertices) but took longer itself than it saved (6.2
  // s against 1.4 s to order, 4.4 s against 6.8 s to factorise; 1.2 s against
  // 0.1 s to order 100k vertices): docs/measurements.md.
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_AMD;
  c.postorder = 1;
  cholmod_sparse a{};
  a.nrow = a.ncol = rows;
  a.nzmax = value.size();
  // CHOLMOD reads A through non-const pointers but never writes it.
  a.p = const_cast<int64_t*>(start.data());
  a.i = const_cast<int64_t*>(row.data());
  a.x = const_cast<double*>(value.data());
  a.stype = 1;  // the upper triangle
  a.itype = CHOLMOD_LONG;
  a.xtype = CHOLMOD_REAL;
  a.dtype = CHOLMOD_DOUBLE;
  a.sorted = 1;
  a.packed = 1;
  cholmod_factor* l = nullptr;
  bool ok = false;
  static std::mutex kFactorisation;  // the BLAS is not reentrant (file comment)
  const std::lock_guard<std::mutex> lock(kFactorisation);
  onOneThread([&] {
    l = cholmod_l_analyze(&a, &c);
    ok = l && cholmod_l_factorize(&a, l, &c) && c.status == CHOLMOD_OK && l->is_super;
  });
  *status = c.status;
  if (l) {
    const int64_t column = ok ? firstBadPivot(*l) : int64_t(l->minor);
    if (column >= 0 && size_t(column) < rows) {
      *bad = static_cast<const int64_t*>(l->Perm)[column];
      ok = false;
    }
  }
  if (ok) {
    const auto* perm = static_cast<const int64_t*>(l->Perm);
    position_.resize(rows);
    for (size_t k = 0; k < rows; ++k) position_[size_t(perm[k])] = uint32_t(k);
    factor_ = l;
  } else {
    cholmod_l_free_factor(&l, &c);
  }
  cholmod_l_finish(&c);
  return ok;
}

void SparseFactor::solve(double* y, size_t cols) const {
  if (!factor_) return;
  const cholmod_factor& l = *factor_;
  const auto* super = static_cast<const int64_t*>(l.super);
  const auto* pi = static_cast<const int64_t*>(l.pi);
  const auto* px = static_cast<const int64_t*>(l.px);
  const auto* ls = static_cast<const int64_t*>(l.s);
  const auto* lx = static_cast<const double*>(l.x);
  // L·z = y, supernode by supernode, column by column: z_k = y_k / L_kk, then
  // y_i −= L_ik·z_k below it.
  for (size_t s = 0; s < l.nsuper; ++s) {
    const int64_t k1 = super[s], nscol = super[s + 1] - k1, nsrow = pi[s + 1] - pi[s];
    const int64_t* rows = ls + pi[s];
    for (int64_t j = 0; j < nscol; ++j) {
      const double* column = lx + px[s] + j * nsrow;
      double* zk = y + size_t(k1 + j) * cols;
      for (size_t c = 0; c < cols; ++c) zk[c] /= column[j];
      for (int64_t i = j + 1; i < nsrow; ++i) {
        double* yi = y + size_t(rows[i]) * cols;
        for (size_t c = 0; c < cols; ++c) yi[c] -= column[i] * zk[c];
      }
    }
  }
  // Lᵀ·x = z, backwards: x_k = (z_k − Σ_i L_ik·x_i) / L_kk.
  for (size_t s = l.nsuper; s-- > 0;) {
    const int64_t k1 = super[s], nscol = super[s + 1] - k1, nsrow = pi[s + 1] - pi[s];
    const int64_t* rows = ls + pi[s];
    for (int64_t j = nscol; j-- > 0;) {
      const double* column = lx + px[s] + j * nsrow;
      double* xk = y + size_t(k1 + j) * cols;
      for (int64_t i = j + 1; i < nsrow; ++i) {
        const double* xi = y + size_t(rows[i]) * cols;
        for (size_t c = 0; c < cols; ++c) xk[c] -= column[i] * xi[c];
      }
      for (size_t c = 0; c < cols; ++c) xk[c] /= column[j];
    }
  }
}

void buildIncidence(size_t vertex_count, ArapModel* m) {
  std::vector<uint32_t>& start = m->incident_start;
  start.assign(vertex_count + 1, 0u);
  for (const Face& f : m->faces)
    for (uint32_t v : f.v) ++start[v + 1];
  for (size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  m->incident.resize(start[vertex_count]);
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  for (uint32_t fi = 0; fi < m->faces.size(); ++fi)
    for (uint32_t v : m->faces[fi].v) m->incident[next[v]++] = fi;
}

namespace {

// Column `j` (free vertex v) of K's upper triangle into `entries` (row,
// value), rows ascending: K_ij for i ≤ j, each summed over v's triangles in
// their order. Lower K_ji = a_f ∇φ_j·∇φ_i of the triangle's corners, as the
// lower triangle was assembled before (agrad of the larger row). `slot` is
// −1 for every row on entry and on return.
void stiffnessColumn(const ArapModel& m, uint32_t v, uint32_t j, std::vector<int32_t>* slot,
                     std::vector<std::pair<int64_t, double>>* entries) {
  entries->clear();
  for (uint32_t p = m.incident_start[v]; p < m.incident_start[v + 1]; ++p) {
    const Face& f = m.faces[m.incident[p]];
    const int b = f.v[0] == v ? 0 : f.v[1] == v ? 1 : 2;
    for (int a = 0; a < 3; ++a) {
      const uint32_t ra = m.row[f.v[a]];
      if (ra == ArapModel::kPinned || ra > j) continue;
      const double k = f.agrad(b).dot(f.grad[a]);
      int32_t& s = (*slot)[ra];
      if (s < 0) {
        s = int32_t(entries->size());
        entries->emplace_back(int64_t(ra), k);
      } else {
        (*entries)[size_t(s)].second += k;
      }
    }
  }
  for (const auto& e : *entries) (*slot)[size_t(e.first)] = -1;
  std::sort(entries->begin(), entries->end());
}

}  // namespace

UpperColumns assembleStiffness(const ArapModel& m, uint32_t rows) {
  UpperColumns k;
  k.start.assign(size_t(rows) + 1, 0);
  const size_t n = m.row.size();
  constexpr size_t kChunk = 4096;  // vertices
  const unsigned workers = detail::workersFor(m.threads, n, kChunk, 1);
  // Two passes over the columns: their sizes, then their entries.
  for (int pass = 0; pass < 2; ++pass) {
    detail::ChunkQueue queue(n, kChunk);
    detail::runWorkers(workers, [&](unsigned) {
      std::vector<int32_t> slot(rows, -1);
      std::vector<std::pair<int64_t, double>> entries;
      size_t begin, end;
      while (queue.take(&begin, &end)) {
        for (size_t v = begin; v < end; ++v) {
          const uint32_t j = m.row[v];
          if (j >= ArapModel::kPinned) continue;
          stiffnessColumn(m, uint32_t(v), j, &slot, &entries);
          if (pass == 0) {
            k.start[j + 1] = int64_t(entries.size());
            continue;
          }
          for (size_t e = 0; e < entries.size(); ++e) {
            k.row[size_t(k.start[j]) + e] = entries[e].first;
            k.value[size_t(k.start[j]) + e] = entries[e].second;
          }
        }
      }
    });
    if (pass == 0) {
      for (size_t j = 0; j < rows; ++j) k.start[j + 1] += k.start[j];
      k.row.resize(size_t(k.start[rows]));
      k.value.resize(size_t(k.start[rows]));
    }
  }
  return k;
}

Status factorise(const UpperColumns& k, uint32_t rows, const Thinnest& thinnest, ArapModel* m) {
  if (rows == 0) return Status::success();
  int64_t bad = -1;
  int status = CHOLMOD_OK;
  if (m->factor.factorise(rows, k.start, k.row, k.value, &bad, &status)) return Status::success();
  char why[256];
  if (bad < 0) {
    std::snprintf(why, sizeof why, "arap: CHOLMOD could not factorise the system matrix (%s, status %d)",
                  status == CHOLMOD_OUT_OF_MEMORY ? "out of memory" : "error", status);
    return Status::failure(why);
  }
  // The pivot's row, and its vertex (rows are numbered in vertex order).
  const size_t n = m->row.size();
  uint32_t vertex = 0;
  while (vertex < n && m->row[vertex] != uint32_t(bad)) ++vertex;
  std::snprintf(why, sizeof why,
                "arap: the system matrix is not positive definite in floating point (the pivot of vertex %u is "
                "not a positive number; the thinnest triangle, %zu, has an angle of sine %.3g)",
                vertex, thinnest.triangle, thinnest.sine);
  return Status::failure(why);
}

}  // namespace morph::arap_detail

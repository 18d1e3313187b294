// The skill runtime's common cycle, compiled: BoundSkill.step (sctc/runtime/step.py) for a
// cycle in which nothing rare happens, followed by the compiled control cycle (cycle.cpp),
// N cycles per call.
//
// One cycle here is, in order, what the Python runtime does: the trigger edge cleared and
// the observer's wrench written into the parameter vector, the phase's guards (a transition
// returns to Python), the auto-motion slots, the mapped target and its rows (the phase's
// CasADi `start` function), and, if any row is violated, the SQP of Projector._sqp_loop with
// proxsuite's dense QP (C++ API). A result that is free or solved, on the hard rows and
// inside the step bound becomes the new target; anything else (a QP that fails, the iteration
// cap, a hard-row violation, the step bound, a non-finite value) returns to Python at the
// exact point it was reached, and Python's runtime carries on from there with the same state.
//
// The QP objects live here, and the Python projector solves its main QP through them too
// (sctc_qp_solve): the two paths share one warm start and one build of proxsuite, and so
// agree to the last bit. The CasADi functions are the skill's, generated to C once; Python
// calls the same compiled code through casadi.external.
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include <proxsuite/proxqp/dense/dense.hpp>

namespace {

using casadi_int = long long int;
using CasadiFn = int (*)(const double** arg, double** res, casadi_int* iw, double* w, int mem);
using CasadiWork = int (*)(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw,
                           casadi_int* sz_w);
// sctc_cycle_step of cycle.cpp
using CycleStep = int (*)(void* handle, double threshold, int busy, double ramp,
                          double* force_out);
using proxsuite::nullopt;
namespace pq = proxsuite::proxqp;

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Bound {
  CasadiFn fn = nullptr;
  std::vector<const double*> arg;
  std::vector<double*> res;
  std::vector<casadi_int> iw;
  std::vector<double> w;

  bool init(void* f, void* work, double* const* in, int n_in, double* const* out, int n_out) {
    auto wk = reinterpret_cast<CasadiWork>(work);
    casadi_int sz_arg = 0, sz_res = 0, sz_iw = 0, sz_w = 0;
    if (f == nullptr || wk == nullptr || wk(&sz_arg, &sz_res, &sz_iw, &sz_w) != 0) return false;
    if (sz_arg < n_in || sz_res < n_out) return false;
    fn = reinterpret_cast<CasadiFn>(f);
    arg.assign(static_cast<size_t>(sz_arg), nullptr);
    res.assign(static_cast<size_t>(sz_res), nullptr);
    for (int i = 0; i < n_in; ++i) arg[i] = in[i];
    for (int i = 0; i < n_out; ++i) res[i] = out[i];
    iw.assign(static_cast<size_t>(sz_iw) + 1, 0);
    w.assign(static_cast<size_t>(sz_w) + 1, 0.0);
    return true;
  }

  int operator()() { return fn(arg.data(), res.data(), iw.data(), w.data(), 0); }
};

// One projector's main QP: Projector._solve's proxsuite object and its warm start.
struct Qp {
  int n = 0, m = 0;
  pq::dense::QP<double> qp;
  Eigen::MatrixXd Q;
  bool ready = false;

  Qp(int n_, int m_, const double* hdiag, int max_iter, double eps_abs)
      : n(n_), m(m_), qp(n_, 0, m_), Q(Eigen::MatrixXd::Zero(n_, n_)) {
    for (int i = 0; i < n; ++i) Q(i, i) = hdiag[i];
    auto& s = qp.settings;
    s.check_duality_gap = true;
    s.max_iter = max_iter;
    s.max_iter_in = 50;
    s.eps_abs = eps_abs;
    s.eps_rel = 0.0;
    s.eps_duality_gap_abs = eps_abs;
    s.eps_duality_gap_rel = 0.0;
    s.verbose = false;
    s.initial_guess = pq::InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
  }

  // C: m x n column-major (CasADi's layout). Returns true and x (n) if solved and finite.
  bool solve(const double* g, const double* C, const double* l, const double* u, double* x) {
    Eigen::Map<const Eigen::VectorXd> gv(g, n), lv(l, m), uv(u, m);
    Eigen::Map<const Eigen::MatrixXd> Cm(C, m, n);
    if (ready) {
      qp.update(nullopt, gv, nullopt, nullopt, Cm, lv, uv);
    } else {
      qp.init(Q, gv, nullopt, nullopt, Cm, lv, uv);
      ready = true;
    }
    qp.solve();
    const Eigen::VectorXd& r = qp.results.x;
    double xx = 0.0;
    for (int i = 0; i < n; ++i) xx += r[i] * r[i];
    if (qp.results.info.status != pq::QPSolverOutput::PROXQP_SOLVED || !std::isfinite(xx)) {
      ready = false;  // a failed solve poisons the warm start: init again next time
      return false;
    }
    for (int i = 0; i < n; ++i) x[i] = r[i];
    return true;
  }
};

struct Profile {
  double duration = 0.0;
  std::vector<double> s;
  // codegen/profiles.py Profile.at, operation for operation
  double at(double t) const {
    if (t <= 0.0) return 0.0;
    if (t >= duration) return 1.0;
    const double x = t / duration * static_cast<double>(s.size() - 1);
    const int i = static_cast<int>(x);
    const double f = x - i;
    return s[i] * (1.0 - f) + s[i + 1] * f;
  }
};

struct Phase {
  Bound start, iter, guards;
  Qp* qp = nullptr;
  int n = 0, m = 0, n_transitions = 0;
  std::vector<Profile> autos;
  double *H_im, *H_k, *H_next, *delta, *q, *cbuf, *l, *u, *vh, *va, *me, *first, *x;
};

struct Skill {
  std::vector<Phase> phases;
  double *P, *H_prev;
  int i_t, i_active, i_done, auto_base, i_edge, i_wrench;
  double dt, max_lin2, min_cos, tol, hard_tol, model_tol, step_tol;
  int max_sqp_iter;
  std::string error;
};

// shared scalars (Python-owned): their slots
enum Slot {
  kTime = 0,      // [s] BoundSkill.time
  kTPhase = 1,    // [s] BoundSkill.t_phase
  kCycle = 2,     // BoundSkill.cycle
  kViol = 3,      // the last accepted target's hard violation
  kViolMax = 4,   // the largest of those in this call
  kTrust = 5,     // the projector's trust radius when a result went back to Python
  kIters = 6,     // that result's QP count
  kStatus = 7,    // that result's status: 0 free, 1 solved, 2 max_iter
  kOnHim = 8,     // 1: that result is H_im (free), 0: H_k
  kDone = 9,      // cycles completed in this call
  kRamping = 10,  // 1 while the hand's targets ramp toward their goal
  kForce = 11,    // [N] the last cycle's estimated external force
  kSlots = 12,
};

// return codes of sctc_skill_run
enum Rc {
  kAllDone = 0,     // n cycles done
  kNotBegun = 1,    // the next cycle needs Python from its start (a non-finite wrench)
  kTransition = 2,  // begun: a guard fired (Python: BoundSkill._after_begin())
  kRelaxed = 3,     // begun, estimated: the first QP failed (Python: relaxation)
  kResult = 4,      // projected: the result needs Python (slots kIters.. describe it)
  kControl = 5,     // the runtime's part done: the safety monitor must decide (Python)
  kWarning = 6,     // the cycle completed and MuJoCo raised a warning
  kFnFailed = -3,   // a CasADi function of the skill failed to evaluate
};

void auto_slots(Skill& s, const Phase& ph, double t) {
  double* P = s.P;
  if (ph.autos.empty()) {
    P[s.i_active] = 0.0;
    P[s.i_done] = 1.0;
    return;
  }
  bool active = false;
  for (size_t k = 0; k < ph.autos.size(); ++k) {
    const Profile& pr = ph.autos[k];
    P[s.auto_base + static_cast<int>(k)] = pr.at(t + s.dt) - pr.at(t);
    active = active || t < pr.duration;
  }
  P[s.i_active] = active ? 1.0 : 0.0;
  P[s.i_done] = active ? 0.0 : 1.0;
}

double absmax6(const double* d) {
  double b = 0.0;
  for (int i = 0; i < 6; ++i) b = std::fmax(b, std::fabs(d[i]));
  return b;
}

// The runtime's part of one begun cycle. Returns -1 if it accepted a target (H_prev
// updated), else the Rc to return with.
int runtime_cycle(Skill& s, Phase& ph, double* S) {
  double* P = s.P;
  const double t = S[kTPhase];
  // ---- BoundSkill._estimate_phase
  P[s.i_t] = t;
  auto_slots(s, ph, t);
  if (ph.n_transitions > 0) {
    if (ph.guards() != 0) return kFnFailed;
    if (static_cast<int>(ph.first[0]) - 1 >= 0) return kTransition;
  }
  P[s.i_t] = t;
  auto_slots(s, ph, t);
  // ---- Projector.project
  if (ph.start() != 0) return kFnFailed;
  const double* H = nullptr;
  double viol = 0.0;
  if (ph.va[0] <= s.tol) {
    H = ph.H_im;
    viol = ph.vh[0];
    S[kIters] = 0.0;
    S[kStatus] = 0.0;
    S[kOnHim] = 1.0;
  } else {
    // ---- Projector._sqp, _sqp_loop(0, max_sqp_iter, None)
    std::memcpy(ph.H_k, ph.H_im, 16 * sizeof(double));
    double trust = kInf;
    int it = 0;
    bool solved = false;
    while (it < s.max_sqp_iter) {
      const bool ok = ph.qp->solve(ph.q, ph.cbuf, ph.l, ph.u, ph.x);
      ++it;
      if (!ok) {
        if (it == 1) return kRelaxed;
        break;
      }
      const double before = ph.vh[0];
      // Projector._take
      for (int i = 0; i < 6; ++i) ph.delta[i] = ph.x[i];
      bool damped = false;
      const double big = absmax6(ph.delta);
      if (big > trust) {
        const double f = trust / big;
        for (int i = 0; i < 6; ++i) ph.delta[i] *= f;
        damped = true;
      }
      if (ph.iter() != 0) return kFnFailed;
      // Projector._update_trust
      const double big2 = absmax6(ph.delta);
      if (ph.me[0] > 0.25 * big2 || (before > s.tol && ph.vh[0] > before)) trust = 0.5 * big2;
      std::memcpy(ph.H_k, ph.H_next, 16 * sizeof(double));
      if (ph.vh[0] <= s.tol && (ph.va[0] <= s.tol || (!damped && ph.me[0] <= s.model_tol) ||
                                absmax6(ph.delta) <= s.step_tol)) {
        solved = true;
        break;
      }
    }
    S[kTrust] = trust;
    S[kIters] = it;
    S[kStatus] = (solved || ph.vh[0] <= s.tol) ? 1.0 : 2.0;
    S[kOnHim] = 0.0;
    H = ph.H_k;
    viol = ph.vh[0];
    if (!solved && !(ph.vh[0] <= s.tol)) return kResult;  // max_iter: the fallbacks
  }
  // ---- BoundSkill.step: finite, on the hard rows, inside the step bound
  double hh = 0.0;
  for (int i = 0; i < 16; ++i) hh += H[i] * H[i];
  if (!std::isfinite(hh) || viol > s.hard_tol) return kResult;
  const double* Hp = s.H_prev;
  const double d0 = H[12] - Hp[12], d1 = H[13] - Hp[13], d2 = H[14] - Hp[14];
  const double lin2 = d0 * d0 + d1 * d1 + d2 * d2;
  double tr = 0.0;
  for (int i = 0; i < 11; ++i) tr += H[i] * Hp[i];
  const double c = 0.5 * (tr - 1.0);
  if (!(lin2 <= s.max_lin2 && c >= s.min_cos)) return kResult;
  std::memcpy(s.H_prev, H, 16 * sizeof(double));
  S[kViol] = viol;
  S[kViolMax] = std::fmax(S[kViolMax], viol);
  S[kTPhase] = t + s.dt;
  return -1;
}

}  // namespace

extern "C" {

void* sctc_qp_new(int n, int m, const double* hdiag, int max_iter, double eps_abs) {
  try {
    return new Qp(n, m, hdiag, max_iter, eps_abs);
  } catch (...) {
    return nullptr;
  }
}

void sctc_qp_free(void* qp) { delete static_cast<Qp*>(qp); }

// Projector._solve: 1 and x if solved, 0 if not (the warm start is dropped then).
int sctc_qp_solve(void* qp, const double* g, const double* C, const double* l, const double* u,
                  double* x) {
  try {
    return static_cast<Qp*>(qp)->solve(g, C, l, u, x) ? 1 : 0;
  } catch (...) {
    static_cast<Qp*>(qp)->ready = false;
    return 0;
  }
}

// ``ints``: i_t, i_active, i_done, auto_base, i_edge, i_wrench, max_sqp_iter.
// ``reals``: dt, max_lin2, min_cos, tol, hard_tol, model_tol, step_tol.
void* sctc_skill_new(double* P, double* H_prev, const int* ints, const double* reals) {
  auto* s = new Skill();
  s->P = P;
  s->H_prev = H_prev;
  s->i_t = ints[0];
  s->i_active = ints[1];
  s->i_done = ints[2];
  s->auto_base = ints[3];
  s->i_edge = ints[4];
  s->i_wrench = ints[5];
  s->max_sqp_iter = ints[6];
  s->dt = reals[0];
  s->max_lin2 = reals[1];
  s->min_cos = reals[2];
  s->tol = reals[3];
  s->hard_tol = reals[4];
  s->model_tol = reals[5];
  s->step_tol = reals[6];
  return s;
}

void sctc_skill_free(void* skill) { delete static_cast<Skill*>(skill); }

// Add a phase. ``fns``: start, start_work, iter, iter_work, guards, guards_work. ``arrays``:
// H_im, H_k, H_next, delta, q, cbuf, l, u, vh, va, me, first, fire, values, x (the Python
// projector's and guard buffers). ``profiles``: n_autos durations, then each table of
// ``n_samples``. Returns 0, or 1 if a function's signature does not fit.
int sctc_skill_add_phase(void* skill, void* const* fns, double* const* arrays, void* qp, int n,
                         int m, int n_transitions, int n_autos, int n_samples,
                         const double* profiles) {
  Skill& s = *static_cast<Skill*>(skill);
  Phase ph;
  double* const* a = arrays;
  ph.H_im = a[0];
  ph.H_k = a[1];
  ph.H_next = a[2];
  ph.delta = a[3];
  ph.q = a[4];
  ph.cbuf = a[5];
  ph.l = a[6];
  ph.u = a[7];
  ph.vh = a[8];
  ph.va = a[9];
  ph.me = a[10];
  ph.first = a[11];
  ph.x = a[14];
  double* out8[8] = {ph.H_im, ph.q, ph.cbuf, ph.l, ph.u, ph.vh, ph.va, ph.me};
  double* in2[2] = {s.H_prev, s.P};
  if (!ph.start.init(fns[0], fns[1], in2, 2, out8, 8)) return 1;
  out8[0] = ph.H_next;
  double* in4[4] = {ph.H_k, ph.delta, ph.H_im, s.P};
  if (!ph.iter.init(fns[2], fns[3], in4, 4, out8, 8)) return 1;
  double* gout[3] = {a[11], a[12], a[13]};
  if (!ph.guards.init(fns[4], fns[5], in2, 2, gout, 3)) return 1;
  ph.qp = static_cast<Qp*>(qp);
  ph.n = n;
  ph.m = m;
  ph.n_transitions = n_transitions;
  for (int k = 0; k < n_autos; ++k) {
    Profile pr;
    pr.duration = profiles[k];
    const double* tab = profiles + n_autos + static_cast<size_t>(k) * n_samples;
    pr.s.assign(tab, tab + n_samples);
    ph.autos.push_back(pr);
  }
  s.phases.push_back(std::move(ph));
  return 0;
}

// Up to ``n`` cycles of phase ``phase``: the runtime's common cycle, then the control cycle
// (``cycle_step`` on ``cycle``, with ``threshold``, ``busy`` and ``ramp`` as
// NativeCycle.step passes them; without ``cycle_step``, the runtime alone). ``begun``: the first cycle's input and measured state are
// already in P (Python read them). ``H_tar``: the control law's target input (4x4 row-major);
// ``F``: the observer's wrench output (6); ``hand_now``/``hand_goal``: the stack's ramped
// hand targets (15). ``S``: the shared scalars (Slot). Returns an Rc, or the cycle's own
// negative code; S[kDone] says how many cycles completed.
int sctc_skill_run(void* skill, int phase, int n, int begun, void* cycle_step, void* cycle,
                   double threshold, int busy, double ramp, double* H_tar, const double* F,
                   const double* hand_now, const double* hand_goal, int n_hand, double* S) {
  Skill& s = *static_cast<Skill*>(skill);
  auto step = reinterpret_cast<CycleStep>(cycle_step);
  S[kDone] = 0.0;
  S[kViolMax] = 0.0;
  try {
    Phase& ph = s.phases.at(static_cast<size_t>(phase));
    for (int k = 0; k < n; ++k) {
      if (k > 0 || begun == 0) {
        // ---- BoundSkill.step's start: the clock, the input (held: no new edge), the wrench
        for (int i = 0; i < 6; ++i) {
          if (!std::isfinite(F[i])) return kNotBegun;
        }
        S[kCycle] += 1.0;
        S[kTime] += s.dt;
        s.P[s.i_edge] = 0.0;
        for (int i = 0; i < 6; ++i) s.P[s.i_wrench + i] = F[i];
      }
      const int r = runtime_cycle(s, ph, S);
      if (r >= 0 || r == kFnFailed) return r;
      if (step == nullptr) {  // the runtime alone (tests)
        S[kDone] += 1.0;
        continue;
      }
      // ---- the control cycle toward the new target
      const double* Hp = s.H_prev;  // column-major
      for (int row = 0; row < 4; ++row) {
        for (int col = 0; col < 4; ++col) H_tar[4 * row + col] = Hp[4 * col + row];
      }
      const bool ramping = S[kRamping] != 0.0;
      const int rc = step(cycle, threshold, busy, ramping ? ramp : 0.0, &S[kForce]);
      if (ramping) {
        bool equal = true;
        for (int i = 0; i < n_hand; ++i) equal = equal && hand_now[i] == hand_goal[i];
        S[kRamping] = equal ? 0.0 : 1.0;
      }
      if (rc == 1) return kControl;
      if (rc < 0) return rc;
      S[kDone] += 1.0;
      if (rc == 2) return kWarning;
    }
    return kAllDone;
  } catch (const std::exception& exc) {
    s.error = exc.what();
  } catch (...) {
    s.error = "unknown error";
  }
  return -2;
}

const char* sctc_skill_error(void* skill) { return static_cast<Skill*>(skill)->error.c_str(); }

}  // extern "C"

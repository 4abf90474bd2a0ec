// CVODE reference integrator (see cvode_integrator.hpp). SUNDIALS 6 API.
#include "verification/reference/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>
#include <string>

#include "common/error.hpp"

namespace fbvv::verification {

struct CvodeIntegrator::Impl {
  OdeRhs rhs;
  OdeEvent event;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix a = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  std::size_t n = 0;

  static int f(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
  }
  static int g(sunrealtype t, N_Vector y, sunrealtype* gout, void* user) {
    auto* self = static_cast<Impl*>(user);
    gout[0] = self->event(t, N_VGetArrayPointer(y));
    return 0;
  }
  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (a) SUNMatDestroy(a);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {
void check(int flag, const char* what) {
  if (flag < 0)
    throw NumericalError(std::string("CVODE: ") + what + " failed (flag " + std::to_string(flag) +
                         ")");
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(OdeRhs rhs, std::vector<double> y0, double t0,
                                 const CvodeOptions& o, OdeEvent event)
    : impl_(std::make_unique<Impl>()), y_(std::move(y0)), t_(t0) {
  auto& m = *impl_;
  m.rhs = std::move(rhs);
  m.event = std::move(event);
  m.n = y_.size();
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(static_cast<sunindextype>(m.n), m.ctx);
  for (std::size_t k = 0; k < m.n; ++k) NV_Ith_S(m.y, k) = y_[k];
  m.mem = CVodeCreate(o.stiff ? CV_BDF : CV_ADAMS, m.ctx);
  if (!m.mem) throw NumericalError("CVODE: CVodeCreate failed");
  check(CVodeInit(m.mem, Impl::f, t0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.mem, &m), "CVodeSetUserData");
  if (o.atol_per_component.empty()) {
    check(CVodeSStolerances(m.mem, o.rtol, o.atol), "CVodeSStolerances");
  } else {
    if (o.atol_per_component.size() != m.n)
      throw NumericalError("CVODE: atol_per_component needs one value per component");
    N_Vector abstol = N_VNew_Serial(static_cast<sunindextype>(m.n), m.ctx);
    for (std::size_t k = 0; k < m.n; ++k) NV_Ith_S(abstol, k) = o.atol_per_component[k];
    const int flag = CVodeSVtolerances(m.mem, o.rtol, abstol);
    N_VDestroy(abstol);
    check(flag, "CVodeSVtolerances");
  }
  check(CVodeSetMaxNumSteps(m.mem, o.max_steps), "CVodeSetMaxNumSteps");
  if (o.max_step > 0) check(CVodeSetMaxStep(m.mem, o.max_step), "CVodeSetMaxStep");
  if (o.stiff) {
    m.a = SUNDenseMatrix(m.n, m.n, m.ctx);
    m.ls = SUNLinSol_Dense(m.y, m.a, m.ctx);
    check(CVodeSetLinearSolver(m.mem, m.ls, m.a), "CVodeSetLinearSolver");
  } else {
    // Adams with a dense Newton solver: robust for the mildly stiff contact ODEs.
    m.a = SUNDenseMatrix(m.n, m.n, m.ctx);
    m.ls = SUNLinSol_Dense(m.y, m.a, m.ctx);
    check(CVodeSetLinearSolver(m.mem, m.ls, m.a), "CVodeSetLinearSolver");
  }
  if (m.event) check(CVodeRootInit(m.mem, 1, Impl::g), "CVodeRootInit");
}

CvodeIntegrator::~CvodeIntegrator() = default;

const std::vector<double>& CvodeIntegrator::advance_to(double t) {
  auto& m = *impl_;
  event_reached_ = false;
  check(CVodeSetStopTime(m.mem, t), "CVodeSetStopTime");
  sunrealtype t_ret = t_;
  const int flag = CVode(m.mem, t, m.y, &t_ret, CV_NORMAL);
  check(flag, "CVode");
  if (flag == CV_ROOT_RETURN) event_reached_ = true;
  t_ = t_ret;
  for (std::size_t k = 0; k < m.n; ++k) y_[k] = NV_Ith_S(m.y, k);
  return y_;
}

long CvodeIntegrator::steps_taken() const {
  long n = 0;
  CVodeGetNumSteps(impl_->mem, &n);
  return n;
}

}  // namespace fbvv::verification

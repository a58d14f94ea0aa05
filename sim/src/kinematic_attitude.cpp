// CVODE behind the quaternion ODE of the kinematic world.
#include "kinematic_attitude.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <stdexcept>
#include <string>

namespace tactex::sim::kinematic {
namespace {

void check(int flag, const char* call) {
  if (flag < 0) {
    throw std::runtime_error(std::string("AttitudeIntegrator: ") + call + " failed with flag " +
                             std::to_string(flag));
  }
}

// dq/dt = 1/2 (0, w) * q for q = (w, x, y, z) stored in that order.
int quaternionRate(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* field = static_cast<const AngularVelocityField*>(user_data);
  const Eigen::Vector3d omega = field->at(t);
  const sunrealtype* q = N_VGetArrayPointer(y);
  sunrealtype* dq = N_VGetArrayPointer(ydot);
  const Eigen::Vector3d v(q[1], q[2], q[3]);
  const Eigen::Vector3d dv = 0.5 * (q[0] * omega + omega.cross(v));
  dq[0] = -0.5 * omega.dot(v);
  dq[1] = dv.x();
  dq[2] = dv.y();
  dq[3] = dv.z();
  return 0;
}

}  // namespace

struct AttitudeIntegrator::Solver {
  SUNContext context = nullptr;
  N_Vector state = nullptr;
  void* memory = nullptr;
  SUNNonlinearSolver iteration = nullptr;

  ~Solver() {
    if (memory != nullptr) CVodeFree(&memory);
    if (iteration != nullptr) SUNNonlinSolFree(iteration);
    if (state != nullptr) N_VDestroy(state);
    if (context != nullptr) SUNContext_Free(&context);
  }
};

AttitudeIntegrator::AttitudeIntegrator(double relative_tolerance, double absolute_tolerance)
    : solver_(std::make_unique<Solver>()) {
  Solver& s = *solver_;
  check(SUNContext_Create(nullptr, &s.context), "SUNContext_Create");
  s.state = N_VNew_Serial(4, s.context);
  if (s.state == nullptr) throw std::runtime_error("AttitudeIntegrator: N_VNew_Serial failed");
  N_VConst(0.0, s.state);
  N_VGetArrayPointer(s.state)[0] = 1.0;
  s.memory = CVodeCreate(CV_ADAMS, s.context);
  if (s.memory == nullptr) throw std::runtime_error("AttitudeIntegrator: CVodeCreate failed");
  check(CVodeInit(s.memory, quaternionRate, 0.0, s.state), "CVodeInit");
  check(CVodeSStolerances(s.memory, relative_tolerance, absolute_tolerance), "CVodeSStolerances");
  s.iteration = SUNNonlinSol_FixedPoint(s.state, 0, s.context);
  if (s.iteration == nullptr) {
    throw std::runtime_error("AttitudeIntegrator: SUNNonlinSol_FixedPoint failed");
  }
  check(CVodeSetNonlinearSolver(s.memory, s.iteration), "CVodeSetNonlinearSolver");
  check(CVodeSetMaxNumSteps(s.memory, 100000), "CVodeSetMaxNumSteps");
}

AttitudeIntegrator::~AttitudeIntegrator() = default;

Eigen::Quaterniond AttitudeIntegrator::advance(const Eigen::Quaterniond& start, double duration,
                                               const AngularVelocityField& field) {
  if (!(duration > 0.0)) return start.normalized();
  Solver& s = *solver_;
  sunrealtype* q = N_VGetArrayPointer(s.state);
  q[0] = start.w();
  q[1] = start.x();
  q[2] = start.y();
  q[3] = start.z();
  check(CVodeReInit(s.memory, 0.0, s.state), "CVodeReInit");
  check(CVodeSetUserData(s.memory, const_cast<AngularVelocityField*>(&field)), "CVodeSetUserData");
  check(CVodeSetStopTime(s.memory, duration), "CVodeSetStopTime");
  sunrealtype reached = 0.0;
  check(CVode(s.memory, duration, s.state, &reached, CV_NORMAL), "CVode");
  long steps = 0;
  check(CVodeGetNumSteps(s.memory, &steps), "CVodeGetNumSteps");
  total_steps_ += steps;
  // The exact flow keeps |q| = 1; the integrator drifts slightly, so project back.
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

}  // namespace tactex::sim::kinematic

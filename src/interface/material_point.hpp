// The material-point contract of every interface model (docs/design.md, after MFront/MGIS).
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace aspi::interface {

/// Result of one constitutive integration; the caller cuts the step on anything below +1.
enum class IntegrationStatus : int {
  failed = -1,     ///< no converged state: the caller must cut the step
  unreliable = 0,  ///< converged but outside the accuracy the model vouches for
  reliable = 1,
};

/// Which tangent the caller wants from integrate().
enum class TangentRequest { none, consistent };

/// The internal state variables of a point, held inline (a point state is copied several times
/// per integration: no allocation, one contiguous block). A model has at most kCapacity of them.
class InternalVariables {
 public:
  static constexpr std::size_t kCapacity = 8;
  /// n variables, all `value`; more than kCapacity is a model's programming error.
  void assign(std::size_t n, double value) {
    if (n > kCapacity)
      throw std::length_error("an interface model has at most " + std::to_string(kCapacity) +
                              " internal variables");
    n_ = n;
    for (std::size_t i = 0; i < n; ++i) v_[i] = value;
  }
  std::size_t size() const { return n_; }
  double& operator[](std::size_t i) { return v_[i]; }
  double operator[](std::size_t i) const { return v_[i]; }
  double at(std::size_t i) const {
    if (i >= n_) throw std::out_of_range("no internal variable " + std::to_string(i));
    return v_[i];
  }
  double* begin() { return v_.data(); }
  double* end() { return v_.data() + n_; }
  const double* begin() const { return v_.data(); }
  const double* end() const { return v_.data() + n_; }

 private:
  std::array<double, kCapacity> v_{};
  std::size_t n_ = 0;
};

/// Kinematic and static variables of an interface point. Gradients are the displacement jumps,
/// forces their work-conjugate stresses.
struct PointState {
  std::array<double, 2> gradients{};  ///< [u slip (m, + in the pull direction), v normal opening
                                      ///<  (m, dilation +)]
  std::array<double, 2> forces{};     ///< [tau shear stress (Pa, + resisting + slip), sigma_n net
                                      ///<  normal contact stress (Pa, compression +)]
  InternalVariables internal;         ///< internal state variables, named by ModelInfo
};

/// Conditions set from outside the model for the whole step.
struct ExternalState {
  double suction = 0.0;  ///< matric suction s = u_a - u_w (Pa, >= 0)
};

/// Everything one integration reads and writes. s0 is committed and read-only; s1 carries the
/// trial gradients in and the forces and internal state out.
struct StepData {
  PointState s0;
  PointState s1;
  ExternalState external;
  TangentRequest tangent_request = TangentRequest::consistent;
  /// s1's forces and internal state hold a guess of the solution (the result of a trial from
  /// the same s0 to nearby gradients): a model may start its iterations there.
  bool warm_start = false;
  /// What the model keeps of its last integration for the next warm start (the CNS model: the
  /// slip direction, the gradients, and the derivatives of its unknowns with respect to them).
  /// Callers keep it with the point and never read it; memory_size = 0: none.
  std::array<double, 16> memory{};
  int memory_size = 0;
  /// d[tau, sigma_n]/d[u, v] at the end of the step, row-major (Pa/m).
  std::array<double, 4> tangent{};
  /// Ratio of the largest step the model would like to the one it was given (>= 1 is fine).
  double rdt = 1.0;
  std::string message;  ///< why integration failed or was unreliable (empty when reliable)
};

/// Names of the internal state variables, so drivers and output find them by name.
struct ModelInfo {
  std::string name;
  std::vector<std::string> internal_names;
  std::vector<std::string> internal_units;
  int index_of(const std::string& variable) const;  ///< -1 if the model has no such variable
};

/// A soil-pipe interface constitutive law in the cohesive-zone form. It never knows whether it
/// sits in a direct-shear box, a pull-out section or a pipeline: the caller imposes the normal
/// boundary condition (CNL, CNS, or structural equilibrium) through v.
class InterfaceModel {
 public:
  virtual ~InterfaceModel() = default;
  virtual const ModelInfo& info() const = 0;
  /// The state of a fresh point at rest under net normal stress sigma_n0 (Pa, compression +).
  virtual PointState initial_state(double sigma_n0, const ExternalState& external) const = 0;
  /// Integrates one step from s0 to the trial gradients of s1. Never throws.
  virtual IntegrationStatus integrate(StepData& data) const = 0;
};

}  // namespace aspi::interface

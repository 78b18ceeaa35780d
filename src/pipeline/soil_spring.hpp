// Soil springs per station (axial, lateral, vertical) with committed and trial states.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "interface/material_point.hpp"
#include "interface/pipe_section.hpp"

namespace aspi::pipeline {

/// A soil reaction per unit length of pipe as a function of the relative displacement
/// z = u_pipe - u_ground (m). It resists: the force on the pipe is -resistance(). trial() works
/// from the committed state; update() commits after global convergence; revert() rolls back.
class SoilSpring {
 public:
  virtual ~SoilSpring() = default;
  /// Evaluates the resistance and its tangent at z (m). Returns false (with why) if the law
  /// cannot be integrated there; the caller then cuts the load step. Never throws.
  virtual bool trial(double z, std::string& why) = 0;
  virtual void update() = 0;
  virtual void revert() = 0;
  virtual double resistance() const = 0;  ///< r (N/m), same sign as z
  virtual double tangent() const = 0;     ///< dr/dz (N/m^2) at the trial state
  /// Appends the committed state to `out` (checkpoints); restore_state() reads the same values
  /// back, advancing `in`, and leaves the spring as if it had just been committed there.
  virtual void save_state(std::vector<double>& out) const = 0;
  virtual void restore_state(const double*& in) = 0;
};

/// Linear spring r = k z.
class LinearSpring final : public SoilSpring {
 public:
  explicit LinearSpring(double k);  ///< @param k stiffness per length (N/m^2), >= 0
  bool trial(double z, std::string& why) override;
  void update() override {}
  void revert() override {}
  double resistance() const override { return r_; }
  double tangent() const override { return k_; }
  void save_state(std::vector<double>&) const override {}  // stateless
  void restore_state(const double*&) override {}

 private:
  double k_;
  double r_ = 0.0;
};

/// Elastic-perfectly-plastic (bilinear) spring with unloading memory: r = k (z - z_p), limited to
/// [-r_neg, r_pos]. With r_pos != r_neg it is the ALA vertical spring (uplift Q_u above, bearing
/// Q_d below); a small yield displacement makes it the rigid-plastic friction of docs/theory.md
/// section 7.
class BilinearSpring final : public SoilSpring {
 public:
  /// @param r_pos capacity for z > 0 (N/m), > 0; @param z_pos its yield displacement (m), > 0
  /// @param r_neg capacity for z < 0 (N/m), > 0 (yield at -r_neg/k)
  BilinearSpring(double r_pos, double z_pos, double r_neg);
  bool trial(double z, std::string& why) override;
  void update() override { z_p_ = z_p_trial_; }
  void revert() override { z_p_trial_ = z_p_; }
  double resistance() const override { return r_; }
  double tangent() const override { return k_t_; }
  double plastic_displacement() const { return z_p_; }  ///< committed z_p (m)
  void save_state(std::vector<double>& out) const override { out.push_back(z_p_); }
  void restore_state(const double*& in) override { z_p_ = z_p_trial_ = *in++; }

 private:
  double k_, r_pos_, r_neg_;
  double z_p_ = 0.0, z_p_trial_ = 0.0;
  double r_ = 0.0, k_t_ = 0.0;
};

/// The interface model's hybrid pipe section (interface/pipe_section.hpp) as the axial law: the
/// resistance is the section's pi D <tau> at slip z and the tangent its consistent dT/du (the
/// interface points' consistent tangents through the section's equilibrium).
class PipeSectionSpring final : public SoilSpring {
 public:
  /// @param model shared by all stations
  PipeSectionSpring(std::shared_ptr<const interface::InterfaceModel> model,
                    const interface::PipeSectionSetup& setup);
  bool trial(double z, std::string& why) override;
  void update() override { section_.update(); }
  void revert() override { section_.revert(); }
  double resistance() const override { return r_; }
  double tangent() const override { return k_t_; }
  const interface::PipeSection& section() const { return section_; }
  void save_state(std::vector<double>& out) const override { section_.save(out); }
  void restore_state(const double*& in) override { section_.restore(in); }

 private:
  std::shared_ptr<const interface::InterfaceModel> model_;
  interface::PipeSection section_;
  double r_ = 0.0, k_t_ = 0.0;
};

}  // namespace aspi::pipeline

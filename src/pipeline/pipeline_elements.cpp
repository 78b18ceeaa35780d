// Pipeline analysis, the pipe elements: geometry from the alignment, element loop for residual
// and Jacobian, fibre-state commit, element results and element checkpoint state.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "pipeline/pipeline_analysis.hpp"

namespace aspi::pipeline {

namespace {

PetscScalar& dof(NodeDofs& n, int c) { return reinterpret_cast<PetscScalar*>(&n)[c]; }
PetscScalar dof(const NodeDofs& n, int c) { return reinterpret_cast<const PetscScalar*>(&n)[c]; }

}  // namespace

bool PipelineAnalysis::is_fixed(PetscInt node, int c) const {
  return (node == 0 && setup_.fixed_start[c]) || (node == setup_.elements && setup_.fixed_end[c]);
}

void PipelineAnalysis::setup_elements() {
  const PetscInt n_nodes = setup_.elements + 1;
  node_position_.resize(n_nodes);
  for (PetscInt i = 0; i < n_nodes; ++i) {
    const std::array<double, 3> p = setup_.alignment.position(i * h_);
    node_position_[i] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  // Node frames: the tangent is the mean direction of the adjacent chords (the bisector at a
  // mitre vertex), so springs act along and across the pipe there.
  node_frame_.resize(n_nodes);
  for (PetscInt i = 0; i < n_nodes; ++i) {
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    if (i > 0) t += (node_position_[i] - node_position_[i - 1]).normalized();
    if (i + 1 < n_nodes) t += (node_position_[i + 1] - node_position_[i]).normalized();
    if (!(t.norm() > 1e-12))
      throw std::invalid_argument("the alignment turns back on itself at node " +
                                  std::to_string(i));
    node_frame_[i] = local_frame(t);
  }
  e_begin_ = std::max<PetscInt>(xs_ - 1, 0);
  e_end_ = std::min<PetscInt>(xs_ + xm_, n_nodes - 1);
  elements_.clear();
  elements_.reserve(static_cast<std::size_t>(e_end_ - e_begin_));
  corotational_.clear();
  for (PetscInt e = e_begin_; e < e_end_; ++e) {
    elements_.emplace_back(node_position_[e], node_position_[e + 1]);
    if (setup_.geometry == PipelineSetup::Geometry::corotational)
      corotational_.emplace_back(node_position_[e], node_position_[e + 1]);
  }
  section_ = FibreSection(setup_.pipe, setup_.steel, setup_.fibres);
  const std::size_t n_states = elements_.size() * PipeBeamElement::kPoints * section_.fibres();
  fibres_committed_.assign(n_states, FibreState{});
  fibres_trial_.assign(n_states, FibreState{});
  // The elastic linear element is linear in (u, eps0): tabulate K and g once.
  constant_stiffness_ =
      setup_.steel.elastic() && setup_.geometry == PipelineSetup::Geometry::linear;
  K_table_.clear();
  g_table_.clear();
  K_index_.assign(elements_.size(), 0);
  if (!constant_stiffness_) return;
  BeamContext ctx;
  ctx.pipe = &setup_.pipe;
  ctx.section = &section_;
  FibreState none;
  const Vector12 zero = Vector12::Zero();
  for (std::size_t k = 0; k < elements_.size(); ++k) {
    const PipeBeamElement& el = elements_[k];
    if (k > 0 && el.length() == elements_[k - 1].length() &&
        el.frame() == elements_[k - 1].frame()) {
      K_index_[k] = K_index_[k - 1];
      continue;
    }
    Matrix12 K;
    Vector12 g;
    ctx.eps0 = 1.0;
    el.compute(ctx, zero, &none, &none, g, &K);
    K_table_.push_back(K);
    g_table_.push_back(g);
    K_index_[k] = static_cast<int>(K_table_.size()) - 1;
  }
}

PetscErrorCode PipelineAnalysis::assemble_elements(const NodeDofs* xa, NodeDofs* fa, Mat P) {
  PetscFunctionBeginUser;
  BeamContext ctx;
  ctx.pipe = &setup_.pipe;
  ctx.section = &section_;
  ctx.nonlinear = setup_.geometry == PipelineSetup::Geometry::nonlinear;
  ctx.eps0 = eps0_;
  ctx.sigma_h = sigma_h_;
  const int n_state = PipeBeamElement::kPoints * section_.fibres();
  Vector12 ue, fe;
  Matrix12 Ke;
  PetscInt rows[2], cols[2];    // block rows (owned nodes) and columns of the element
  PetscScalar values[12 * 12];  // its rows of those nodes, row-major
  for (PetscInt e = e_begin_; e < e_end_; ++e) {
    const std::size_t k = static_cast<std::size_t>(e - e_begin_);
    for (int c = 0; c < kDofsPerNode; ++c) {
      ue[c] = dof(xa[e], c);
      ue[6 + c] = dof(xa[e + 1], c);
    }
    if (constant_stiffness_) {
      const Matrix12& K = K_table_[K_index_[k]];
      if (fa) fe.noalias() = K * ue + eps0_ * g_table_[K_index_[k]];
      if (P) Ke = K;
    } else if (!corotational_.empty()) {
      // assemble() has refused iterates with a nodal rotation beyond the element's range.
      const bool ok =
          corotational_[k].compute(ctx, ue, fibres_committed_.data() + k * n_state,
                                   fibres_trial_.data() + k * n_state, fe, P ? &Ke : nullptr);
      PetscCheck(ok, PETSC_COMM_SELF, PETSC_ERR_PLIB,
                 "element %" PetscInt_FMT " has a nodal rotation beyond its range", e);
    } else {
      elements_[k].compute(ctx, ue, fibres_committed_.data() + k * n_state,
                           fibres_trial_.data() + k * n_state, fe, P ? &Ke : nullptr);
    }
    if (fa)
      for (int a = 0; a < 2; ++a) {
        const PetscInt node = e + a;
        if (node < xs_ || node >= xs_ + xm_) continue;
        for (int c = 0; c < kDofsPerNode; ++c)
          if (!is_fixed(node, c))
            dof(fa[node], c) += fe[6 * a + c];
          else  // the support takes what the element leaves at a held dof
            reaction_[6 * (node == setup_.elements) + c] += fe[6 * a + c];
      }
    if (P) {
      // Node blocks of the owned end nodes; a held dof's row stays zero here (its identity
      // comes with the springs).
      int n_rows = 0;
      for (int a = 0; a < 2; ++a) {
        const PetscInt node = e + a;
        cols[a] = node;
        if (node < xs_ || node >= xs_ + xm_) continue;
        for (int c = 0; c < kDofsPerNode; ++c) {
          const int r = 6 * a + c;
          PetscScalar* row = values + (6 * n_rows + c) * 12;
          if (is_fixed(node, c))
            std::fill(row, row + 12, 0.0);
          else
            for (int j = 0; j < 12; ++j) row[j] = Ke(r, j);
        }
        rows[n_rows++] = node;
      }
      if (n_rows > 0) PetscCall(MatSetValuesBlocked(P, n_rows, rows, 2, cols, values, ADD_VALUES));
    }
  }  // for elements
  PetscFunctionReturn(0);
}

void PipelineAnalysis::commit_elements() { fibres_committed_ = fibres_trial_; }

bool PipelineAnalysis::rotations_in_range(const NodeDofs* xa, std::string& why) const {
  if (corotational_.empty()) return true;
  for (PetscInt i = xs_; i < xs_ + xm_; ++i) {
    const Eigen::Vector3d psi(xa[i].rx, xa[i].ry, xa[i].rz);
    if (!CorotationalBeamElement::in_range(psi)) {
      why = "node " + std::to_string(i) + ": rotation " + std::to_string(psi.norm()) +
            " rad beyond the corotational element's " +
            std::to_string(CorotationalBeamElement::kMaxNodalRotation) + " rad";
      return false;
    }
  }
  return true;
}

void PipelineAnalysis::element_results() {
  if (!E_)
    petsc_check(VecCreateMPI(comm_, kElementResults * xm_, PETSC_DETERMINE, &E_), "VecCreate");
  BeamContext ctx;
  ctx.pipe = &setup_.pipe;
  ctx.section = &section_;
  ctx.nonlinear = setup_.geometry == PipelineSetup::Geometry::nonlinear;
  ctx.eps0 = eps0_;
  ctx.sigma_h = sigma_h_;
  Vec xl;
  const NodeDofs* xa;
  petsc_check(DMGetLocalVector(da_, &xl), "DMGetLocalVector");
  petsc_check(DMGlobalToLocalBegin(da_, X_, INSERT_VALUES, xl), "DMGlobalToLocal");
  petsc_check(DMGlobalToLocalEnd(da_, X_, INSERT_VALUES, xl), "DMGlobalToLocal");
  petsc_check(DMDAVecGetArrayRead(da_, xl, &xa), "DMDAVecGetArrayRead");
  PetscScalar* ea;
  petsc_check(VecGetArray(E_, &ea), "VecGetArray");
  std::fill(ea, ea + kElementResults * xm_, 0.0);
  const int nf = section_.fibres();
  const int n_state = PipeBeamElement::kPoints * nf;
  std::vector<FibreState> scratch(static_cast<std::size_t>(std::max(nf, 1)));
  Vector12 ue;
  for (PetscInt e = std::max(e_begin_, xs_); e < e_end_; ++e) {
    const std::size_t k = static_cast<std::size_t>(e - e_begin_);
    for (int c = 0; c < kDofsPerNode; ++c) {
      ue[c] = dof(xa[e], c);
      ue[6 + c] = dof(xa[e + 1], c);
    }
    ElementResult out;
    const FibreState* c = fibres_committed_.data() + k * n_state;
    auto result = [&](int point) {
      return corotational_.empty() ? elements_[k].result(ctx, ue, c, scratch.data(), point)
                                   : corotational_[k].result(ctx, ue, c, scratch.data(), point);
    };
    for (int a = 0; a < 2; ++a) {
      // The committed states are those of X_ after commit; re-evaluating from them (one more
      // step of zero increment) returns the same stresses.
      const BeamPointResult r = result(2 * a);
      out.end[a] = {r.N, r.eps_axial, r.kappa_v, r.kappa_w, r.sigma_vm};
    }
    const BeamPointResult mid = result(1);
    out.N_mid = mid.N;
    out.eps_mid = mid.eps_axial;
    out.local_rotation = corotational_.empty() ? 0.0 : corotational_[k].local_rotation(ue);
    std::memcpy(ea + kElementResults * (e - xs_), &out, sizeof(ElementResult));
  }
  petsc_check(VecRestoreArray(E_, &ea), "VecRestoreArray");
  petsc_check(DMDAVecRestoreArrayRead(da_, xl, &xa), "DMDAVecRestoreArrayRead");
  petsc_check(DMRestoreLocalVector(da_, &xl), "DMRestoreLocalVector");
}

int PipelineAnalysis::element_state_size() const {
  return 6 * PipeBeamElement::kPoints * section_.fibres();
}

void PipelineAnalysis::save_element(PetscInt e, std::vector<double>& out) const {
  if (e < e_begin_ || e >= e_end_) throw std::out_of_range("element not held on this rank");
  const int n_state = PipeBeamElement::kPoints * section_.fibres();
  save_fibres(fibres_committed_.data() + (e - e_begin_) * n_state, n_state, out);
}

void PipelineAnalysis::restore_element(PetscInt e, const double*& in) {
  if (e < e_begin_ || e >= e_end_) throw std::out_of_range("element not held on this rank");
  const int n_state = PipeBeamElement::kPoints * section_.fibres();
  restore_fibres(fibres_committed_.data() + (e - e_begin_) * n_state, n_state, in);
  std::copy_n(fibres_committed_.data() + (e - e_begin_) * n_state, n_state,
              fibres_trial_.data() + (e - e_begin_) * n_state);
}

}  // namespace aspi::pipeline

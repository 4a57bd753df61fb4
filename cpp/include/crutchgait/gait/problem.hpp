// The crutch-gait optimal control problem: from a validated configuration to an ocp::Problem (one phase,
// one full gait cycle), its mesh, scaling and initial guess. docs/gait.md states the formulation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "crutchgait/biomech/mtg.hpp"
#include "crutchgait/gait/config.hpp"
#include "crutchgait/gait/contact_set.hpp"
#include "crutchgait/gait/schedule.hpp"
#include "crutchgait/multibody/model.hpp"
#include "crutchgait/ocp/guess.hpp"
#include "crutchgait/ocp/problem.hpp"
#include "crutchgait/transcription/mesh.hpp"
#include "crutchgait/transcription/transcription.hpp"

namespace crutchgait::gait {

/// Where each group of variables sits in the state and control vectors (-1: absent).
struct VariableLayout {
  int nq = 0;
  int q = 0, qd = 0, qdd_state = -1, tau_state = -1, grf_state = -1;      ///< states
  int qdd_control = -1, jerk = -1, tau_rate = -1, tau_control = -1;       ///< controls
  int activation_positive = -1, activation_negative = -1, grf_rate = -1;  ///< controls
  /// contact.grf = "controls": horizontal GRF per contact as controls (x for every contact, then z unless
  /// planar); the vertical one is the `<contact>_fy` state in both formulations.
  int grf_x = -1, grf_z = -1;
  /// Residual actuators of the root coordinates (controls, tied to the root's inverse dynamics by equality
  /// constraints, so that their penalty is convex in its own variables).
  int residual = -1;
  int states = 0, controls = 0;
};

struct GaitProblem {
  GaitConfig config;
  std::shared_ptr<const multibody::Model> model;
  ContactSet contacts;
  ContactSchedule schedule;
  VariableLayout layout;
  std::vector<int> actuated;          ///< coordinate indices with actuators (all but the pelvis)
  std::vector<int> root;              ///< pelvis coordinates (residual actuators only)
  std::vector<biomech::MtgPair> mtg;  ///< one per actuated coordinate (mtg actuation)
  double body_weight = 0.0;           ///< N
  double system_weight = 0.0;         ///< N, body plus crutches
  double duration = 0.0;              ///< s, stride / speed
  double torque_scale = 0.0;          ///< N m, normalizes the effort term
  bool sagittal = false;              ///< isSagittal(model): 2D, both crutches in one plane

  ocp::Problem ocp;
  transcription::Mesh mesh;
  transcription::ScalingOptions scaling;
  ocp::Guess guess;
};

/// Builds the model, the contact set and the optimal control problem of a configuration. `base_dir` resolves
/// relative file names of the configuration (model file, guess file). Throws std::invalid_argument naming
/// the key for configurations that cannot be built (e.g. an unknown MTG set).
std::unique_ptr<GaitProblem> buildGaitProblem(const GaitConfig& config, const std::string& base_dir = ".");

/// The model of a configuration (subject, custom subject or model file, in the configured dimension).
multibody::ModelSpec modelSpecFor(const GaitConfig& config, const std::string& base_dir = ".");

/// Mesh breaks at the schedule's window edges, `intervals` in total, distributed by segment length.
transcription::Mesh scheduleMesh(const ContactSchedule& schedule, int intervals, int degree);

}  // namespace crutchgait::gait

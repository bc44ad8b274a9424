// The four-lane MTU stage (muscles/mtu_batch.hpp) against the scalar functions it mirrors
// (mtu.hpp, activation.hpp), which mtu_test.cpp checks against the reference equations.
//
// Tolerance: each lane performs the scalar code's operations in the same order, so the only
// differences are the compiler's choice to fuse a multiply and an add (FMA) in one code path
// and not in the other: one rounding (2^-53 relative) of an intermediate. The force balance
// propagates such a rounding through the quadratic; its cancellation-free root keeps the
// relative error of dl_CE and F_MTU within a small multiple of the largest term's rounding,
// i.e. of order 1e-15 relative to F_max or the result itself, whichever is larger (forces),
// and to l_CEopt * B_rel0 + |dl_MTU| or |dl_CE| (velocities, m/s).
// kTolerance = 1e-12 leaves a factor of ~1000 for that multiple; a wrong operation or a
// wrongly selected branch changes results at the 1e-3 level or more.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "allmin/model/data.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/muscles/activation.hpp"
#include "allmin/muscles/mtu.hpp"
#include "allmin/muscles/muscle_forces.hpp"
#include "muscles/mtu_batch.hpp"

namespace allmin {
namespace {

constexpr double kTolerance = 1e-12;

const Model& bundled() {
  static const Model model = load_model(bundled_model_path());
  return model;
}

struct LaneInputs {
  double F_isom[kMtuLanes], l_CE[kMtuLanes], l_MTU[kMtuLanes], dl_MTU[kMtuLanes], a[kMtuLanes];
};

// Random states of MTUs first..first+3 spanning every branch: CE on both limbs of the
// force-length curve, PEE slack and stretched, tendon slack, nonlinear and linear, fast
// shortening and lengthening (eccentric), activity from basal to full (and negative).
LaneInputs random_inputs(const Model& model, int first, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LaneInputs in;
  for (int i = 0; i < kMtuLanes; ++i) {
    const MtuConstants& c = model.muscle_constants[first + i];
    in.l_CE[i] = c.l_CEopt * (0.4 + 1.3 * unit(rng));
    in.l_MTU[i] = in.l_CE[i] + c.l_SEE0 * (0.97 + 0.1 * unit(rng));
    in.dl_MTU[i] = 6 * (unit(rng) - 0.5) * (unit(rng) < 0.2 ? 10 : 1);
    // a < 0 is outside the physical range, but the functions accept it and it makes the
    // discriminant negative at times: no physical state did in 2e6 random samples, and the
    // no-real-root lanes are compared too.
    const double draw = unit(rng);
    in.a[i] = draw < 0.1 ? model.activation.a0 : draw < 0.3 ? -unit(rng) : unit(rng);
    in.F_isom[i] = isometric_force(c, in.l_CE[i]);
  }
  return in;
}

void expect_close(double batched, double scalar, double scale, const char* what, int muscle) {
  EXPECT_LE(std::abs(batched - scalar), kTolerance * scale)
      << what << " of MTU " << muscle << ": batched " << batched << ", scalar " << scalar;
}

TEST(MtuBatch, BundledConstantsAreUniform) {
  // The standard parameter set gives every MTU the same exponents, so the stage is batched.
  EXPECT_TRUE(bundled().muscle_constants.uniform);
  EXPECT_EQ(bundled().muscle_constants.size(), bundled().nmuscle());
  EXPECT_EQ(bundled().muscle_constants.pow_SEE.size(), bundled().muscle_constants.R_SE.size());
}

TEST(MtuBatch, DifferentExponentsFallBackToScalar) {
  MtuConstantArrays constants;
  for (int m = 0; m < 3; ++m) {
    MuscleParameters p = bundled().muscle_params[m];
    if (m == 1) p.nu_PEE = 3.0;
    constants.push_back(mtu_constants(p));
    EXPECT_EQ(constants.uniform, m == 0);
  }
}

// The store gives back what was put in, field by field.
TEST(MtuBatch, GatheredConstantsEqualTheDerivedOnes) {
  const Model& model = bundled();
  for (int m = 0; m < model.nmuscle(); ++m) {
    const MtuConstants stored = model.muscle_constants[m];
    const MtuConstants derived = mtu_constants(model.muscle_params[m]);
#define ALLMIN_X(name) EXPECT_EQ(stored.name, derived.name) << #name << " of MTU " << m;
    ALLMIN_MTU_CONSTANTS(ALLMIN_X)
    ALLMIN_MTU_POWER_LAWS(ALLMIN_X)
#undef ALLMIN_X
  }
}

TEST(MtuBatch, FourMtusMatchTheScalarEvaluation) {
  const Model& model = bundled();
  const MtuConstantArrays& arrays = model.muscle_constants;
  std::mt19937 rng(2014);
  int branches[3] = {0, 0, 0};
  for (int sample = 0; sample < 4000; ++sample) {
    const int first = kMtuLanes * (sample % (model.nmuscle() / kMtuLanes));
    const LaneInputs in = random_inputs(model, first, rng);
    MtuForces batched[kMtuLanes];
    evaluate_four_mtus(arrays, first, in.F_isom, in.l_CE, in.l_MTU, in.dl_MTU, in.a, batched);
    for (int i = 0; i < kMtuLanes; ++i) {
      const int m = first + i;
      const MtuConstants& c = model.muscle_constants[m];
      const MtuForces s = evaluate_mtu_given_isometric(c, in.F_isom[i], in.l_CE[i], in.l_MTU[i],
                                                       in.dl_MTU[i], in.a[i]);
      ASSERT_EQ(batched[i].branch, s.branch) << "MTU " << m << ", sample " << sample;
      ++branches[static_cast<int>(s.branch)];
      const double velocity_scale =
          c.l_CEopt * c.B_rel0 + std::abs(in.dl_MTU[i]) + std::abs(s.dl_CE);
      expect_close(batched[i].dl_CE, s.dl_CE, velocity_scale, "dl_CE", m);
      expect_close(batched[i].F_MTU, s.F_MTU, c.F_max + std::abs(s.F_MTU), "F_MTU", m);
      expect_close(batched[i].F_CE, s.F_CE, c.F_max + std::abs(s.F_CE), "F_CE", m);
      expect_close(batched[i].F_SDE, s.F_SDE, c.F_max + std::abs(s.F_SDE), "F_SDE", m);
      expect_close(batched[i].F_SEE, s.F_SEE, c.F_max + std::abs(s.F_SEE), "F_SEE", m);
      expect_close(batched[i].F_PEE, s.F_PEE, c.F_max + std::abs(s.F_PEE), "F_PEE", m);
      EXPECT_EQ(batched[i].F_isom, s.F_isom);
    }
  }
  // Every branch was exercised, so each select was compared on both sides.
  EXPECT_GT(branches[static_cast<int>(MtuBranch::concentric)], 1000);
  EXPECT_GT(branches[static_cast<int>(MtuBranch::eccentric)], 1000);
  EXPECT_GT(branches[static_cast<int>(MtuBranch::no_real_root)], 50);
}

TEST(MtuBatch, IsometricExponentsMatchTheScalarOnes) {
  const Model& model = bundled();
  std::mt19937 rng(7);
  for (int sample = 0; sample < 1000; ++sample) {
    const int first = kMtuLanes * (sample % (model.nmuscle() / kMtuLanes));
    const LaneInputs in = random_inputs(model, first, rng);
    double exponent[kMtuLanes];
    isometric_exponents_four(model.muscle_constants, first, in.l_CE, exponent);
    for (int i = 0; i < kMtuLanes; ++i) {
      const double s = isometric_exponent(model.muscle_constants[first + i], in.l_CE[i]);
      EXPECT_LE(std::abs(exponent[i] - s), kTolerance * (1 + std::abs(s)));
    }
  }
}

// Both calcium-sensitivity models; Hatze's with lanes at and beyond k (infinite rho).
TEST(MtuBatch, ActivitiesMatchTheScalarOnes) {
  const Model& model = bundled();
  std::mt19937 rng(1977);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const RhoModel rho_model : {RhoModel::rockenfeller_guenther_2018, RhoModel::hatze_1977}) {
    ActivationParameters p = model.activation;
    p.rho_model = rho_model;
    if (rho_model == RhoModel::hatze_1977) p.k = 2.9;
    int saturated = 0;
    for (int sample = 0; sample < 1000; ++sample) {
      const int first = kMtuLanes * (sample % (model.nmuscle() / kMtuLanes));
      double gamma[kMtuLanes], l_CE[kMtuLanes], a[kMtuLanes];
      for (int i = 0; i < kMtuLanes; ++i) {
        gamma[i] = unit(rng) < 0.05 ? 0.0 : unit(rng);
        l_CE[i] = model.muscle_constants[first + i].l_CEopt * 3.5 * unit(rng);
      }
      activities_four(p, model.muscle_constants, first, gamma, l_CE, a);
      for (int i = 0; i < kMtuLanes; ++i) {
        const double relative = l_CE[i] * model.muscle_constants[first + i].inv_l_CEopt;
        if (rho_model == RhoModel::hatze_1977 && relative >= p.k) ++saturated;
        EXPECT_LE(std::abs(a[i] - activity_relative(p, gamma[i], relative)), kTolerance)
            << "gamma " << gamma[i] << ", l_CE / l_CEopt " << relative;
      }
    }
    if (rho_model == RhoModel::hatze_1977) {
      EXPECT_GT(saturated, 100);
    }
  }
}

// The stage as the right-hand side calls it: muscle_forces on Data, four lanes at a time, gives
// each muscle what the scalar functions give it (checks the offsets and the write-back).
TEST(MtuBatch, MuscleForcesStageMatchesTheScalarFunctions) {
  const Model& model = bundled();
  Data data(model);
  std::mt19937 rng(36);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int sample = 0; sample < 50; ++sample) {
    for (int m = 0; m < model.nmuscle(); ++m) {
      const MtuConstants& c = model.muscle_constants[m];
      data.muscle_lce[m] = c.l_CEopt * (0.5 + unit(rng));
      data.muscle_length[m] = data.muscle_lce[m] + c.l_SEE0 * (0.98 + 0.08 * unit(rng));
      data.muscle_velocity[m] = 2 * (unit(rng) - 0.5);
      data.muscle_gamma[m] = unit(rng);
    }
    muscle_forces(model, data);
    for (int m = 0; m < model.nmuscle(); ++m) {
      const MtuConstants& c = model.muscle_constants[m];
      const double a = activity_relative(model.activation, data.muscle_gamma[m],
                                         data.muscle_lce[m] * c.inv_l_CEopt);
      const MtuForces s =
          evaluate_mtu(c, data.muscle_lce[m], data.muscle_length[m], data.muscle_velocity[m], a);
      // F_isom comes from the batched exp (libmvec, within 4 ulp of std::exp).
      EXPECT_LE(std::abs(data.muscle_activity[m] - a), kTolerance) << "MTU " << m;
      EXPECT_LE(std::abs(data.muscle_force[m] - s.F_MTU), kTolerance * c.F_max) << "MTU " << m;
      EXPECT_LE(std::abs(data.muscle_dlce[m] - s.dl_CE),
                kTolerance * (c.l_CEopt * c.B_rel0 + std::abs(s.dl_CE)))
          << "MTU " << m;
      EXPECT_EQ(data.muscle_mtu[m].branch, s.branch) << "MTU " << m;
    }
  }
}

}  // namespace
}  // namespace allmin

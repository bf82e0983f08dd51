// The dynamics are templated so that Ceres can differentiate a predicted final angle with respect
// to mu and xi: check the Jet derivatives against central finite differences, for the closed form
// (horizontal plane) and the numeric integrator (with gravity).
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

using namespace baxter_pivoting;
using Jet = ceres::Jet<double, 2>;

namespace {
double finalAngle(double mu, double xi, double g_p, double omega0, double d, bool closed_form) {
  PivotModel<double> m;
  m.friction = FrictionParameters<double>::make(mu, xi);
  m.gravity = {g_p, 0.0};
  IntegrationOptions o;
  o.use_closed_form = closed_form;
  return simulate(m, 0.1, omega0, d, o).final_angle;
}

void expectJetMatchesFiniteDifferences(double g_p, bool closed_form) {
  const double mu = 0.00568, xi = 11.976;
  for (double d : {0.0171, 0.0179, 0.0187}) {
    for (double omega0 : {3.0, 9.0, 15.0}) {
      PivotModel<Jet> m;
      m.friction = FrictionParameters<Jet>::make(Jet(mu, 0), Jet(xi, 1));
      m.gravity = {g_p, 0.0};
      IntegrationOptions o;
      o.use_closed_form = closed_form;
      const Jet theta = simulate(m, Jet(0.1), Jet(omega0), d, o).final_angle;
      EXPECT_NEAR(theta.a, finalAngle(mu, xi, g_p, omega0, d, closed_form), 1e-12);
      const double h_mu = mu * 1e-5, h_xi = xi * 1e-5;
      const double d_mu = (finalAngle(mu + h_mu, xi, g_p, omega0, d, closed_form) -
                           finalAngle(mu - h_mu, xi, g_p, omega0, d, closed_form)) / (2 * h_mu);
      const double d_xi = (finalAngle(mu, xi + h_xi, g_p, omega0, d, closed_form) -
                           finalAngle(mu, xi - h_xi, g_p, omega0, d, closed_form)) / (2 * h_xi);
      EXPECT_NEAR(theta.v[0], d_mu, 1e-4 * std::abs(d_mu) + 1e-6) << "d=" << d << " w=" << omega0;
      EXPECT_NEAR(theta.v[1], d_xi, 1e-4 * std::abs(d_xi) + 1e-6) << "d=" << d << " w=" << omega0;
      // More friction of either kind always shortens the rotation.
      EXPECT_LT(theta.v[0], 0.0);
      EXPECT_LT(theta.v[1], 0.0);
    }
  }
}
}  // namespace

TEST(PivotDynamicsJet, ClosedFormDerivatives) { expectJetMatchesFiniteDifferences(0.0, true); }
TEST(PivotDynamicsJet, NumericDerivativesHorizontal) { expectJetMatchesFiniteDifferences(0.0, false); }
TEST(PivotDynamicsJet, NumericDerivativesWithGravity) { expectJetMatchesFiniteDifferences(-1.7, false); }

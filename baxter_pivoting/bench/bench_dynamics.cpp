// ns per simulated pivot over the paper's grid: 36 start angles x 380 actions (15 rad/s step 0.2
// x 5 finger distances), closed form (horizontal) and numeric with gravity (g_p = -1.7).
#include <chrono>
#include <cstdio>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"

using namespace baxter_pivoting;

namespace {
volatile double sink = 0.0;

double nsPerPivot(const PivotModel<double>& m, const IntegrationOptions& o, int repeats) {
  const double ds[] = {0.0171, 0.0175, 0.0179, 0.0183, 0.0187};
  long count = 0;
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    double acc = 0.0;
    count = 0;
    for (int s = 0; s < 36; ++s)
      for (int v = 1; v <= 76; ++v)
        for (double d : ds) {
          acc += simulate(m, 0.05 * s, 0.2 * v, d, o).final_angle;
          ++count;
        }
    sink = acc;
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, ns / count);
  }
  return best;
}
}  // namespace

int main() {
  PivotModel<double> horizontal;
  horizontal.friction = FrictionParameters<double>::make(0.00568, 11.976);
  PivotModel<double> tilted = horizontal;
  tilted.gravity = {-1.7, 0.0};
  IntegrationOptions closed, numeric, coarse;
  numeric.use_closed_form = false;
  coarse.use_closed_form = false;
  coarse.relative_step = 0.2;
  coarse.max_step = 0.01;
  const double cf = nsPerPivot(horizontal, closed, 20);
  const double num_h = nsPerPivot(horizontal, numeric, 3);
  const double num_g = nsPerPivot(tilted, numeric, 3);
  const double coarse_g = nsPerPivot(tilted, coarse, 5);
  // Accuracy of the coarse step against the default one, over the same grid, with gravity.
  double worst = 0.0;
  for (int v = 1; v <= 75; ++v)
    for (double d : {0.0171, 0.0179, 0.0187})
      worst = std::max(worst, std::abs(simulate(tilted, 0.0, 0.2 * v, d, numeric).final_angle -
                                       simulate(tilted, 0.0, 0.2 * v, d, coarse).final_angle));
  std::printf("## Pivot dynamics: time per simulated pivot\n\n");
  std::printf("Paper grid, 36 start angles x 380 actions = 13680 pivots, single thread, best of several runs.\n\n");
  std::printf("| model | ns per pivot | whole grid (ms) |\n|---|---:|---:|\n");
  std::printf("| closed form, horizontal | %.0f | %.2f |\n", cf, cf * 13680 * 1e-6);
  std::printf("| numeric RK4 (default step), horizontal | %.0f | %.2f |\n", num_h, num_h * 13680 * 1e-6);
  std::printf("| numeric RK4 (default step), g_p = -1.7 | %.0f | %.2f |\n", num_g, num_g * 13680 * 1e-6);
  std::printf("| numeric RK4 (relative_step 0.2, max_step 10 ms), g_p = -1.7 | %.0f | %.2f |\n", coarse_g, coarse_g * 13680 * 1e-6);
  std::printf("\nCoarse vs default step, g_p = -1.7: largest final-angle difference %.2e rad.\n", worst);
  return 0;
}

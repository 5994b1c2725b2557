// Every malformed input throws std::invalid_argument whose message names the argument and value.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "indices/ejection.hpp"
#include "indices/energy_loss.hpp"
#include "indices/orifice_area.hpp"
#include "indices/pressure_gradient.hpp"
#include "indices/section_quantities.hpp"
#include "indices/severity.hpp"
#include "indices/units.hpp"

namespace indices {
namespace {

// Runs `call`, expects std::invalid_argument, and that its message contains every fragment.
void expect_invalid(const std::function<void()>& call, std::initializer_list<std::string> fragments) {
  try {
    call();
    ADD_FAILURE() << "no exception; expected one mentioning " << *fragments.begin();
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << "message: " << message << "\nmissing: " << fragment;
    }
  }
}

TEST(IndicesBadInput, Profiles) {
  expect_invalid([] { flow_rate(SectionProfile{}); }, {"profile.y.size() = 0", "at least 2"});
  expect_invalid([] { flow_rate(SectionProfile{{0.0, 1.0}, {1.0}, {0.0, 0.0}}); }, {"profile.ux.size() = 1", "profile.y.size() = 2"});
  expect_invalid([] { jet_area(SectionProfile{{0.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}}); },
                 {"profile.y[2] = 1", "strictly increasing"});
  expect_invalid([] { mean_pressure(SectionProfile{{0.0, 1.0}, {1.0, 1.0}, {0.0, 0.0}, ChannelExtent::half}); },
                 {"profile.extent", "to_full_channel"});
  expect_invalid([] { to_full_channel(SectionProfile{{0.5, 1.0}, {1.0, 1.0}, {0.0, 0.0}, ChannelExtent::half}); },
                 {"half_profile.y[0] = 0.5", "axis"});
}

TEST(IndicesBadInput, Waveforms) {
  expect_invalid([] { find_ejection(Waveform{}); }, {"flow_rate.t.size() = 0"});
  expect_invalid([] { find_ejection(Waveform{{0.0, 1.0}, {1.0, 2.0, 3.0}}); }, {"flow_rate.values.size() = 3"});
  expect_invalid([] { difference(Waveform{{0.0, 1.0}, {1.0, 2.0}}, Waveform{{0.0, 2.0}, {1.0, 2.0}}); }, {"b.t[1] = 2"});
  expect_invalid([] { last_cycle(Waveform{{0.0, 1.0}, {1.0, 2.0}}, -1.0); }, {"period = -1"});
  expect_invalid([] { ejection_mean(Waveform{{0.0, 1.0}, {1.0, 2.0}}, Ejection{}); }, {"no ejection"});
  expect_invalid([] { ejection_integral(Waveform{{0.0, 1.0}, {1.0, 2.0}}, Ejection{{{0.5, 1.5}}}); }, {"interval.end = 1.5"});
}

TEST(IndicesBadInput, AreasAndGradients) {
  expect_invalid([] { energy_loss_coefficient(2.0, 2.0); }, {"effective_orifice_area = 2", "aortic_area"});
  expect_invalid([] { energy_loss_coefficient(2.5, 2.0); }, {"effective_orifice_area = 2.5"});
  expect_invalid([] { energy_loss_coefficient(0.0, 2.0); }, {"effective_orifice_area = 0", "positive"});
  expect_invalid([] { orifice_ratio(1.0, -2.0); }, {"aortic_area = -2"});
  expect_invalid([] { energy_loss(1.0, 100.0, 1.5); }, {"orifice_ratio = 1.5"});
  expect_invalid([] { energy_loss(0.0, 100.0, 0.5); }, {"rho = 0"});
  expect_invalid([] { continuity_area(0.0, 1.0, 1.0); }, {"ventricle_area = 0"});
  expect_invalid([] { continuity_area(1.0, 1.0, -1.0); }, {"vena_contracta_vti = -1"});
  expect_invalid([] { gorlin_area_cm2(100.0, 0.0); }, {"mean_gradient_mmHg = 0"});
  expect_invalid([] { gorlin_area_cm2(-5.0, 10.0); }, {"mean_flow_rate_mL_per_s = -5"});
  expect_invalid([] { units::ideal_gorlin_constant(-1.0); }, {"rho = -1"});
  expect_invalid([] { classify_area(-1.0, 2.0); }, {"eoa_cm2 = -1"});
  expect_invalid([] { classify_gradient(30.0, -2.0); }, {"peak_jet_velocity_m_per_s = -2"});
}

}  // namespace
}  // namespace indices

// The built-in PAMDP agents and the task families mlps_hps adds to mlps_sim's registry.
// Registration is explicit (not static initialisers) so that linking never drops an entry;
// test_registries.cpp sweeps every agent.
#include "mlps_hps/agent.h"
#include "mlps_hps/doors_course.h"
#include "mlps_hps/hps_agent.h"
#include "mlps_hps/hyar_agent.h"
#include "mlps_hps/pdqn_agent.h"

namespace mlps_hps {

AgentRegistry& agentRegistry() {
  static AgentRegistry* r = [] {
    auto* reg = new AgentRegistry("PAMDP algorithm");
    reg->add("hps", &HpsAgent::create);
    reg->add("pdqn", &PdqnAgent::create);
    reg->add("hyar", &HyarAgent::create);
    return reg;
  }();
  return *r;
}

void registerHpsFamilies() {
  auto& reg = mlps_sim::taskFamilyRegistry();
  if (!reg.contains("doors")) reg.add("doors", &DoorsFamily::create);
}

}  // namespace mlps_hps

#include "match/scenario.h"

namespace sb::match {

void SetTestController(Scenario* s, ControllerKind controller) {
  (s->test_team == TeamColor::kYellow ? s->options.yellow_controller : s->options.blue_controller) =
      controller;
  for (auto& r : s->options.initial.robots) {
    if (r.id.team == s->test_team && r.controller) r.controller = controller;
  }
}

}  // namespace sb::match

// inhand: the task design for in-hand manipulation (appendix II-B): as extrinsic_dexterity, with the Level-1
// reward 0.4 travel + 0.4 path size + 0.2 contact changes.
#include "../common/logistic_task.h"

namespace {
class Inhand : public dexplan::tasks::LogisticTask {
 public:
  Inhand() : LogisticTask({0.4, 0.4, 0.2, 0.0}) {}
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(inhand, dexplan::Task, Inhand, "1.0.0")

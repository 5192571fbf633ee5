// extrinsic_dexterity: the task design for manipulation with environment contacts (appendix II-A): Level-1
// reward 0.4 travel + 0.3 path size + 0.4 contact changes (normalised), Level-2 reward on contact changes and,
// when enabled, the grasp centroid.
#include "../common/logistic_task.h"

namespace {
class ExtrinsicDexterity : public dexplan::tasks::LogisticTask {
 public:
  ExtrinsicDexterity() : LogisticTask({0.4, 0.3, 0.4, 0.0}) {}
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(extrinsic_dexterity, dexplan::Task, ExtrinsicDexterity, "1.0.0")

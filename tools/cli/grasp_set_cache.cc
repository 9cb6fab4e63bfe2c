#include "tools/cli/grasp_set_cache.h"

#include "planner/trial/trial.h"

namespace switchopt {

std::string GraspSetCache::Key(const std::string& scene, const TrialOptions& o) {
  return scene + "|" + GraspSetKey(o);
}

std::shared_ptr<const GraspSet> GraspSetCache::Get(const std::string& scene, const TrialWorlds& worlds,
                                                   const TrialOptions& options) {
  std::shared_ptr<Entry> entry;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<Entry>& slot = entries_[Key(scene, options)];
    if (!slot) slot = std::make_shared<Entry>();
    entry = slot;
  }
  std::call_once(entry->once, [&] {
    try {
      entry->set = std::make_shared<const GraspSet>(TrialGraspSet(worlds.Get(ArmsOf(options.arm).front()), options));
    } catch (...) {
      entry->failure = std::current_exception();
    }
  });
  if (entry->failure) std::rethrow_exception(entry->failure);
  return entry->set;
}

}  // namespace switchopt

#include "photic/scene/history.h"

#include "photic/scene/scene_io.h"

namespace photic {

// Scenes are compared through their JSON text: the file format is the
// definition of "the same drawing", and Scene has no operator==.
namespace {
std::string key(const Scene& s) { return toJson(s); }
}  // namespace

SceneHistory::SceneHistory(Scene initial)
    : current_(std::move(initial)), currentJson_(key(current_)), savedJson_(currentJson_) {}

bool SceneHistory::apply(const std::string& name, const Scene& next, const std::string& mergeKey) {
  std::string nextKey = key(next);
  if (nextKey == currentJson_) return false;
  steps_.resize(position_);  // a new edit drops what could have been redone
  const bool merge = mergeable_ && !mergeKey.empty() && !steps_.empty() && steps_.back().mergeKey == mergeKey;
  if (merge) {
    steps_.back().after = next;
    steps_.back().afterJson = nextKey;
  } else {
    steps_.push_back({name, mergeKey, current_, next, currentJson_, nextKey});
    if (steps_.size() > limit_) steps_.erase(steps_.begin(), steps_.begin() + (steps_.size() - limit_));
  }
  position_ = steps_.size();
  current_ = next;
  currentJson_ = std::move(nextKey);
  mergeable_ = true;
  return true;
}

std::string SceneHistory::undoName() const { return canUndo() ? steps_[position_ - 1].name : std::string(); }
std::string SceneHistory::redoName() const { return canRedo() ? steps_[position_].name : std::string(); }

bool SceneHistory::undo() {
  if (!canUndo()) return false;
  const Step& step = steps_[--position_];
  current_ = step.before;
  currentJson_ = step.beforeJson;
  mergeable_ = false;
  return true;
}

bool SceneHistory::redo() {
  if (!canRedo()) return false;
  const Step& step = steps_[position_++];
  current_ = step.after;
  currentJson_ = step.afterJson;
  mergeable_ = false;
  return true;
}

void SceneHistory::reset(const Scene& scene) {
  current_ = scene;
  currentJson_ = key(current_);
  steps_.clear();
  position_ = 0;
  mergeable_ = false;
  savedJson_ = currentJson_;
}

void SceneHistory::markSaved() {
  savedJson_ = currentJson_;
  mergeable_ = false;  // the step after a save starts afresh
}

bool SceneHistory::dirty() const { return currentJson_ != savedJson_; }

void SceneHistory::setLimit(std::size_t steps) {
  limit_ = steps == 0 ? 1 : steps;
  if (steps_.size() > limit_) {
    const std::size_t drop = steps_.size() - limit_;
    steps_.erase(steps_.begin(), steps_.begin() + drop);
    position_ = position_ > drop ? position_ - drop : 0;
  }
}

}  // namespace photic

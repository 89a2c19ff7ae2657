#include "photic/scene/history.h"

namespace photic {

// Scenes are compared with Scene's defaulted operator==: every field that
// can change the drawing is a member, so "equal" is "the same drawing" (and
// dirty(), asked every frame by a GUI, never serialises).
SceneHistory::SceneHistory(Scene initial) : current_(std::move(initial)), saved_(current_) {}

bool SceneHistory::apply(const std::string& name, const Scene& next, const std::string& mergeKey) {
  if (next == current_) return false;
  steps_.resize(position_);  // a new edit drops what could have been redone
  const bool merge = mergeable_ && !mergeKey.empty() && !steps_.empty() && steps_.back().mergeKey == mergeKey;
  if (merge) {
    steps_.back().after = next;
  } else {
    steps_.push_back({name, mergeKey, current_, next});
    if (steps_.size() > limit_) steps_.erase(steps_.begin(), steps_.begin() + (steps_.size() - limit_));
  }
  position_ = steps_.size();
  current_ = next;
  mergeable_ = true;
  return true;
}

std::string SceneHistory::undoName() const { return canUndo() ? steps_[position_ - 1].name : std::string(); }
std::string SceneHistory::redoName() const { return canRedo() ? steps_[position_].name : std::string(); }

bool SceneHistory::undo() {
  if (!canUndo()) return false;
  const Step& step = steps_[--position_];
  current_ = step.before;
  mergeable_ = false;
  return true;
}

bool SceneHistory::redo() {
  if (!canRedo()) return false;
  const Step& step = steps_[position_++];
  current_ = step.after;
  mergeable_ = false;
  return true;
}

void SceneHistory::reset(const Scene& scene) {
  current_ = scene;
  steps_.clear();
  position_ = 0;
  mergeable_ = false;
  saved_ = current_;
}

void SceneHistory::markSaved() {
  saved_ = current_;
  mergeable_ = false;  // the step after a save starts afresh
}

bool SceneHistory::dirty() const { return !(current_ == saved_); }

void SceneHistory::setLimit(std::size_t steps) {
  limit_ = steps == 0 ? 1 : steps;
  if (steps_.size() > limit_) {
    const std::size_t drop = steps_.size() - limit_;
    steps_.erase(steps_.begin(), steps_.begin() + drop);
    position_ = position_ > drop ? position_ - drop : 0;
  }
}

}  // namespace photic

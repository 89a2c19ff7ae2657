// Undo and redo of scene edits (Dear ImGui model: the UI is a function of the
// Scene; every change goes through here as one named command). A Scene is a
// plain value, so a command stores the scene before and after: applying,
// undoing and redoing are exact, whatever the edit touched.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "photic/scene/Scene.h"

namespace photic {

class SceneHistory {
 public:
  explicit SceneHistory(Scene initial = {});

  const Scene& current() const { return current_; }

  // Makes `next` the current scene as one undoable command called `name`.
  // A command whose `mergeKey` is non-empty and equal to the previous
  // command's (and that previous command is the newest, not undone) replaces
  // its "after" instead of adding a step: a slider dragged through a hundred
  // values is one undo step. A `next` equal to the current scene (Scene's
  // operator==) records nothing. Clears the redo list. Returns whether a step was recorded
  // or merged.
  bool apply(const std::string& name, const Scene& next, const std::string& mergeKey = {});

  bool canUndo() const { return position_ > 0; }
  bool canRedo() const { return position_ < steps_.size(); }
  // The name of the command undo() / redo() would take back / do again ("" if none).
  std::string undoName() const;
  std::string redoName() const;
  bool undo();
  bool redo();

  // Starts over from `scene` with no history (a new mesh or scene file opened).
  void reset(const Scene& scene);

  // Unsaved changes: true after any apply/undo/redo that leaves the current
  // scene different from the one last marked saved.
  void markSaved();
  bool dirty() const;

  std::size_t size() const { return steps_.size(); }
  // At most this many steps are kept; the oldest go first (default 500).
  void setLimit(std::size_t steps);

 private:
  struct Step {
    std::string name, mergeKey;
    Scene before, after;
  };
  Scene current_;
  std::vector<Step> steps_;
  std::size_t position_ = 0;  // steps_[0, position_) are done
  std::size_t limit_ = 500;
  Scene saved_;  // the scene last marked saved, for dirty()
  bool mergeable_ = false;  // the newest step may take a merge
};

}  // namespace photic

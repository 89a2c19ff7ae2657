// Undo and redo of scene edits (scene/history.h).
#include <gtest/gtest.h>

#include "photic/scene/history.h"
#include "photic/scene/scene_io.h"

using namespace photic;

namespace {
Scene withWidth(int w) {
  Scene s;
  s.mesh.path = "m.obj";
  s.output.width = w;
  return s;
}
}  // namespace

TEST(SceneHistory, UndoAndRedoRestoreExactScenes) {
  SceneHistory h(withWidth(100));
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.dirty());
  EXPECT_TRUE(h.apply("width 200", withWidth(200)));
  EXPECT_TRUE(h.apply("width 300", withWidth(300)));
  EXPECT_TRUE(h.dirty());
  EXPECT_EQ(h.undoName(), "width 300");
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.current().output.width, 200);
  EXPECT_EQ(h.redoName(), "width 300");
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.current().output.width, 100);
  EXPECT_FALSE(h.dirty());  // back at the saved state
  EXPECT_FALSE(h.undo());
  ASSERT_TRUE(h.redo());
  ASSERT_TRUE(h.redo());
  EXPECT_EQ(toJson(h.current()), toJson(withWidth(300)));
  EXPECT_FALSE(h.redo());
}

TEST(SceneHistory, ANewEditDropsTheRedoListAndNoOpsRecordNothing) {
  SceneHistory h(withWidth(100));
  h.apply("a", withWidth(200));
  h.undo();
  EXPECT_TRUE(h.canRedo());
  h.apply("b", withWidth(400));
  EXPECT_FALSE(h.canRedo());
  EXPECT_FALSE(h.apply("same", withWidth(400)));
  EXPECT_EQ(h.size(), 1u);
}

TEST(SceneHistory, MergedDragIsOneStep) {
  SceneHistory h(withWidth(100));
  for (int w = 101; w <= 150; ++w) h.apply("drag", withWidth(w), "slider:width");
  EXPECT_EQ(h.size(), 1u);
  h.undo();
  EXPECT_EQ(h.current().output.width, 100);
  h.redo();
  EXPECT_EQ(h.current().output.width, 150);
  // After an undo/redo the next drag starts a new step.
  h.apply("drag", withWidth(160), "slider:width");
  EXPECT_EQ(h.size(), 2u);
  // A different key never merges.
  h.apply("other", withWidth(170), "slider:height");
  EXPECT_EQ(h.size(), 3u);
}

TEST(SceneHistory, SavedMarkAndResetAndLimit) {
  SceneHistory h(withWidth(100));
  h.apply("a", withWidth(200));
  h.markSaved();
  EXPECT_FALSE(h.dirty());
  h.undo();
  EXPECT_TRUE(h.dirty());
  h.reset(withWidth(7));
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.canRedo());
  EXPECT_FALSE(h.dirty());
  h.setLimit(3);
  for (int w = 10; w < 20; ++w) h.apply("w", withWidth(w));
  EXPECT_EQ(h.size(), 3u);
  while (h.undo()) {
  }
  EXPECT_EQ(h.current().output.width, 16);  // the oldest steps were dropped
}

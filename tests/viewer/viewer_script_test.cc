// The viewer's script: every item the keys have, in order, and each bad item refused by name.
#include "viewer/viewer_script.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace smart {
namespace {

using ::testing::HasSubstr;

TEST(ViewerScript, ParsesEveryItemInOrder) {
  const auto items = parseViewerScript(
      " step 12; reset;overlays; prefer; refuse; camera; step; screenshot out/a.png; answer y; "
      "quit;");
  ASSERT_EQ(items.size(), 10u);
  EXPECT_EQ(items[0].action, ViewerAction::Step);
  EXPECT_EQ(items[0].repeat, 12);
  EXPECT_EQ(items[1].action, ViewerAction::Reset);
  EXPECT_EQ(items[2].action, ViewerAction::ToggleOverlays);
  EXPECT_EQ(items[3].action, ViewerAction::Prefer);
  EXPECT_EQ(items[4].action, ViewerAction::Refuse);
  EXPECT_EQ(items[5].action, ViewerAction::ResetCamera);
  EXPECT_EQ(items[6].repeat, 1);
  EXPECT_EQ(items[7].action, ViewerAction::Screenshot);
  EXPECT_EQ(items[7].screenshot, "out/a.png");
  EXPECT_EQ(items[8].action, ViewerAction::Answer);
  EXPECT_EQ(items[8].answer, "y");
  EXPECT_EQ(items[9].action, ViewerAction::Quit);
  EXPECT_TRUE(parseViewerScript("").empty());
}

TEST(ViewerScript, RefusesBadItemsNamingThem) {
  const auto error = [](const std::string& text) {
    try {
      parseViewerScript(text);
    } catch (const SmartError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("step 0"), HasSubstr("item 'step 0': N must be a positive whole number"));
  EXPECT_THAT(error("step 3x"), HasSubstr("N must be a positive whole number"));
  EXPECT_THAT(error("screenshot"), HasSubstr("screenshot needs a FILE"));
  EXPECT_THAT(error("reset now"), HasSubstr("'reset' takes no argument"));
  EXPECT_THAT(error("step 1 2"), HasSubstr("too many words"));
  EXPECT_THAT(error("quit; fly"), HasSubstr("item ' fly': unknown item"));
  EXPECT_THAT(error("answer"), HasSubstr("answer needs a TEXT"));
}

}  // namespace
}  // namespace smart

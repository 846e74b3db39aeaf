// BoardViewCollector: a live pair is kept only with the board in both images, half a second after
// the last kept pair, and moved by more than 5 % of the width from every kept view.
#include "calibration/view_collector.h"

#include <gtest/gtest.h>

namespace smart {
namespace {

using Verdict = BoardViewCollector::Verdict;

std::vector<cv::Point2f> boardAt(float x, float y) {
  std::vector<cv::Point2f> corners;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 9; ++c) corners.emplace_back(x + 10 * (c - 4), y + 10 * (r - 2.5f));
  return corners;
}

TEST(BoardViewCollector, KeepsMovedBoardsSeenByBothAfterAPause) {
  ViewCollectorOptions options;
  options.views = 3;
  BoardViewCollector collector(cv::Size(640, 480), options);
  EXPECT_EQ(collector.offer(0.0, boardAt(200, 200), std::nullopt), Verdict::kNoBoard);
  EXPECT_EQ(collector.offer(0.1, boardAt(200, 200), boardAt(180, 200)), Verdict::kKept);
  EXPECT_FALSE(collector.wantsPairAt(0.5));
  EXPECT_EQ(collector.offer(0.5, boardAt(400, 200), boardAt(380, 200)), Verdict::kTooSoon);
  // 5 % of 640 is 32 px: 30 px is not far enough, 40 px is.
  EXPECT_EQ(collector.offer(0.7, boardAt(230, 200), boardAt(210, 200)), Verdict::kNotMoved);
  EXPECT_EQ(collector.offer(0.8, boardAt(200, 240), boardAt(180, 240)), Verdict::kKept);
  // Far from the last kept view but where the first one was.
  EXPECT_EQ(collector.offer(1.5, boardAt(210, 205), boardAt(190, 205)), Verdict::kNotMoved);
  EXPECT_FALSE(collector.done());
  EXPECT_EQ(collector.offer(1.6, boardAt(500, 400), boardAt(480, 400)), Verdict::kKept);
  EXPECT_TRUE(collector.done());
  EXPECT_FALSE(collector.wantsPairAt(10));
  const BoardViews& views = collector.views();
  ASSERT_EQ(views.left.size(), 3u);
  EXPECT_EQ(views.right[2][0], boardAt(480, 400)[0]);
  EXPECT_EQ(views.image_size, cv::Size(640, 480));
  EXPECT_EQ(views.names.size(), 3u);
}

}  // namespace
}  // namespace smart

// The front and the advice read off it, on points made by hand.
#include <gtest/gtest.h>

#include "tradeoff/measure.h"
#include "tradeoff/pareto.h"

namespace shadecheck::tradeoff {
namespace {

Point point(double ms, double max_error, int divisions, std::string study = "S") {
  Point p;
  p.config.study = std::move(study);
  p.config.divisions = divisions;
  p.measured = true;
  p.timing.median_ms = ms;
  p.error.max_abs = max_error;
  p.error.p99_abs = max_error / 10.0;
  p.error.mean_abs = max_error / 100.0;
  return p;
}

std::vector<std::size_t> all(const std::vector<Point>& points) {
  std::vector<std::size_t> v(points.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
  return v;
}

const std::vector<Point> kPoints = {point(1.0, 0.1, 4), point(3.0, 0.05, 8), point(2.0, 0.003, 16),
                                    point(4.0, 0.001, 32), point(8.0, 0.001, 64)};

TEST(ParetoFront, KeepsWhatNothingBeatsOnTimeAndError) {
  const auto front = pareto_front(kPoints, all(kPoints), ErrorMetric::Max);
  EXPECT_EQ(front, (std::vector<std::size_t>{
                       0, 2, 3}));  // 8 divisions is slower and worse than 16; 64 ties 32 on error
}

TEST(ParetoFront, LeavesOutWhatWasNotMeasured) {
  auto points = kPoints;
  points[0].measured = false;
  EXPECT_EQ(pareto_front(points, all(points), ErrorMetric::Max).front(), 2u);
}

TEST(ParetoFront, IsMarkedPerPicture) {
  auto points = kPoints;
  points.push_back(point(100.0, 0.0001, 128, "Other"));  // another study: on its own front
  mark_fronts(points);
  EXPECT_TRUE(points[0].on_front);
  EXPECT_FALSE(points[1].on_front);
  EXPECT_TRUE(points[5].on_front);
}

TEST(ErrorTarget, ReadsStepsAndAbsoluteValues) {
  std::string why;
  EXPECT_DOUBLE_EQ(parse_error_target("1", why)->absolute, kOneStep);
  EXPECT_DOUBLE_EQ(parse_error_target("0.5", why)->absolute, 0.5 * kOneStep);
  EXPECT_DOUBLE_EQ(parse_error_target("2steps", why)->absolute, 2 * kOneStep);
  EXPECT_DOUBLE_EQ(parse_error_target("1step", why)->absolute, kOneStep);
  EXPECT_DOUBLE_EQ(parse_error_target("0.002abs", why)->absolute, 0.002);
  EXPECT_DOUBLE_EQ(parse_error_target("0", why)->absolute, 0.0);
  for (const char* bad : {"", "abs", "one", "-1", "1e999", "nan", "0.002 abs", "1ulp"}) {
    why.clear();
    EXPECT_FALSE(parse_error_target(bad, why).has_value()) << bad;
    EXPECT_FALSE(why.empty()) << bad;
  }
}

TEST(Advise, PicksTheCheapestPointWithinTheTarget) {
  std::string why;
  const auto one_step = *parse_error_target("1", why);  // 0.0039
  const auto advice = advise(kPoints, all(kPoints), one_step, ErrorMetric::Max);
  ASSERT_TRUE(advice.chosen.has_value());
  EXPECT_EQ(*advice.chosen, 2u);  // 2 ms at 0.003; the 1 ms point is off by 0.1
  EXPECT_LE(kPoints[*advice.chosen].error.max_abs, one_step.absolute);
  EXPECT_NE(advice.explanation.find("cheapest within"), std::string::npos);
  EXPECT_NE(advice.explanation.find("(over the target)"),
            std::string::npos);  // why not the faster one

  const auto tight =
      advise(kPoints, all(kPoints), *parse_error_target("0.002abs", why), ErrorMetric::Max);
  EXPECT_EQ(tight.chosen, std::optional<std::size_t>(3u));
}

TEST(Advise, GoesByTheMetricAsked) {
  std::string why;
  // By p99 (a tenth of the max here) the 1 ms point's 0.01 is still over 0.5 steps, 16's is not.
  const auto advice =
      advise(kPoints, all(kPoints), *parse_error_target("0.5", why), ErrorMetric::P99);
  EXPECT_EQ(advice.chosen, std::optional<std::size_t>(2u));
  const auto loose =
      advise(kPoints, all(kPoints), *parse_error_target("0.2abs", why), ErrorMetric::Mean);
  EXPECT_EQ(loose.chosen, std::optional<std::size_t>(0u));
}

TEST(Advise, SaysSoWhenNoPointIsAccurateEnough) {
  std::string why;
  const auto advice =
      advise(kPoints, all(kPoints), *parse_error_target("0.0001abs", why), ErrorMetric::Max);
  EXPECT_FALSE(advice.chosen.has_value());
  EXPECT_NE(advice.explanation.find("no configuration"), std::string::npos);
  EXPECT_NE(advice.explanation.find("the most accurate measured"), std::string::npos);
}

TEST(Advise, PrefersTheProgramAsWrittenToAPortWithinTheTimingSpread) {
  std::string why;
  const auto target = *parse_error_target("1", why);
  std::vector<Point> points = {point(1.0, 0.1, 4), point(2.05, 0.003, 16), point(2.0, 0.003, 16)};
  points[2].config.form = ProgramForm::PortedO;  // the port: 0.05 ms faster
  points[1].timing.spread_ms = 0.2;
  const auto advice = advise(points, all(points), target, ErrorMetric::Max);
  EXPECT_EQ(advice.chosen, std::optional<std::size_t>(1u));
  EXPECT_NE(advice.explanation.find("so the program as written is advised"), std::string::npos);
  points[1].timing.spread_ms = 0.01;  // now the port's lead is beyond the noise
  EXPECT_EQ(advise(points, all(points), target, ErrorMetric::Max).chosen,
            std::optional<std::size_t>(2u));
}

}  // namespace
}  // namespace shadecheck::tradeoff

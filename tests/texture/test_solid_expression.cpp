// The solid-texture expression language: values against the same formulas
// written in C++, precedence and associativity, vector arithmetic, footprints
// threaded to the noise, agreement with the built-ins, and every error with
// its column.
#include <meshtex/solid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace meshtex;
using namespace meshtex::texture;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec3> random_points(size_t n, double lo, double hi, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<Vec3> points(n);
    for (Vec3& p : points) p = {u(rng), u(rng), u(rng)};
    return points;
}

double eval(const std::string& text, Vec3 p = {}, double footprint = 0) {
    return SolidExpression(text).evaluate(p, footprint);
}

// The message of the Error that compiling `text` throws ("" if none).
std::string error_of(const std::string& text) {
    try {
        SolidExpression e(text);
    } catch (const Error& error) {
        EXPECT_EQ(error.status(), ExitStatus::Usage) << text;
        EXPECT_EQ(error.file(), "") << text;
        return error.what();
    }
    return "";
}

struct Case {
    const char* text;
    std::function<double(Vec3)> expected;
};

}  // namespace

TEST(SolidExpression, ValuesEqualTheSameFormulasInCpp) {
    const Case cases[] = {
        {"x", [](Vec3 p) { return p.x; }},
        {"x + y * z", [](Vec3 p) { return p.x + p.y * p.z; }},
        {"(x + y) * z", [](Vec3 p) { return (p.x + p.y) * p.z; }},
        {"x / y - z / 3", [](Vec3 p) { return p.x / p.y - p.z / 3; }},
        {"-x * 2.5e-1 + .5", [](Vec3 p) { return -p.x * 0.25 + 0.5; }},
        {"sin(x) * cos(y) + abs(z)", [](Vec3 p) { return std::sin(p.x) * std::cos(p.y) + std::abs(p.z); }},
        {"floor(x) + frac(y)", [](Vec3 p) { return std::floor(p.x) + (p.y - std::floor(p.y)); }},
        {"sqrt(x*x + y*y)", [](Vec3 p) { return std::sqrt(p.x * p.x + p.y * p.y); }},
        {"min(x, y) - max(y, z)", [](Vec3 p) { return std::min(p.x, p.y) - std::max(p.y, p.z); }},
        {"clamp(x, -0.5, 0.25)", [](Vec3 p) { return std::clamp(p.x, -0.5, 0.25); }},
        {"mix(x, y, z)", [](Vec3 p) { return p.x + p.z * (p.y - p.x); }},
        {"stripes(x)", [](Vec3 p) { return 0.5 + 0.5 * std::sin(kPi * p.x); }},
        {"noise(p)", [](Vec3 p) { return perlin_noise(p); }},
        {"noise(x, y, z)", [](Vec3 p) { return perlin_noise(p); }},
        {"noise(y, z * 2, x - 1)", [](Vec3 p) { return perlin_noise(p.y, p.z * 2, p.x - 1); }},
        {"noise(p * 2 + 1)", [](Vec3 p) { return perlin_noise(p * 2 + Vec3{1, 1, 1}); }},
        {"noise(3 * p - p / 4)", [](Vec3 p) { return perlin_noise(Vec3{3 * p.x, 3 * p.y, 3 * p.z} - p * 0.25); }},
        {"noise(1 - p)", [](Vec3 p) { return perlin_noise(1 - p.x, 1 - p.y, 1 - p.z); }},
        {"noise(-p)", [](Vec3 p) { return perlin_noise(-p.x, -p.y, -p.z); }},
        {"noise(p * p)", [](Vec3 p) { return perlin_noise(p.x * p.x, p.y * p.y, p.z * p.z); }},
        {"noise(p / vec(1, 2, 4))", [](Vec3 p) { return perlin_noise(p.x / 1, p.y / 2, p.z / 4); }},
        {"length(p - vec(1, 0, x))", [](Vec3 p) { return length(p - Vec3{1, 0, p.x}); }},
        {"fbm(p, 6)", [](Vec3 p) { return fbm(p, {6, 2, 0.5}); }},
        {"fbm(p*3, 4, 2.17, 0.6)", [](Vec3 p) { return fbm(p * 3, {4, 2.17, 0.6}); }},
        {"fbm(p, 2 + 1, 1 + 1)", [](Vec3 p) { return fbm(p, {3, 2, 0.5}); }},
        {"turbulence(p * 2, 6)", [](Vec3 p) { return turbulence(p * 2, {6, 2, 0.5}); }},
        {"stripes(x + 4*turbulence(p*2, 6))",
         [](Vec3 p) { return 0.5 + 0.5 * std::sin(kPi * (p.x + 4 * turbulence(p * 2, {6, 2, 0.5}))); }},
        {"marble(p, 1.5, 3, 2.5, 5)", [](Vec3 p) { return marble(p, {1.5, 3, 2.5, 5}); }},
        {"wood(p * 0.5)", [](Vec3 p) { return wood(p * 0.5); }},
        {"wood(p, 4, 1, 3, 2)", [](Vec3 p) { return wood(p, {4, 1, 3, 2}); }},
        {"granite(p, 2, 3)", [](Vec3 p) { return granite(p, {2, 3}); }},
        {"checker(p, 0.25) * 2 - 1", [](Vec3 p) { return checker(p, {0.25}) * 2 - 1; }},
        {"pi * x", [](Vec3 p) { return kPi * p.x; }},
    };
    std::vector<Vec3> points = random_points(200, -3, 3, 1);
    for (const Case& c : cases) {
        SolidExpression e(c.text);
        for (Vec3 p : points) ASSERT_DOUBLE_EQ(e.evaluate(p), c.expected(p)) << c.text << " at " << p.x;
    }
}

TEST(SolidExpression, PrecedenceAndAssociativity) {
    EXPECT_EQ(eval("1 + 2 * 3"), 7);
    EXPECT_EQ(eval("2 * 3 + 1"), 7);
    EXPECT_EQ(eval("(1 + 2) * 3"), 9);
    EXPECT_EQ(eval("8 - 4 - 2"), 2);     // (8 - 4) - 2, not 8 - (4 - 2)
    EXPECT_EQ(eval("8 / 4 / 2"), 1);     // (8 / 4) / 2
    EXPECT_EQ(eval("2 - 3 * 4 / 2 + 1"), -3);
    EXPECT_EQ(eval("-2 * 3"), -6);
    EXPECT_EQ(eval("2 * -3"), -6);
    EXPECT_EQ(eval("- - 2"), 2);
    EXPECT_EQ(eval("+2 - -2"), 4);
    EXPECT_EQ(eval("-(1 - 3)"), 2);
    EXPECT_EQ(eval("1 - 2 + 3"), 2);     // (1 - 2) + 3
    EXPECT_EQ(eval("12 / 3 * 2"), 8);    // (12 / 3) * 2
    EXPECT_EQ(eval("((((2))))"), 2);
    EXPECT_EQ(eval("x - y - z", {10, 3, 2}), 5);
    EXPECT_EQ(eval("x / y / z", {12, 3, 2}), 2);
    EXPECT_EQ(eval("1e2 + 2.5E-1 + 3."), 103.25);
}

TEST(SolidExpression, ConstantSubtreesAreFoldedAtCompileTime) {
    EXPECT_EQ(SolidExpression("1 + 2 * 3 - sin(0)").size(), 1u);
    EXPECT_EQ(SolidExpression("noise(p * (1 + 1))").size(), 4u);   // p, 2, *, noise
    EXPECT_EQ(SolidExpression("x + noise(vec(0.5, 1.5, 2.5)) * 0").size(), 3u);
    EXPECT_EQ(eval("noise(vec(0.5, 1.5, 2.5))"), perlin_noise(0.5, 1.5, 2.5));
}

TEST(SolidExpression, FootprintReachesTheNoiseScaledByTheArgument) {
    for (Vec3 p : random_points(100, -3, 3, 2))
        for (double w : {0.001, 0.02, 0.1, 0.4}) {
            ASSERT_EQ(eval("fbm(p, 6)", p, w), fbm(p, {6, 2, 0.5}, w));
            ASSERT_EQ(eval("fbm(p * 4, 6)", p, w), fbm(p * 4, {6, 2, 0.5}, 4 * w));
            ASSERT_EQ(eval("turbulence(p / 2, 5)", p, w), turbulence(p * 0.5, {5, 2, 0.5}, 0.5 * w));
            ASSERT_EQ(eval("noise(p)", p, w), fbm(p, {1, 2, 0.5}, w));
            // noise of three scalars: the widest of the three.
            ASSERT_EQ(eval("noise(x, 3 * y, z)", p, w), fbm({p.x, 3 * p.y, p.z}, {1, 2, 0.5}, 3 * w));
            ASSERT_EQ(eval("stripes(x * 3)", p, w), stripes(3 * p.x, 3 * w));
            ASSERT_EQ(eval("sin(x * 5)", p, w), filtered_sin(5 * p.x, 5 * w));
        }
    // Footprint 0 is the unfiltered expression.
    for (Vec3 p : random_points(100, -3, 3, 3))
        ASSERT_EQ(eval("stripes(x + 4*turbulence(p*2, 6))", p, 0), eval("stripes(x + 4*turbulence(p*2, 6))", p));
    // A large footprint greys a fine stripe pattern out.
    EXPECT_EQ(eval("stripes(x * 10)", {0.05, 0, 0}, 0.2), 0.5);
    EXPECT_EQ(eval("stripes(x * 10)", {0.05, 0, 0}), 1.0);
}

TEST(SolidExpression, ExpressionsOfTheBuiltInsAgreeWithThemExactly) {
    SolidExpression marble_text("stripes(x + 4*turbulence(p*2, 6))");
    SolidExpression granite_text("0.5*turbulence(p*4, 6)");
    SolidExpression stripes_text("0.5 + 0.5*sin(pi*x)");
    SolidExpression checker_text("checker(p*2)");
    SolidExpression marble_call("marble(p)");
    for (Vec3 p : random_points(300, -4, 4, 4))
        for (double w : {0.0, 0.003, 0.05, 0.3}) {
            ASSERT_EQ(marble_text.evaluate(p, w), marble(p, {}, w)) << w;
            ASSERT_EQ(marble_call.evaluate(p, w), marble(p, {}, w));
            ASSERT_EQ(granite_text.evaluate(p, w), granite(p, {}, w));
            ASSERT_EQ(stripes_text.evaluate(p, w), stripes(p.x, w));
            ASSERT_EQ(checker_text.evaluate(p, w), checker(p * 2, {}, 2 * w));
        }
}

TEST(SolidExpression, ErrorsNameTheColumn) {
    const std::pair<const char*, const char*> cases[] = {
        {"", "column 1: expected an expression, found the end"},
        {"x +", "column 4: expected an expression, found the end"},
        {"(x + y", "column 7: expected ')', found the end"},
        {"sin(x", "column 6: expected ',' or ')', found the end"},
        {"stripes(x + 4*turbulence(p*2, 6)", "column 33: expected ',' or ')', found the end"},
        {"x + y)", "column 6: expected an operator or the end, found ')'"},
        {"x y", "column 3: expected an operator or the end, found 'y'"},
        {"x # 2", "column 3: unexpected character '#'"},
        {"1e+", "column 1: malformed number '1e+': expected digits after the exponent"},
        {"2x", "column 2: malformed number: unexpected 'x'"},
        {"1.5.2", "column 4: malformed number: unexpected '.'"},
        {"1e999", "column 1: number '1e999' out of range"},
        {"foo + 1", "column 1: unknown name 'foo'"},
        {"x + bar(p)", "column 5: unknown function 'bar'"},
        {"x(1)", "column 1: 'x' is not a function"},
        {"2 * sin", "column 5: 'sin' is a function: write sin(...)"},
        {"sin(x, y)", "column 1: sin takes 1 argument, got 2"},
        {"min(x)", "column 1: min takes 2 arguments, got 1"},
        {"fbm(p)", "column 1: fbm takes 2 to 4 arguments, got 1"},
        {"x + noise(x, y)", "column 5: noise takes 1 or 3 arguments, got 2"},
        {"noise()", "column 1: noise takes 1 or 3 arguments, got 0"},
        {"sin(p)", "column 5: argument 1 of sin must be a scalar, not a vector"},
        {"noise(x)", "column 7: argument 1 of noise must be a vector, not a scalar"},
        {"noise(x, p, z)", "column 10: argument 2 of vec must be a scalar, not a vector"},
        {"fbm(p, x)", "column 8: argument 2 of fbm must be a constant (no x, y, z or p)"},
        {"fbm(p, 2.5)", "column 8: fbm: the octave count must be an integer from 0 to 30, got 2.500000"},
        {"turbulence(p, 31)", "column 15: turbulence: the octave count must be an integer from 0 to 30, got 31.000000"},
        {"fbm(p, 4, 0.5)", "column 11: fbm: the lacunarity must be at least 1, got 0.500000"},
        {"checker(p, -1)", "column 12: checker: the cell size must be positive, got -1.000000"},
        {"p * 2", "column 1: the expression is a vector; a solid texture must be a scalar"},
        {"sin(,)", "column 5: expected an expression, found ','"},
        {"min(x,)", "column 7: expected an expression, found ')'"},
    };
    for (auto [text, message] : cases) EXPECT_EQ(error_of(text), message) << text;
}

TEST(SolidExpression, DivisionByZeroGivesInfinityOrNaNNotACrash) {
    EXPECT_TRUE(std::isinf(eval("1 / x", {0, 1, 2})));
    EXPECT_TRUE(std::isnan(eval("noise(p / x)", {0, 1, 2})));
    EXPECT_TRUE(std::isnan(eval("fbm(p / x, 4)", {0, 1, 2})));
    // With a footprint the argument's width is infinite too: every octave is
    // dropped, and what is left is the mean.
    EXPECT_EQ(eval("fbm(p / x, 4)", {0, 1, 2}, 0.01), 0.0);
    EXPECT_TRUE(std::isnan(eval("stripes(sqrt(x))", {-1, 1, 2}, 0.01)));
}

TEST(SolidExpression, DeepNestingIsAnErrorNotACrash) {
    std::string deep(500, '(');
    deep += "x";
    deep += std::string(500, ')');
    // The 101st parenthesis is one too many.
    EXPECT_EQ(error_of(deep), "column 102: the expression is nested too deeply");
    // Right-nested sums need one stack level per operand.
    std::string wide;
    for (int i = 0; i < 70; ++i) wide += "x + (";
    wide += "x" + std::string(70, ')');
    EXPECT_NE(error_of(wide).find("stack levels"), std::string::npos);
    // ... while a long left-associated chain is fine.
    std::string chain = "x";
    for (int i = 0; i < 500; ++i) chain += " + x";
    EXPECT_DOUBLE_EQ(eval(chain, {0.5, 0, 0}), 250.5);
}

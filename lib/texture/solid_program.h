// Internal: the compiled form of a SolidExpression, a post-order program for
// a stack machine whose slots hold a scalar or a 3-vector and its width. The
// compiler and the interpreter that share it are in solid_expression.cpp;
// the public header (solid.h) sees only the opaque SolidProgram.
#pragma once

#include <cstdint>
#include <vector>

namespace meshtex::texture::detail {

// Push and Load push one slot; the binary operations pop two and push one,
// Clamp, Mix and MakeVec pop three and push one, the rest replace the top.
enum Op : uint8_t {
    PushS, PushV, LoadX, LoadY, LoadZ, LoadP,
    AddSS, SubSS, MulSS, DivSS,
    AddG, SubG, MulG, DivG,   // argc bit 0: left is a vector, bit 1: right is a vector
    NegS, NegV,
    Sin, Cos, Abs, Floor, Frac, Sqrt, Stripes,
    Min, Max, Clamp, Mix, Length, MakeVec,
    Noise, Fbm, Turbulence, Marble, Wood, Granite, Checker,
};

struct Instruction {
    uint8_t op = 0;   // an Op
    uint8_t argc = 0;
    double k[4] = {0, 0, 0, 0};   // a constant, or a built-in's parameters
};

struct SolidProgram {
    std::vector<Instruction> code;   // operands before their operation
    int max_depth = 0;               // the most slots the program holds at once
};

}  // namespace meshtex::texture::detail

// The solid-texture expression language (grammar in solid.h): a
// recursive-descent parser that type-checks as it goes, an emitter that
// folds constant subtrees, and a stack machine that evaluates the program
// per point with or without width (footprint) propagation.
#include "solid_program.h"

#include <meshtex/solid.h>

#include <cassert>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace meshtex::texture {

namespace {

using namespace detail;

constexpr int kMaxStack = 64;
constexpr int kMaxNesting = 100;

// One stack value: a scalar in v[0], or a vector; w is its width.
struct Slot {
    double v[3];
    double w;
};

double magnitude(const Slot& s, bool vector) {
    return vector ? std::sqrt(s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]) : std::abs(s.v[0]);
}

// The divisor's smallest square, for w(a / b) with a vector b.
double min_square(const Slot& s, bool vector) {
    double m = s.v[0] * s.v[0];
    if (vector) m = std::min({m, s.v[1] * s.v[1], s.v[2] * s.v[2]});
    return m;
}

Vec3 as_vec(const Slot& s) { return {s.v[0], s.v[1], s.v[2]}; }

FractalOptions fractal_params(const Instruction& in) {
    return {int(in.k[0]), in.k[1], in.k[2]};
}

// `stack` holds a spare slot before the values: top starts on it, so that
// it never points outside the array (stack - 1 would be undefined), and the
// first push writes stack[1], where the result ends.
template <bool kWidth>
void run(const Instruction* code, size_t n, Vec3 p, double footprint, Slot* stack) {
    Slot* top = stack;   // the top value
    for (size_t pc = 0; pc < n; ++pc) {
        const Instruction& in = code[pc];
        switch (Op(in.op)) {
        case PushS: *++top = {{in.k[0], 0, 0}, 0}; break;
        case PushV: *++top = {{in.k[0], in.k[1], in.k[2]}, 0}; break;
        case LoadX: *++top = {{p.x, 0, 0}, footprint}; break;
        case LoadY: *++top = {{p.y, 0, 0}, footprint}; break;
        case LoadZ: *++top = {{p.z, 0, 0}, footprint}; break;
        case LoadP: *++top = {{p.x, p.y, p.z}, footprint}; break;
        case AddSS: case SubSS: case MulSS: case DivSS: {
            Slot& a = top[-1];
            const Slot& b = top[0];
            --top;
            double x = a.v[0], y = b.v[0];
            switch (Op(in.op)) {
            case AddSS: a.v[0] = x + y; break;
            case SubSS: a.v[0] = x - y; break;
            case MulSS: a.v[0] = x * y; break;
            default: a.v[0] = x / y; break;
            }
            if constexpr (kWidth) {
                if (in.op == AddSS || in.op == SubSS) a.w = a.w + b.w;
                else if (in.op == MulSS) a.w = std::abs(x) * b.w + std::abs(y) * a.w;
                else a.w = (std::abs(x) * b.w + std::abs(y) * a.w) / (y * y);
            }
            break;
        }
        case AddG: case SubG: case MulG: case DivG: {
            Slot& a = top[-1];
            const Slot& b = top[0];
            --top;
            bool av = in.argc & 1, bv = in.argc & 2;
            double aw = 0;
            if constexpr (kWidth) {
                double am = magnitude(a, av), bm = magnitude(b, bv);
                if (in.op == AddG || in.op == SubG) aw = a.w + b.w;
                else if (in.op == MulG) aw = am * b.w + bm * a.w;
                else aw = (am * b.w + bm * a.w) / min_square(b, bv);
            }
            double r[3];
            for (int j = 0; j < 3; ++j) {
                double x = a.v[av ? j : 0], y = b.v[bv ? j : 0];
                switch (Op(in.op)) {
                case AddG: r[j] = x + y; break;
                case SubG: r[j] = x - y; break;
                case MulG: r[j] = x * y; break;
                default: r[j] = x / y; break;
                }
            }
            a = {{r[0], r[1], r[2]}, aw};
            break;
        }
        case NegS: top->v[0] = -top->v[0]; break;
        case NegV: top->v[0] = -top->v[0], top->v[1] = -top->v[1], top->v[2] = -top->v[2]; break;
        case Sin: top->v[0] = kWidth ? filtered_sin(top->v[0], top->w) : std::sin(top->v[0]); break;
        case Cos: top->v[0] = kWidth ? filtered_cos(top->v[0], top->w) : std::cos(top->v[0]); break;
        case Abs: top->v[0] = std::abs(top->v[0]); break;
        case Floor: top->v[0] = std::floor(top->v[0]), top->w = 0; break;
        case Frac: top->v[0] = filtered_frac(top->v[0], kWidth ? top->w : 0); break;
        case Sqrt: {
            double a = top->v[0];
            top->v[0] = std::sqrt(a);
            if constexpr (kWidth)
                top->w = top->w > 0 ? std::min(std::sqrt(top->w), top->w / (2 * top->v[0])) : 0;
            break;
        }
        case Stripes: {
            double w = kWidth ? top->w : 0;
            top->v[0] = stripes(top->v[0], w);
            top->w = 0.5 * std::numbers::pi * w;
            break;
        }
        case Min: case Max: {
            Slot& a = top[-1];
            const Slot& b = top[0];
            --top;
            // Copies, not references into the stack: GCC 12's object-size
            // sanitizer misjudges the slot a reference into it points at.
            const double x = a.v[0], y = b.v[0], aw = a.w, bw = b.w;
            a.v[0] = in.op == Min ? std::min(x, y) : std::max(x, y);
            a.w = std::max(aw, bw);
            break;
        }
        case Clamp: {
            Slot& a = top[-2];
            const double x = a.v[0], lo = top[-1].v[0], hi = top[0].v[0];
            a.v[0] = std::max(lo, std::min(x, hi));
            top -= 2;
            break;
        }
        case Mix: {
            Slot& a = top[-2];
            const Slot& b = top[-1];
            const Slot& t = top[0];
            double x = a.v[0], y = b.v[0], s = t.v[0];
            if constexpr (kWidth) a.w = std::abs(1 - s) * a.w + std::abs(s) * b.w + std::abs(y - x) * t.w;
            a.v[0] = x + s * (y - x);
            top -= 2;
            break;
        }
        case Length: top->v[0] = magnitude(*top, true); break;
        case MakeVec: {
            Slot& a = top[-2];
            a.v[1] = top[-1].v[0];
            a.v[2] = top[0].v[0];
            a.w = std::max({a.w, top[-1].w, top[0].w});
            top -= 2;
            break;
        }
        case Noise: case Fbm: case Turbulence: {
            FractalOptions f = in.op == Noise ? FractalOptions{1, 2, 0.5} : fractal_params(in);
            double w = kWidth ? top->w : 0;
            top->v[0] = in.op == Turbulence ? turbulence(as_vec(*top), f, w) : fbm(as_vec(*top), f, w);
            if constexpr (kWidth) top->w = in.op == Turbulence ? turbulence_width(f, w) : fbm_width(f, w);
            break;
        }
        case Marble:
            top->v[0] = marble(as_vec(*top), {in.k[0], in.k[1], in.k[2], int(in.k[3])}, kWidth ? top->w : 0);
            top->w = 0;
            break;
        case Wood:
            top->v[0] = wood(as_vec(*top), {in.k[0], in.k[1], in.k[2], int(in.k[3])}, kWidth ? top->w : 0);
            top->w = 0;
            break;
        case Granite:
            top->v[0] = granite(as_vec(*top), {in.k[0], int(in.k[1])}, kWidth ? top->w : 0);
            top->w = 0;
            break;
        case Checker:
            top->v[0] = checker(as_vec(*top), {in.k[0]}, kWidth ? top->w : 0);
            top->w = 0;
            break;
        }
    }
    assert(top == stack + 1);
}

// Pops and pushes of each instruction, for the stack depth.
int stack_effect(Op op) {
    switch (op) {
    case PushS: case PushV: case LoadX: case LoadY: case LoadZ: case LoadP: return 1;
    case AddSS: case SubSS: case MulSS: case DivSS: case AddG: case SubG: case MulG: case DivG:
    case Min: case Max: return -1;
    case Clamp: case Mix: case MakeVec: return -2;
    default: return 0;
    }
}

// Throws the parse error "column N: " followed by the parts. (Built by
// appending: GCC 12 warns falsely, -Wrestrict, on "literal" + std::string.)
template <class... Parts>
[[noreturn]] void fail(int column, const Parts&... parts) {
    std::string message = "column ";
    message += std::to_string(column);
    message += ": ";
    (message.append(std::string_view(parts)), ...);
    throw Error(ExitStatus::Usage, "", message);
}

// ---------------------------------------------------------------------------
// Tokens

enum class Tok { Number, Name, Symbol, End };

struct Token {
    Tok kind = Tok::End;
    int column = 1;
    std::string_view text;
    double value = 0;
};

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string describe(const Token& t) {
    if (t.kind == Tok::End) return "the end";
    std::string quoted(1, '\'');
    quoted.append(t.text);
    quoted += '\'';
    return quoted;
}

class Lexer {
public:
    explicit Lexer(std::string_view text) : s_(text) {}

    Token next() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
        Token t;
        t.column = int(i_) + 1;
        if (i_ >= s_.size()) return t;
        char c = s_[i_];
        size_t start = i_;
        if (is_letter(c)) {
            while (i_ < s_.size() && (is_letter(s_[i_]) || is_digit(s_[i_]))) ++i_;
            t.kind = Tok::Name;
        } else if (is_digit(c) || (c == '.' && i_ + 1 < s_.size() && is_digit(s_[i_ + 1]))) {
            while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
            if (i_ < s_.size() && s_[i_] == '.') {
                ++i_;
                while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
            }
            if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
                ++i_;
                if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
                if (i_ >= s_.size() || !is_digit(s_[i_]))
                    fail(int(start) + 1, "malformed number '", s_.substr(start, i_ - start),
                                             "': expected digits after the exponent");
                while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
            }
            if (i_ < s_.size() && (is_letter(s_[i_]) || s_[i_] == '.'))
                fail(int(i_) + 1, "malformed number: unexpected '", s_.substr(i_, 1), "'");
            t.kind = Tok::Number;
            auto [end, ec] = std::from_chars(s_.data() + start, s_.data() + i_, t.value);
            if (ec != std::errc() || end != s_.data() + i_ || !std::isfinite(t.value))
                fail(int(start) + 1, "number '", s_.substr(start, i_ - start), "' out of range");
        } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '(' || c == ')' || c == ',') {
            ++i_;
            t.kind = Tok::Symbol;
        } else {
            fail(t.column, "unexpected character '", s_.substr(i_, 1), "'");
        }
        t.text = s_.substr(start, i_ - start);
        return t;
    }

private:
    std::string_view s_;
    size_t i_ = 0;
};

// ---------------------------------------------------------------------------
// Syntax tree

enum class Type { Scalar, Vector };

struct Node {
    enum Kind { Const, Load, Unary, Binary, Call } kind = Const;
    Type type = Type::Scalar;
    int column = 1;
    bool constant = true;       // no x, y, z or p below
    Op op = PushS;
    uint8_t argc = 0;
    double k[4] = {0, 0, 0, 0};
    std::vector<int> args;      // child nodes
};

const char* type_name(Type t) { return t == Type::Scalar ? "a scalar" : "a vector"; }

// The functions: argument signature ('s' scalar, 'v' vector, 'k' constant
// scalar parameter), how many are required, the result, and the default
// parameters.
struct FunctionInfo {
    std::string_view name;
    Op op;
    std::string_view signature;
    int required;
    Type result;
    double defaults[4];
};

constexpr FunctionInfo kFunctions[] = {
    {"noise", Noise, "v", 1, Type::Scalar, {}},   // noise(s, s, s) is handled as noise(vec(...))
    {"fbm", Fbm, "vkkk", 2, Type::Scalar, {0, 2, 0.5}},
    {"turbulence", Turbulence, "vkkk", 2, Type::Scalar, {0, 2, 0.5}},
    {"stripes", Stripes, "s", 1, Type::Scalar, {}},
    {"sin", Sin, "s", 1, Type::Scalar, {}},
    {"cos", Cos, "s", 1, Type::Scalar, {}},
    {"abs", Abs, "s", 1, Type::Scalar, {}},
    {"floor", Floor, "s", 1, Type::Scalar, {}},
    {"frac", Frac, "s", 1, Type::Scalar, {}},
    {"sqrt", Sqrt, "s", 1, Type::Scalar, {}},
    {"min", Min, "ss", 2, Type::Scalar, {}},
    {"max", Max, "ss", 2, Type::Scalar, {}},
    {"clamp", Clamp, "sss", 3, Type::Scalar, {}},
    {"mix", Mix, "sss", 3, Type::Scalar, {}},
    {"length", Length, "v", 1, Type::Scalar, {}},
    {"vec", MakeVec, "sss", 3, Type::Vector, {}},
    {"marble", Marble, "vkkkk", 1, Type::Scalar, {1, 4, 2, 6}},
    {"wood", Wood, "vkkkk", 1, Type::Scalar, {8, 0.5, 2, 1}},
    {"granite", Granite, "vkk", 1, Type::Scalar, {1, 6}},
    {"checker", Checker, "vk", 1, Type::Scalar, {1}},
};

const FunctionInfo* find_function(std::string_view name) {
    for (const FunctionInfo& f : kFunctions)
        if (f.name == name) return &f;
    return nullptr;
}

// Which parameters of each built-in are octave counts, and the valid range
// of the others.
void check_parameter(const FunctionInfo& f, int index, double value, int column) {
    std::string what;
    bool ok = true;
    auto octaves = [&] {
        what = "the octave count must be an integer from 0 to 30";
        ok = value >= 0 && value <= 30 && value == std::floor(value);
    };
    switch (f.op) {
    case Fbm: case Turbulence:
        if (index == 1) octaves();
        else if (index == 2) what = "the lacunarity must be at least 1", ok = value >= 1;
        break;
    case Marble: case Wood:
        if (index == 4) octaves();
        break;
    case Granite:
        if (index == 2) octaves();
        break;
    case Checker:
        what = "the cell size must be positive", ok = value > 0;
        break;
    default: break;
    }
    if (!ok) fail(column, f.name, ": ", what, ", got ", std::to_string(value));
}

class Compiler {
public:
    explicit Compiler(std::string_view text) : lexer_(text) { advance(); }

    std::vector<Instruction> compile(int& max_depth) {
        int root = expression(0);
        if (token_.kind != Tok::End) fail(token_.column, "expected an operator or the end, found ", describe(token_));
        if (nodes_[root].type != Type::Scalar)
            fail(1, "the expression is a vector; a solid texture must be a scalar");
        std::vector<Instruction> code;
        emit(root, code);
        int depth = 0;
        max_depth = 0;
        for (const auto& in : code) {
            depth += stack_effect(Op(in.op));
            max_depth = std::max(max_depth, depth);
        }
        assert(depth == 1);
        if (max_depth > kMaxStack)
            fail(1, "the expression needs more than ", std::to_string(kMaxStack), " stack levels");
        return code;
    }

private:
    void advance() { token_ = lexer_.next(); }
    bool at(char c) const { return token_.kind == Tok::Symbol && token_.text[0] == c; }
    void expect(char c) {
        if (!at(c)) fail(token_.column, "expected '", std::string_view(&c, 1), "', found ", describe(token_));
        advance();
    }

    int add(Node n) {
        nodes_.push_back(std::move(n));
        return int(nodes_.size()) - 1;
    }

    int binary(char symbol, int a, int b, int column) {
        Node n;
        n.kind = Node::Binary;
        n.column = column;
        n.args = {a, b};
        bool av = nodes_[a].type == Type::Vector, bv = nodes_[b].type == Type::Vector;
        n.type = av || bv ? Type::Vector : Type::Scalar;
        n.constant = nodes_[a].constant && nodes_[b].constant;
        int index = symbol == '+' ? 0 : symbol == '-' ? 1 : symbol == '*' ? 2 : 3;
        if (n.type == Type::Scalar) {
            n.op = Op(AddSS + index);
        } else {
            n.op = Op(AddG + index);
            n.argc = uint8_t((av ? 1 : 0) | (bv ? 2 : 0));
        }
        return add(std::move(n));
    }

    int expression(int depth) {
        int left = term(depth);
        while (at('+') || at('-')) {
            char symbol = token_.text[0];
            int column = token_.column;
            advance();
            left = binary(symbol, left, term(depth), column);
        }
        return left;
    }

    int term(int depth) {
        int left = unary(depth);
        while (at('*') || at('/')) {
            char symbol = token_.text[0];
            int column = token_.column;
            advance();
            left = binary(symbol, left, unary(depth), column);
        }
        return left;
    }

    int unary(int depth) {
        if (depth > kMaxNesting) fail(token_.column, "the expression is nested too deeply");
        if (at('+')) {
            advance();
            return unary(depth + 1);
        }
        if (at('-')) {
            int column = token_.column;
            advance();
            int a = unary(depth + 1);
            Node n;
            n.kind = Node::Unary;
            n.column = column;
            n.type = nodes_[a].type;
            n.constant = nodes_[a].constant;
            n.op = n.type == Type::Scalar ? NegS : NegV;
            n.args = {a};
            return add(std::move(n));
        }
        return primary(depth);
    }

    int primary(int depth) {
        Token t = token_;
        if (t.kind == Tok::Number) {
            advance();
            Node n;
            n.column = t.column;
            n.k[0] = t.value;
            return add(std::move(n));
        }
        if (at('(')) {
            advance();
            int inner = expression(depth + 1);
            expect(')');
            return inner;
        }
        if (t.kind != Tok::Name) fail(t.column, "expected an expression, found ", describe(t));
        advance();
        if (at('(')) return call(t, depth);
        Node n;
        n.column = t.column;
        if (t.text == "pi") {
            n.k[0] = std::numbers::pi;
            return add(std::move(n));
        }
        n.kind = Node::Load;
        n.constant = false;
        if (t.text == "x") n.op = LoadX;
        else if (t.text == "y") n.op = LoadY;
        else if (t.text == "z") n.op = LoadZ;
        else if (t.text == "p") n.op = LoadP, n.type = Type::Vector;
        else if (find_function(t.text))
            fail(t.column, "'", t.text, "' is a function: write ", t.text, "(...)");
        else
            fail(t.column, "unknown name '", t.text, "'");
        return add(std::move(n));
    }

    int call(const Token& name, int depth) {
        const FunctionInfo* f = find_function(name.text);
        if (!f) {
            if (name.text == "x" || name.text == "y" || name.text == "z" || name.text == "p" || name.text == "pi")
                fail(name.column, "'", name.text, "' is not a function");
            fail(name.column, "unknown function '", name.text, "'");
        }
        expect('(');
        std::vector<int> args;
        std::vector<int> columns;
        if (!at(')')) {
            for (;;) {
                columns.push_back(token_.column);
                args.push_back(expression(depth + 1));
                if (!at(',')) break;
                advance();
            }
        }
        if (!at(')'))
            fail(token_.column, std::string("expected ',' or ')', found ") + describe(token_));
        advance();

        int count = int(args.size());
        // noise(s, s, s) is noise(vec(s, s, s)).
        if (f->op == Noise && count == 3) {
            int v = call_node(*find_function("vec"), args, columns, name.column);
            return call_node(*f, {v}, {columns[0]}, name.column);
        }
        int most = int(f->signature.size());
        if (count < f->required || count > most) {
            std::string range = std::to_string(f->required);
            if (most != f->required) range.append(" to ").append(std::to_string(most));
            if (f->op == Noise) range = "1 or 3";
            fail(name.column, f->name, " takes ", range, range == "1" ? " argument" : " arguments",
                 ", got ", std::to_string(count));
        }
        return call_node(*f, args, columns, name.column);
    }

    int call_node(const FunctionInfo& f, const std::vector<int>& args, const std::vector<int>& columns, int column) {
        Node n;
        n.kind = Node::Call;
        n.column = column;
        n.op = f.op;
        n.type = f.result;
        for (int i = 0; i < 4; ++i) n.k[i] = f.defaults[i];
        for (size_t i = 0; i < args.size(); ++i) {
            char want = f.signature[i];
            const Node& a = nodes_[args[i]];
            Type type = want == 'v' ? Type::Vector : Type::Scalar;
            if (a.type != type)
                fail(columns[i], "argument ", std::to_string(i + 1), " of ", f.name, " must be ", type_name(type),
                     ", not ", type_name(a.type));
            if (want == 'k') {
                if (!a.constant)
                    fail(columns[i], "argument ", std::to_string(i + 1), " of ", f.name,
                                         " must be a constant (no x, y, z or p)");
                double value = constant_value(args[i]).v[0];
                check_parameter(f, int(i), value, columns[i]);
                n.k[i - 1] = value;   // parameters follow the one point argument
            } else {
                n.args.push_back(args[i]);
                n.constant = n.constant && a.constant;
            }
        }
        return add(std::move(n));
    }

    Slot constant_value(int node) { return constant_value_raw(node); }

    // Post-order code, with every constant subtree replaced by its value.
    void emit(int index, std::vector<Instruction>& code) {
        const Node& n = nodes_[index];
        if (n.constant && n.kind != Node::Const) {
            Slot s = constant_value_raw(index);
            Instruction in;
            in.op = n.type == Type::Scalar ? PushS : PushV;
            in.k[0] = s.v[0];
            if (n.type == Type::Vector) in.k[1] = s.v[1], in.k[2] = s.v[2];
            code.push_back(in);
            return;
        }
        emit_raw(index, code);
    }

    Slot constant_value_raw(int index) {
        std::vector<Instruction> code;
        emit_raw(index, code);
        Slot stack[kMaxStack + 9];   // the spare slot and the slack the unfolded subtree may need
        run<false>(code.data(), code.size(), {}, 0, stack);
        return stack[1];
    }

    void emit_raw(int index, std::vector<Instruction>& code) {
        const Node& n = nodes_[index];
        for (int a : n.args) emit(a, code);
        Instruction in;
        in.op = n.op;
        in.argc = n.argc;
        for (int i = 0; i < 4; ++i) in.k[i] = n.k[i];
        code.push_back(in);
    }

    Lexer lexer_;
    Token token_;
    std::vector<Node> nodes_;
};

}  // namespace

SolidExpression::SolidExpression(std::string_view text) {
    auto program = std::make_shared<detail::SolidProgram>();
    Compiler compiler(text);
    program->code = compiler.compile(program->max_depth);
    program_ = std::move(program);
}

double SolidExpression::evaluate(Vec3 p, double footprint) const {
    const std::vector<detail::Instruction>& code = program_->code;
    Slot stack[kMaxStack + 1];
    if (footprint > 0) run<true>(code.data(), code.size(), p, footprint, stack);
    else run<false>(code.data(), code.size(), p, 0, stack);
    return stack[1].v[0];
}

size_t SolidExpression::size() const { return program_->code.size(); }

}  // namespace meshtex::texture

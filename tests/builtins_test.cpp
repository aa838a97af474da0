// Tests for the built-in functions. Every expected value is what povray 3.7.0 (Debian 12) printed for the
// SDL expression beside it: floats as str(value, 0, 20), vectors as vstr(3, value, ",", 0, 20), strings
// as they are (written with #write, which does not wrap long lines as #debug does).

#include "parser/builtins.h"

#include "lexer/keyword.h"
#include "parser/declared.h"
#include "parser/value.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace povtrace {
namespace {

Value vec2(double x, double y) { return VectorValue{{x, y, 0, 0, 0}, 2}; }
Value vec(double x, double y, double z) { return VectorValue{{x, y, z, 0, 0}, 3}; }
Value vec4(double x, double y, double z, double w) { return VectorValue{{x, y, z, w, 0}, 4}; }
Value vec5(double a, double b, double c, double d, double e) { return VectorValue{{a, b, c, d, e}, 5}; }
Value rgbft(double r, double g, double b, double f, double t) { return ColorValue{{r, g, b, f, t}}; }
Value text(std::string s) { return Value(std::move(s)); }
double notANumber() { return std::numeric_limits<double>::quiet_NaN(); }
double infinity() { return std::numeric_limits<double>::infinity(); }

// A float as str(value, 0, 20) shows it: printf's "%.20f".
std::string fixed(double value) {
    char buffer[400];
    std::snprintf(buffer, sizeof buffer, "%.20f", value);
    return buffer;
}

// A vector as vstr(3, value, ",", 0, 20) shows it.
std::string fixed(const VectorValue& v) { return fixed(v[0]) + "," + fixed(v[1]) + "," + fixed(v[2]); }

Value call(Keyword keyword, const std::vector<Value>& arguments, BuiltinContext& context) {
    return callBuiltin(keyword, arguments, SourceLocation{0, 1, 1}, context);
}

Value call(Keyword keyword, const std::vector<Value>& arguments) {
    BuiltinContext context;
    return call(keyword, arguments, context);
}

// The message of the error the call throws; fails when there is none.
std::string callError(Keyword keyword, const std::vector<Value>& arguments, BuiltinContext& context) {
    try {
        call(keyword, arguments, context);
    } catch (const SceneError& error) {
        return error.what();
    }
    ADD_FAILURE() << "no error from " << keywordName(keyword);
    return "";
}

std::string callError(Keyword keyword, const std::vector<Value>& arguments) {
    BuiltinContext context;
    return callError(keyword, arguments, context);
}

struct Case {
    const char* povray;  // the SDL expression povray evaluated
    Keyword keyword;
    std::vector<Value> arguments;
    const char* expected;  // what povray printed
};

// ---------------------------------------------------------------------------------------------------
// Results, against povray

const std::vector<Case> kFloatCases = {
    {"abs(-2.5)", Keyword::Abs, {-2.5}, "2.50000000000000000000"},
    {"abs(-0)", Keyword::Abs, {-0.0}, "0.00000000000000000000"},
    {"acos(0.3)", Keyword::Acos, {0.3}, "1.26610367277949920073"},
    {"acos(2)", Keyword::Acos, {2.0}, "0.00000000000000000000"},
    {"acos(-1.5)", Keyword::Acos, {-1.5}, "3.14159265358979311600"},
    {"acosh(2)", Keyword::Acosh, {2.0}, "1.31695789692481657340"},
    {"acosh(0.5)", Keyword::Acosh, {0.5}, "-nan"},
    {"asin(0.3)", Keyword::Asin, {0.3}, "0.30469265401539752380"},
    {"asin(-3)", Keyword::Asin, {-3.0}, "-1.57079632679489655800"},
    {"asinh(1)", Keyword::Asinh, {1.0}, "0.88137358701954304774"},
    {"atan(0.7)", Keyword::Atan, {0.7}, "0.61072596438920856432"},
    {"atan(1e300)", Keyword::Atan, {1e300}, "1.57079632679489655800"},
    {"atan2(1,-1)", Keyword::Atan2, {1.0, -1.0}, "2.35619449019234483700"},
    {"atan2(1.1e-10,0)", Keyword::Atan2, {1.1e-10, 0.0}, "1.57079632679489655800"},
    {"atan2(0,-1e-9)", Keyword::Atan2, {0.0, -1e-9}, "3.14159265358979311600"},
    {"atan2(-1.1e-10,0)", Keyword::Atan2, {-1.1e-10, 0.0}, "-1.57079632679489655800"},
    {"atanh(-0.5)", Keyword::Atanh, {-0.5}, "-0.54930614433405478003"},
    {"atanh(1)", Keyword::Atanh, {1.0}, "inf"},
    {"atanh(2)", Keyword::Atanh, {2.0}, "-nan"},
    {"bitwise_and(12,10)", Keyword::BitwiseAnd, {12.0, 10.0}, "8.00000000000000000000"},
    {"bitwise_and(15,6,3)", Keyword::BitwiseAnd, {15.0, 6.0, 3.0}, "2.00000000000000000000"},
    {"bitwise_and(7.9,3.9)", Keyword::BitwiseAnd, {7.9, 3.9}, "3.00000000000000000000"},
    {"bitwise_and(-3.5,255)", Keyword::BitwiseAnd, {-3.5, 255.0}, "253.00000000000000000000"},
    {"bitwise_and(1e10,-1)", Keyword::BitwiseAnd, {1e10, -1.0}, "-2147483648.00000000000000000000"},
    {"bitwise_or(12,10)", Keyword::BitwiseOr, {12.0, 10.0}, "14.00000000000000000000"},
    {"bitwise_or(5)", Keyword::BitwiseOr, {5.0}, "5.00000000000000000000"},
    {"bitwise_or(-2147483648.5,0)",
     Keyword::BitwiseOr,
     {-2147483648.5, 0.0},
     "-2147483648.00000000000000000000"},
    {"bitwise_xor(12,10)", Keyword::BitwiseXor, {12.0, 10.0}, "6.00000000000000000000"},
    {"bitwise_xor(-1,5)", Keyword::BitwiseXor, {-1.0, 5.0}, "-6.00000000000000000000"},
    {"ceil(-2.5)", Keyword::Ceil, {-2.5}, "-2.00000000000000000000"},
    {"ceil(2.1)", Keyword::Ceil, {2.1}, "3.00000000000000000000"},
    {"cos(1)", Keyword::Cos, {1.0}, "0.54030230586813976501"},
    {"cos(1e22)", Keyword::Cos, {1e22}, "0.52321478539513899264"},
    {"cosh(1)", Keyword::Cosh, {1.0}, "1.54308063481524371241"},
    {"degrees(1)", Keyword::Degrees, {1.0}, "57.29577951308232286465"},
    {"degrees(pi)", Keyword::Degrees, {3.14159265358979323846}, "180.00000000000000000000"},
    {"div(7,2)", Keyword::Div, {7.0, 2.0}, "3.00000000000000000000"},
    {"div(-7,2)", Keyword::Div, {-7.0, 2.0}, "-3.00000000000000000000"},
    {"div(7.5,2.5)", Keyword::Div, {7.5, 2.5}, "3.00000000000000000000"},
    {"div(5,0)", Keyword::Div, {5.0, 0.0}, "-2147483648.00000000000000000000"},
    {"div(0,0)", Keyword::Div, {0.0, 0.0}, "-2147483648.00000000000000000000"},
    {"exp(1)", Keyword::Exp, {1.0}, "2.71828182845904509080"},
    {"exp(1000)", Keyword::Exp, {1000.0}, "inf"},
    {"exp(-1000)", Keyword::Exp, {-1000.0}, "0.00000000000000000000"},
    {"floor(-2.5)", Keyword::Floor, {-2.5}, "-3.00000000000000000000"},
    {"floor(-0.5)", Keyword::Floor, {-0.5}, "-1.00000000000000000000"},
    {"int(-2.7)", Keyword::Int, {-2.7}, "-2.00000000000000000000"},
    {"int(2.7)", Keyword::Int, {2.7}, "2.00000000000000000000"},
    {"int(-0.5)", Keyword::Int, {-0.5}, "0.00000000000000000000"},
    {"int(1e10)", Keyword::Int, {1e10}, "-2147483648.00000000000000000000"},
    {"int(-1e10)", Keyword::Int, {-1e10}, "-2147483648.00000000000000000000"},
    {"int(2147483647.5)", Keyword::Int, {2147483647.5}, "2147483647.00000000000000000000"},
    {"int(-2147483648.9)", Keyword::Int, {-2147483648.9}, "-2147483648.00000000000000000000"},
    {"int(2147483648)", Keyword::Int, {2147483648.0}, "-2147483648.00000000000000000000"},
    {"ln(10)", Keyword::Ln, {10.0}, "2.30258509299404590109"},
    {"ln(1e-320)", Keyword::Ln, {1e-320}, "-736.82724089097393971315"},
    {"log(1000)", Keyword::Log, {1000.0}, "3.00000000000000000000"},
    {"log(2)", Keyword::Log, {2.0}, "0.30102999566398119802"},
    {"max(3)", Keyword::Max, {3.0}, "3.00000000000000000000"},
    {"max(3,7,5)", Keyword::Max, {3.0, 7.0, 5.0}, "7.00000000000000000000"},
    {"min(3,-7,5)", Keyword::Min, {3.0, -7.0, 5.0}, "-7.00000000000000000000"},
    {"min(4)", Keyword::Min, {4.0}, "4.00000000000000000000"},
    {"mod(7,3)", Keyword::Mod, {7.0, 3.0}, "1.00000000000000000000"},
    {"mod(-7,3)", Keyword::Mod, {-7.0, 3.0}, "-1.00000000000000000000"},
    {"mod(7,-3)", Keyword::Mod, {7.0, -3.0}, "1.00000000000000000000"},
    {"mod(7.5,2)", Keyword::Mod, {7.5, 2.0}, "1.50000000000000000000"},
    {"mod(5,0)", Keyword::Mod, {5.0, 0.0}, "-nan"},
    {"mod(-0,1)", Keyword::Mod, {-0.0, 1.0}, "-0.00000000000000000000"},
    {"mod(1e300,3)", Keyword::Mod, {1e300, 3.0}, "0.00000000000000000000"},
    {"pow(2,0.5)", Keyword::Pow, {2.0, 0.5}, "1.41421356237309514547"},
    {"pow(-8,1/3)", Keyword::Pow, {-8.0, 1.0 / 3.0}, "-nan"},
    {"pow(0,-1)", Keyword::Pow, {0.0, -1.0}, "inf"},
    {"pow(0,1e-300)", Keyword::Pow, {0.0, 1e-300}, "0.00000000000000000000"},
    {"pow(1e-300,0)", Keyword::Pow, {1e-300, 0.0}, "1.00000000000000000000"},
    {"pow(1.5,2.5)", Keyword::Pow, {1.5, 2.5}, "2.75567596063107522752"},
    {"radians(180)", Keyword::Radians, {180.0}, "3.14159265358979311600"},
    {"radians(1)", Keyword::Radians, {1.0}, "0.01745329251994329547"},
    {"select(-1,10,20,30)", Keyword::Select, {-1.0, 10.0, 20.0, 30.0}, "10.00000000000000000000"},
    {"select(0,10,20,30)", Keyword::Select, {0.0, 10.0, 20.0, 30.0}, "20.00000000000000000000"},
    {"select(1,10,20,30)", Keyword::Select, {1.0, 10.0, 20.0, 30.0}, "30.00000000000000000000"},
    {"select(1,10,20)", Keyword::Select, {1.0, 10.0, 20.0}, "20.00000000000000000000"},
    {"select(-0.5,10,20)", Keyword::Select, {-0.5, 10.0, 20.0}, "10.00000000000000000000"},
    {"select(0,10,20)", Keyword::Select, {0.0, 10.0, 20.0}, "20.00000000000000000000"},
    {"sin(1)", Keyword::Sin, {1.0}, "0.84147098480789650488"},
    {"sinh(1)", Keyword::Sinh, {1.0}, "1.17520119364380137839"},
    {"sqrt(2)", Keyword::Sqrt, {2.0}, "1.41421356237309514547"},
    {"sqrt(-0)", Keyword::Sqrt, {-0.0}, "-0.00000000000000000000"},
    {"tan(1)", Keyword::Tan, {1.0}, "1.55740772465490229237"},
    {"tan(pi/2)", Keyword::Tan, {3.14159265358979323846 / 2}, "16331239353195370.00000000000000000000"},
    {"tanh(1)", Keyword::Tanh, {1.0}, "0.76159415595576485103"},
    {"asc(\"A\")", Keyword::Asc, {text("A")}, "65.00000000000000000000"},
    {"asc(\"\")", Keyword::Asc, {text("")}, "0.00000000000000000000"},
    {"asc(\"\\u00e9\")", Keyword::Asc, {text("\u00e9")}, "233.00000000000000000000"},
    {"strlen(\"hello\")", Keyword::Strlen, {text("hello")}, "5.00000000000000000000"},
    {"strlen(\"\\u00e9x\")", Keyword::Strlen, {text("\u00e9x")}, "2.00000000000000000000"},
    {"strlen(\"a\\tb\")", Keyword::Strlen, {text("a\tb")}, "3.00000000000000000000"},
    {"strlen(\"a\\u0000b\")", Keyword::Strlen, {text(std::string("a\0b", 3))}, "1.00000000000000000000"},
    {"strlen(\"\")", Keyword::Strlen, {text("")}, "0.00000000000000000000"},
    {"strcmp(\"a\",\"c\")", Keyword::Strcmp, {text("a"), text("c")}, "-2.00000000000000000000"},
    {"strcmp(\"c\",\"a\")", Keyword::Strcmp, {text("c"), text("a")}, "2.00000000000000000000"},
    {"strcmp(\"abc\",\"ab\")", Keyword::Strcmp, {text("abc"), text("ab")}, "99.00000000000000000000"},
    {"strcmp(\"ab\",\"abc\")", Keyword::Strcmp, {text("ab"), text("abc")}, "-99.00000000000000000000"},
    {"strcmp(\"ab\",\"ab\")", Keyword::Strcmp, {text("ab"), text("ab")}, "0.00000000000000000000"},
    {"strcmp(\"A\",\"a\")", Keyword::Strcmp, {text("A"), text("a")}, "-32.00000000000000000000"},
    {"strcmp(\"\",\"\")", Keyword::Strcmp, {text(""), text("")}, "0.00000000000000000000"},
    {"strcmp(\"\\u00e9\",\"e\")", Keyword::Strcmp, {text("\u00e9"), text("e")}, "132.00000000000000000000"},
    {"strcmp(\"a\\u0000b\",\"a\")",
     Keyword::Strcmp,
     {text(std::string("a\0b", 3)), text("a")},
     "0.00000000000000000000"},
    {"val(\"12.5abc\")", Keyword::Val, {text("12.5abc")}, "12.50000000000000000000"},
    {"val(\"  -3e2\")", Keyword::Val, {text("  -3e2")}, "-300.00000000000000000000"},
    {"val(\"abc\")", Keyword::Val, {text("abc")}, "0.00000000000000000000"},
    {"val(\"\")", Keyword::Val, {text("")}, "0.00000000000000000000"},
    {"val(\"0x1A\")", Keyword::Val, {text("0x1A")}, "26.00000000000000000000"},
    {"val(\".5\")", Keyword::Val, {text(".5")}, "0.50000000000000000000"},
    {"val(\"+.5e1x\")", Keyword::Val, {text("+.5e1x")}, "5.00000000000000000000"},
    {"val(\"1,5\")", Keyword::Val, {text("1,5")}, "1.00000000000000000000"},
    {"val(\"1e400\")", Keyword::Val, {text("1e400")}, "inf"},
    {"val(\"-inf\")", Keyword::Val, {text("-inf")}, "-inf"},
    {"val(\"nan\")", Keyword::Val, {text("nan")}, "nan"},
    {"val(\"\\u00e912\")", Keyword::Val, {text("\u00e912")}, "12.00000000000000000000"},
    {"val(\"1\\u00e92\")", Keyword::Val, {text("1\u00e92")}, "1.00000000000000000000"},
    {"vdot(<1,2,3>,<4,5,6>)", Keyword::Vdot, {vec(1, 2, 3), vec(4, 5, 6)}, "32.00000000000000000000"},
    {"vdot(<1,2>,<3,4>)", Keyword::Vdot, {vec2(1, 2), vec2(3, 4)}, "11.00000000000000000000"},
    {"vdot(2,<1,2,3>)", Keyword::Vdot, {2.0, vec(1, 2, 3)}, "12.00000000000000000000"},
    {"vdot(<0.1,0.2,0.3>,<0.4,0.5,0.6>)",
     Keyword::Vdot,
     {vec(0.1, 0.2, 0.3), vec(0.4, 0.5, 0.6)},
     "0.32000000000000000666"},
    {"vlength(<3,4>)", Keyword::Vlength, {vec2(3, 4)}, "5.00000000000000000000"},
    {"vlength(2)", Keyword::Vlength, {2.0}, "3.46410161513775438635"},
    {"vlength(x)", Keyword::Vlength, {vec(1, 0, 0)}, "1.00000000000000000000"},
    {"vlength(<1e200,0,0>)", Keyword::Vlength, {vec(1e200, 0, 0)}, "inf"},
    {"vlength(<0.3,-1.7,2.9>)", Keyword::Vlength, {vec(0.3, -1.7, 2.9)}, "3.37490740613724105046"},
};

const std::vector<Case> kVectorCases = {
    {"vrotate(<1,0,0>,<0,0,90>)",
     Keyword::Vrotate,
     {vec(1, 0, 0), vec(0, 0, 90)},
     "0.00000000000000006123,1.00000000000000000000,0.00000000000000000000"},
    {"vrotate(<1,2,3>,<30,45,60>)",
     Keyword::Vrotate,
     {vec(1, 2, 3), vec(30, 45, 60)},
     "1.42470354040689706210,2.93176053284575965918,1.83711730708738363305"},
    {"vrotate(<1,2,3>,<-10,200,33.3>)",
     Keyword::Vrotate,
     {vec(1, 2, 3), vec(-10, 200, 33.3)},
     "-2.89805729780978582610,1.07615761266944742758,-2.10787776953623184895"},
    {"vrotate(<1,2>,<0,0,90>)",
     Keyword::Vrotate,
     {vec2(1, 2), vec(0, 0, 90)},
     "-2.00000000000000000000,1.00000000000000022204,0.00000000000000000000"},
    {"vrotate(1,<90,0,0>)",
     Keyword::Vrotate,
     {1.0, vec(90, 0, 0)},
     "1.00000000000000000000,-0.99999999999999988898,1.00000000000000000000"},
    {"vrotate(<1,2,3>,90)",
     Keyword::Vrotate,
     {vec(1, 2, 3), 90.0},
     "3.00000000000000000000,2.00000000000000000000,-0.99999999999999988898"},
    {"vrotate(<-0,0,0>,<0,0,0>)",
     Keyword::Vrotate,
     {vec(-0.0, 0, 0), vec(0, 0, 0)},
     "0.00000000000000000000,0.00000000000000000000,0.00000000000000000000"},
    {"vrotate(<0.25,-4.5,7>,<123.4,-56.7,890.1>)",
     Keyword::Vrotate,
     {vec(0.25, -4.5, 7), vec(123.4, -56.7, 890.1)},
     "-5.82229649178968777790,4.43381642411584842023,-3.96921093908273725503"},
    {"vaxis_rotate(<1,0,0>,<0,0,1>,90)",
     Keyword::VaxisRotate,
     {vec(1, 0, 0), vec(0, 0, 1), 90.0},
     "0.00000000000000006123,1.00000000000000000000,0.00000000000000000000"},
    {"vaxis_rotate(<1,2,3>,<1,1,1>,45)",
     Keyword::VaxisRotate,
     {vec(1, 2, 3), vec(1, 1, 1), 45.0},
     "1.70114150927731544449,1.18350341907227396554,3.11535507165041014588"},
    {"vaxis_rotate(<1,2,3>,<0,2,0>,30)",
     Keyword::VaxisRotate,
     {vec(1, 2, 3), vec(0, 2, 0), 30.0},
     "2.36602540378443837454,2.00000000000000000000,2.09807621135331601181"},
    {"vaxis_rotate(<1,2,3>,<0,0,0>,30)",
     Keyword::VaxisRotate,
     {vec(1, 2, 3), vec(0, 0, 0), 30.0},
     "-nan,-nan,-nan"},
    {"vaxis_rotate(<1,2,3>,<1,-2,0.5>,-123.4)",
     Keyword::VaxisRotate,
     {vec(1, 2, 3), vec(1, -2, 0.5), -123.4},
     "1.55702711419899797463,0.69592121111112614784,-3.33036938395349224606"},
    {"vcross(<1,0,0>,<0,1,0>)",
     Keyword::Vcross,
     {vec(1, 0, 0), vec(0, 1, 0)},
     "0.00000000000000000000,0.00000000000000000000,1.00000000000000000000"},
    {"vcross(<1,2,3>,<4,5,6>)",
     Keyword::Vcross,
     {vec(1, 2, 3), vec(4, 5, 6)},
     "-3.00000000000000000000,6.00000000000000000000,-3.00000000000000000000"},
    {"vcross(<0.1,-0.2,0.3>,<7,8>)",
     Keyword::Vcross,
     {vec(0.1, -0.2, 0.3), vec2(7, 8)},
     "-2.39999999999999991118,2.10000000000000008882,2.20000000000000017764"},
    {"vnormalize(<3,4,0>)",
     Keyword::Vnormalize,
     {vec(3, 4, 0)},
     "0.60000000000000008882,0.80000000000000004441,0.00000000000000000000"},
    {"vnormalize(<0,0,0>)",
     Keyword::Vnormalize,
     {vec(0, 0, 0)},
     "0.00000000000000000000,0.00000000000000000000,0.00000000000000000000"},
    {"vnormalize(2)",
     Keyword::Vnormalize,
     {2.0},
     "0.57735026918962584208,0.57735026918962584208,0.57735026918962584208"},
    {"vnormalize(1e-200)", Keyword::Vnormalize, {1e-200}, "inf,inf,inf"},
    {"vnormalize(<1e-320,0,0>)", Keyword::Vnormalize, {vec(1e-320, 0, 0)}, "inf,-nan,-nan"},
    {"vnormalize(<0.3,-1.7,2.9>)",
     Keyword::Vnormalize,
     {vec(0.3, -1.7, 2.9)},
     "0.08889132764189396074,-0.50371752330406571740,0.85928283387164161589"},
};

const std::vector<Case> kStringCases = {
    {"str(3.14159,0,2)", Keyword::Str, {3.14159, 0.0, 2.0}, "3.14"},
    {"str(3.14159,0,-1)", Keyword::Str, {3.14159, 0.0, -1.0}, "3.141590"},
    {"str(3.14159,8,2)", Keyword::Str, {3.14159, 8.0, 2.0}, "    3.14"},
    {"str(3.14159,-8,2)", Keyword::Str, {3.14159, -8.0, 2.0}, "00003.14"},
    {"str(-3.14159,-8,2)", Keyword::Str, {-3.14159, -8.0, 2.0}, "-0003.14"},
    {"str(3.14159,-1,2)", Keyword::Str, {3.14159, -1.0, 2.0}, "3.14"},
    {"str(3.14159,0,0)", Keyword::Str, {3.14159, 0.0, 0.0}, "3"},
    {"str(2.5,0,0)", Keyword::Str, {2.5, 0.0, 0.0}, "2"},
    {"str(3.5,0,0)", Keyword::Str, {3.5, 0.0, 0.0}, "4"},
    {"str(0.5,0,0)", Keyword::Str, {0.5, 0.0, 0.0}, "0"},
    {"str(-0.4,0,0)", Keyword::Str, {-0.4, 0.0, 0.0}, "-0"},
    {"str(-0.0001,0,2)", Keyword::Str, {-0.0001, 0.0, 2.0}, "-0.00"},
    {"str(-0,0,2)", Keyword::Str, {-0.0, 0.0, 2.0}, "-0.00"},
    {"str(123,3.9,1.9)", Keyword::Str, {123.0, 3.9, 1.9}, "123.0"},
    {"str(5,-3.5,-0.5)", Keyword::Str, {5.0, -3.5, -0.5}, "005"},
    {"str(5,2,-2)", Keyword::Str, {5.0, 2.0, -2.0}, "5.000000"},
    {"str(7,-10,0)", Keyword::Str, {7.0, -10.0, 0.0}, "0000000007"},
    {"str(-7,-10,3)", Keyword::Str, {-7.0, -10.0, 3.0}, "-00007.000"},
    {"str(12345.678,2,1)", Keyword::Str, {12345.678, 2.0, 1.0}, "12345.7"},
    {"str(123456789.123,-20,3)", Keyword::Str, {123456789.123, -20.0, 3.0}, "0000000123456789.123"},
    {"str(1e20,0,0)", Keyword::Str, {1e20, 0.0, 0.0}, "100000000000000000000"},
    {"str(0.000001234,0,10)", Keyword::Str, {0.000001234, 0.0, 10.0}, "0.0000012340"},
    {"str(1e-300,0,-1)", Keyword::Str, {1e-300, 0.0, -1.0}, "0.000000"},
    {"str(1/3,0,30)", Keyword::Str, {1.0 / 3.0, 0.0, 30.0}, "0.333333333333333314829616256247"},
    {"str(1/3,0,300)",
     Keyword::Str,
     {1.0 / 3.0, 0.0, 300.0},
     "0.333333333333333314829616256247390992939472198486328125"},
    {"str(1/3,0,1000)",
     Keyword::Str,
     {1.0 / 3.0, 0.0, 1000.0},
     "0.333333333333333314829616256247390992939472198486328125"},
    {"str(1,0,1e9)", Keyword::Str, {1.0, 0.0, 1e9}, "1"},
    {"str(1,0,253)", Keyword::Str, {1.0, 0.0, 253.0}, "1"},
    {"str(-1,0,252)", Keyword::Str, {-1.0, 0.0, 252.0}, "-1"},
    {"str(1e300,0,2)", Keyword::Str, {1e300, 0.0, 2.0}, "1e+300"},
    {"str(1e255,0,0)", Keyword::Str, {1e255, 0.0, 0.0}, "1e+255"},
    {"str(-1e254,0,0)", Keyword::Str, {-1e254, 0.0, 0.0}, "-1e+254"},
    {"str(1e-320,0,2000)", Keyword::Str, {1e-320, 0.0, 2000.0}, "<invalid>"},
    {"str(7,300,0)", Keyword::Str, {7.0, 300.0, 0.0}, "<invalid>"},
    {"str(1,255,0)", Keyword::Str, {1.0, 255.0, 0.0}, "<invalid>"},
    {"str(1,1e9,0)", Keyword::Str, {1.0, 1e9, 0.0}, "<invalid>"},
    {"str(1,-1e10,0)", Keyword::Str, {1.0, -1e10, 0.0}, "<invalid>"},
    {"str(val(\"nan\"),8,2)", Keyword::Str, {notANumber(), 8.0, 2.0}, "     nan"},
    {"str(val(\"-inf\"),-8,2)", Keyword::Str, {-infinity(), -8.0, 2.0}, "    -inf"},
    {"str(val(\"inf\"),0,-1)", Keyword::Str, {infinity(), 0.0, -1.0}, "inf"},
    {"vstr(3,<1,2,3>,\", \",0,1)", Keyword::Vstr, {3.0, vec(1, 2, 3), text(", "), 0.0, 1.0}, "1.0, 2.0, 3.0"},
    {"vstr(5,<1,2,3>,\",\",0,1)",
     Keyword::Vstr,
     {5.0, vec(1, 2, 3), text(","), 0.0, 1.0},
     "1.0,2.0,3.0,0.0,0.0"},
    {"vstr(1,<1,2,3>,\",\",0,1)", Keyword::Vstr, {1.0, vec(1, 2, 3), text(","), 0.0, 1.0}, "1.0,2.0"},
    {"vstr(9,<1,2,3,4,5>,\",\",0,1)",
     Keyword::Vstr,
     {9.0, vec5(1, 2, 3, 4, 5), text(","), 0.0, 1.0},
     "1.0,2.0,3.0,4.0,5.0"},
    {"vstr(2.9,<1,2,3>,\",\",0,1)", Keyword::Vstr, {2.9, vec(1, 2, 3), text(","), 0.0, 1.0}, "1.0,2.0"},
    {"vstr(2,5,\",\",0,1)", Keyword::Vstr, {2.0, 5.0, text(","), 0.0, 1.0}, "5.0,0.0"},
    {"vstr(5,5,\",\",0,1)", Keyword::Vstr, {5.0, 5.0, text(","), 0.0, 1.0}, "5.0,0.0,0.0,0.0,0.0"},
    {"vstr(4,<1,2>,\",\",0,1)", Keyword::Vstr, {4.0, vec2(1, 2), text(","), 0.0, 1.0}, "1.0,2.0,0.0,0.0"},
    {"vstr(3,<1,2,3,4>,\",\",0,1)",
     Keyword::Vstr,
     {3.0, vec4(1, 2, 3, 4), text(","), 0.0, 1.0},
     "1.0,2.0,3.0"},
    {"vstr(5,<1,2,3,4>,\",\",0,1)",
     Keyword::Vstr,
     {5.0, vec4(1, 2, 3, 4), text(","), 0.0, 1.0},
     "1.0,2.0,3.0,4.0,0.0"},
    {"vstr(3,<1,2,3>,\"\",-4,-1)",
     Keyword::Vstr,
     {3.0, vec(1, 2, 3), text(""), -4.0, -1.0},
     "1.0000002.0000003.000000"},
    {"vstr(3,<1,2,3>,\"|\",4,0)", Keyword::Vstr, {3.0, vec(1, 2, 3), text("|"), 4.0, 0.0}, "   1|   2|   3"},
    {"vstr(3,<-1.5,0.25,1e6>,\" / \",-9,3)",
     Keyword::Vstr,
     {3.0, vec(-1.5, 0.25, 1e6), text(" / "), -9.0, 3.0},
     "-0001.500 / 00000.250 / 1000000.000"},
    {"vstr(5,Gray50All,\",\",0,1)",
     Keyword::Vstr,
     {5.0, rgbft(0.5, 0.5, 0.5, 0.5, 0.5), text(","), 0.0, 1.0},
     "0.5,0.5,0.5,0.5,0.5"},
    {"vstr(5,ColorRgb,\",\",0,1)",
     Keyword::Vstr,
     {5.0, rgbft(1, 2, 3, 0, 0), text(","), 0.0, 1.0},
     "1.0,2.0,3.0,0.0,0.0"},
    {"concat(\"a\")", Keyword::Concat, {text("a")}, "a"},
    {"concat(\"a\",\"b\",\"c\")", Keyword::Concat, {text("a"), text("b"), text("c")}, "abc"},
    {"concat(\"a\\u0000b\",\"cd\")", Keyword::Concat, {text(std::string("a\0b", 3)), text("cd")}, "acd"},
    {"chr(65)", Keyword::Chr, {65.0}, "A"},
    {"chr(65.9)", Keyword::Chr, {65.9}, "A"},
    {"chr(0)", Keyword::Chr, {0.0}, ""},
    {"substr(\"hello\",2,3)", Keyword::Substr, {text("hello"), 2.0, 3.0}, "ell"},
    {"substr(\"hello\",1,5)", Keyword::Substr, {text("hello"), 1.0, 5.0}, "hello"},
    {"substr(\"hello\",6,0)", Keyword::Substr, {text("hello"), 6.0, 0.0}, ""},
    {"substr(\"hello\",5,1)", Keyword::Substr, {text("hello"), 5.0, 1.0}, "o"},
    {"substr(\"hello\",2.9,2.9)", Keyword::Substr, {text("hello"), 2.9, 2.9}, "el"},
    {"substr(\"hello\",0,1)", Keyword::Substr, {text("hello"), 0.0, 1.0}, ""},
    {"substr(\"hello\",0,6)", Keyword::Substr, {text("hello"), 0.0, 6.0}, ""},
    {"substr(\"\",1,0)", Keyword::Substr, {text(""), 1.0, 0.0}, ""},
    {"strupr(\"Hello, World! 09 az AZ\")",
     Keyword::Strupr,
     {text("Hello, World! 09 az AZ")},
     "HELLO, WORLD! 09 AZ AZ"},
    {"strlwr(\"Hello, World! 09 az AZ\")",
     Keyword::Strlwr,
     {text("Hello, World! 09 az AZ")},
     "hello, world! 09 az az"},
    {"datetime(0)", Keyword::Datetime, {0.0}, "2000-01-01 00:00:00Z"},
    {"datetime(0.5)", Keyword::Datetime, {0.5}, "2000-01-01 12:00:00Z"},
    {"datetime(-1)", Keyword::Datetime, {-1.0}, "1999-12-31 00:00:00Z"},
    {"datetime(1.5/86400)", Keyword::Datetime, {1.5 / 86400}, "2000-01-01 00:00:02Z"},
    {"datetime(0.49999/86400)", Keyword::Datetime, {0.49999 / 86400}, "2000-01-01 00:00:00Z"},
    {"datetime(-0.5/86400)", Keyword::Datetime, {-0.5 / 86400}, "2000-01-01 00:00:00Z"},
    {"datetime(8000.123456)", Keyword::Datetime, {8000.123456}, "2021-11-26 02:57:47Z"},
    {"datetime(-10958)", Keyword::Datetime, {-10958.0}, "1969-12-31 00:00:00Z"},
    {"datetime(-10957)", Keyword::Datetime, {-10957.0}, "1970-01-01 00:00:00Z"},
    {"datetime(1e6)", Keyword::Datetime, {1e6}, "4737-11-28 00:00:00Z"},
    {"datetime(-219145)", Keyword::Datetime, {-219145.0}, "1400-01-01 00:00:00Z"},
    {"datetime(2921939.99999)", Keyword::Datetime, {2921939.99999}, "9999-12-31 23:59:59Z"},
    {"datetime(2921938.999)", Keyword::Datetime, {2921938.999}, "9999-12-30 23:58:34Z"},
    {"datetime(-73048.75)", Keyword::Datetime, {-73048.75}, "1799-12-31 06:00:00Z"},
    {"datetime(0,\"%A %d %B %Y %j %U %p %I %y %a %b %c\")",
     Keyword::Datetime,
     {0.0, text("%A %d %B %Y %j %U %p %I %y %a %b %c")},
     "Saturday 01 January 2000 001 00 AM 12 00 Sat Jan Sat Jan  1 00:00:00 2000"},
    {"datetime(0,\"%x %X %Z %z %e %D %T %u %w %G %V %%\")",
     Keyword::Datetime,
     {0.0, text("%x %X %Z %z %e %D %T %u %w %G %V %%")},
     "01/01/00 00:00:00    1 01/01/00 00:00:00 6 6 1999 52 %"},
    {"datetime(0,\"%C %g %h %k %l %P %r %R\")",
     Keyword::Datetime,
     {0.0, text("%C %g %h %k %l %P %r %R")},
     "20 99 Jan  0 12 am 12:00:00 AM 00:00"},
    {"datetime(12345.678,\"%A %j %U %W %V %G %u %w\")",
     Keyword::Datetime,
     {12345.678, text("%A %j %U %W %V %G %u %w")},
     "Wednesday 292 42 42 42 2033 3 3"},
    {"datetime(-200000.3,\"%F %T %A %j\")",
     Keyword::Datetime,
     {-200000.3, text("%F %T %A %j")},
     "1452-06-01 16:48:00 Tuesday 153"},
    {"datetime(2921000.9,\"%F %T %A %j\")",
     Keyword::Datetime,
     {2921000.9, text("%F %T %A %j")},
     "9997-06-05 21:36:00 Thursday 156"},
    {"datetime(0,\"%Q\")", Keyword::Datetime, {0.0, text("%Q")}, "%Q"},
    {"datetime(0,\"abc\")", Keyword::Datetime, {0.0, text("abc")}, "abc"},
    {"datetime(0,\"%5Y\")", Keyword::Datetime, {0.0, text("%5Y")}, "02000"},
    {"datetime(0,\"x\\\\ty\")", Keyword::Datetime, {0.0, text("x\\ty")}, "x\ty"},
    {"datetime(0,\"x\\\\\\\\\")", Keyword::Datetime, {0.0, text("x\\\\")}, "x\\"},
    {"datetime(0,\"x\\\\u0041\")", Keyword::Datetime, {0.0, text("x\\u0041")}, "xA"},
    {"datetime(0,\"\\u00e9\")", Keyword::Datetime, {0.0, text("\u00e9")}, " "},
};

TEST(BuiltinResults, FloatFunctionsMatchPovray) {
    for (const Case& c : kFloatCases) {
        const Value result = call(c.keyword, c.arguments);
        ASSERT_TRUE(result.isFloat()) << c.povray;
        EXPECT_EQ(fixed(result.number()), c.expected) << c.povray;
    }
}

TEST(BuiltinResults, VectorFunctionsMatchPovray) {
    for (const Case& c : kVectorCases) {
        const Value result = call(c.keyword, c.arguments);
        ASSERT_TRUE(result.isVector()) << c.povray;
        EXPECT_EQ(result.vector().size, 3) << c.povray;
        EXPECT_EQ(fixed(result.vector()), c.expected) << c.povray;
    }
}

TEST(BuiltinResults, StringFunctionsMatchPovray) {
    for (const Case& c : kStringCases) {
        const Value result = call(c.keyword, c.arguments);
        ASSERT_TRUE(result.isString()) << c.povray;
        EXPECT_EQ(result.string(), c.expected) << c.povray;
    }
}

// Outputs too long for the table: povray's str formats with %f up to 254 characters.
TEST(BuiltinResults, StrKeepsFixedNotationUpTo254Characters) {
    // str(1e250, 0, 0): 1e250 is a little below 10^250, so 250 digits.
    const std::string big = call(Keyword::Str, {1e250, 0.0, 0.0}).string();
    EXPECT_EQ(big.size(), 250u);
    EXPECT_EQ(big.substr(0, 30), "999999999999999921096833083214");
    EXPECT_EQ(big.substr(220), "554695972153397552576515276800");
    // str(1, 254, 0) and str(1, -254, 0): 253 spaces or zeros, then "1".
    EXPECT_EQ(call(Keyword::Str, {1.0, 254.0, 0.0}).string(), std::string(253, ' ') + "1");
    EXPECT_EQ(call(Keyword::Str, {1.0, -254.0, 0.0}).string(), std::string(253, '0') + "1");
}

TEST(BuiltinResults, VstrHasNoLengthFallback) {
    // strlen(vstr(3, 1e300, ",", 0, 1)) is 311: 303 characters of 1e300, then ",0.0" twice; substr of it
    // from 1 for 20 is "10000000000000000525", from 300 for 12 is "60.0,0.0,0.0".
    const std::string formatted = call(Keyword::Vstr, {3.0, 1e300, text(","), 0.0, 1.0}).string();
    EXPECT_EQ(formatted.size(), 311u);
    EXPECT_EQ(formatted.substr(0, 20), "10000000000000000525");
    EXPECT_EQ(formatted.substr(299, 12), "60.0,0.0,0.0");
    // strlen(vstr(2, <1e300, 1e300>, ",", 0, 1)) is 607.
    EXPECT_EQ(call(Keyword::Vstr, {2.0, vec2(1e300, 1e300), text(","), 0.0, 1.0}).string().size(), 607u);
}

TEST(BuiltinResults, DatetimeLengthLimits) {
    std::string years;
    for (int i = 0; i < 49; ++i) years += "%Y";
    // povray: strlen(datetime(0, 49 x "%Y")) is 196, with "abc" after it 199.
    EXPECT_EQ(call(Keyword::Datetime, {0.0, text(years)}).string().size(), 196u);
    EXPECT_EQ(call(Keyword::Datetime, {0.0, text(years + "abc")}).string().size(), 199u);
    EXPECT_EQ(call(Keyword::Datetime, {0.0, text(std::string(199, 'a'))}).string().size(), 199u);
    // ... and 200 characters of result is an error, as is a format of more than 200 characters.
    EXPECT_NE(callError(Keyword::Datetime, {0.0, text(years + "abcd")}).find("datetime: "),
              std::string::npos);
    EXPECT_NE(callError(Keyword::Datetime, {0.0, text(std::string(200, 'a'))}).find("199"),
              std::string::npos);
    EXPECT_NE(callError(Keyword::Datetime, {0.0, text(std::string(201, 'a'))}).find("longer than 200"),
              std::string::npos);
}

// ---------------------------------------------------------------------------------------------------
// rand and seed

// povray: seed(0), seed(42), seed(-5), seed(1e12), seed(123), seed(1595832142), seed(7.9), then five
// rounds of rand on each, printed with str(x, 0, 20).
TEST(BuiltinRandom, SequencesMatchPovray) {
    BuiltinContext context;
    const std::vector<double> seeds = {0, 42, -5, 1e12, 123, 1595832142, 7.9};
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        EXPECT_EQ(call(Keyword::Seed, {seeds[i]}, context).number(), double(i));  // streams count from 0
    }
    const char* expected[5][7] = {
        {"0.00000287429429657624", "0.72358291124077112055", "0.89005287012319378448",
         "0.50000287441071189498", "0.90477298221196345018", "1.00000000000000000000",
         "0.95393288064606784893"},
        {"0.46656368450880136844", "0.32997925959759838443", "0.36377611601813142350",
         "0.96656368462521669027", "0.99513786891362110421", "0.57801287355320829509",
         "0.61046628039573935798"},
        {"0.24907022883395438240", "0.75576167035749219902", "0.16494029531370388297",
         "0.74907022895036967647", "0.51866659301302087126", "0.44600617081066734615",
         "0.16685213571573889735"},
        {"0.96587604213642797024", "0.37982228546864871266", "0.91659672742630282638",
         "0.46587604202001264841", "0.17814718353984579369", "0.83224424226960269646",
         "0.03486708249777254603"},
        {"0.63650403303012814682", "0.25355929677690364210", "0.99161650170376913760",
         "0.13650403291371279724", "0.30073730561433764663", "0.95602017919440296367",
         "0.73934657702672912372"},
    };
    for (int round = 0; round < 5; ++round) {
        for (std::size_t stream = 0; stream < seeds.size(); ++stream) {
            EXPECT_EQ(fixed(call(Keyword::Rand, {double(stream)}, context).number()), expected[round][stream])
                << "round " << round << ", seed " << seeds[stream];
        }
    }
    // povray: a second seed(42) starts a stream of its own (number 7, from the start), and rand(1.9) takes
    // stream 1 (seed 42's sixth value).
    EXPECT_EQ(call(Keyword::Seed, {42.0}, context).number(), 7.0);
    EXPECT_EQ(fixed(call(Keyword::Rand, {7.0}, context).number()), "0.72358291124077112055");
    EXPECT_EQ(fixed(call(Keyword::Rand, {1.9}, context).number()), "0.97875924710621109437");
    EXPECT_EQ(fixed(call(Keyword::Rand, {7.0}, context).number()), "0.32997925959759838443");
}

TEST(BuiltinRandom, UnknownStreamIsAnError) {
    // povray: "Illegal random number generator." for rand(0) before any seed, rand(-1), and one past the
    // last.
    BuiltinContext context;
    EXPECT_NE(callError(Keyword::Rand, {0.0}, context).find("rand: no random stream 0"), std::string::npos);
    call(Keyword::Seed, {1.0}, context);
    EXPECT_NO_THROW(call(Keyword::Rand, {0.0}, context));
    EXPECT_NE(callError(Keyword::Rand, {1.0}, context).find("rand: "), std::string::npos);
    EXPECT_NE(callError(Keyword::Rand, {-1.0}, context).find("rand: "), std::string::npos);
}

// ---------------------------------------------------------------------------------------------------
// Errors and warnings

struct ErrorCase {
    const char* povray;  // the SDL expression, and povray's message for it
    Keyword keyword;
    std::vector<Value> arguments;
    const char* message;  // our message contains this
};

TEST(BuiltinErrors, DomainErrorsAsPovray) {
    const std::vector<ErrorCase> cases = {
        {"sqrt(-1): sqrt of negative number -1.000000",
         Keyword::Sqrt,
         {-1.0},
         "sqrt: argument must not be negative"},
        {"ln(0): ln of negative number 0.000000", Keyword::Ln, {0.0}, "ln: argument must be positive"},
        {"ln(-1)", Keyword::Ln, {-1.0}, "ln: argument must be positive"},
        {"log(0): log of negative number 0.000000", Keyword::Log, {0.0}, "log: argument must be positive"},
        {"log(-1)", Keyword::Log, {-1.0}, "log: argument must be positive"},
        {"atan2(0,0): Domain error in atan2!", Keyword::Atan2, {0.0, 0.0}, "atan2: both arguments are zero"},
        {"atan2(0.9e-10,0)", Keyword::Atan2, {0.9e-10, 0.0}, "atan2: both arguments are zero"},
        {"atan2(0,1e-10)", Keyword::Atan2, {0.0, 1e-10}, "atan2: both arguments are zero"},
        {"pow(0,0): Domain error.", Keyword::Pow, {0.0, 0.0}, "pow: 0 to the power 0"},
        {"chr(-1): Value -1 cannot be used in chr(...).",
         Keyword::Chr,
         {-1.0},
         "chr: -1 is not a character code"},
        {"chr(65536)", Keyword::Chr, {65536.0}, "chr: 65536 is not a character code"},
        {"substr(\"hello\",1,6): Illegal parameters in substr.",
         Keyword::Substr,
         {text("hello"), 1.0, 6.0},
         "substr: start 1 and length 6 go past the end of a string of 5 characters"},
        {"substr(\"hello\",7,0)", Keyword::Substr, {text("hello"), 7.0, 0.0}, "substr: start 7"},
        {"substr(\"hello\",0,7)", Keyword::Substr, {text("hello"), 0.0, 7.0}, "substr: start 0"},
        {"substr(\"hello\",-1,1)",
         Keyword::Substr,
         {text("hello"), -1.0, 1.0},
         "substr: the start and the length"},
        {"substr(\"hello\",2,-1)",
         Keyword::Substr,
         {text("hello"), 2.0, -1.0},
         "substr: the start and the length"},
        {"datetime(0,\"\"): Empty format string.",
         Keyword::Datetime,
         {0.0, text("")},
         "datetime: the format string is empty"},
        {"datetime(0,\"%Z\"): Invalid formatting code in format string, or resulting string too long.",
         Keyword::Datetime,
         {0.0, text("%Z")},
         "datetime: the format gives no text"},
        {"datetime(0,\"%z\")", Keyword::Datetime, {0.0, text("%z")}, "datetime: the format gives no text"},
        {"datetime(-219145.5): Year is out of valid range: 1400..9999",
         Keyword::Datetime,
         {-219145.5},
         "datetime: the date is outside the years 1400 to 9999"},
        {"datetime(2921940)", Keyword::Datetime, {2921940.0}, "datetime: the date is outside"},
        {"datetime(-1e9)", Keyword::Datetime, {-1e9}, "datetime: the date is outside"},
        {"datetime(0,\"x\\\\\"): Illegal escape sequence in string.",
         Keyword::Datetime,
         {0.0, text("x\\")},
         "datetime: the formatted text ends in a backslash"},
        {"datetime(0,\"x\\\\q\")",
         Keyword::Datetime,
         {0.0, text("x\\q")},
         "datetime: the formatted text has an unknown escape \\q"},
        {"datetime(0,\"\\\\\\\"\")", Keyword::Datetime, {0.0, text("\\\"")}, "unknown escape \\\""},
        {"datetime(0,\"\\\\u12\"): Unexpected end of escape sequence in text string.",
         Keyword::Datetime,
         {0.0, text("\\u12")},
         "datetime: the formatted text ends inside a \\u escape"},
        {"datetime(0,\"ab\\\\u123\")",
         Keyword::Datetime,
         {0.0, text("ab\\u123")},
         "ends inside a \\u escape"},
    };
    for (const ErrorCase& c : cases) {
        EXPECT_NE(callError(c.keyword, c.arguments).find(c.message), std::string::npos) << c.povray;
    }
}

TEST(BuiltinErrors, ArgumentKindsAsPovray) {
    const std::vector<ErrorCase> cases = {
        {"abs(<1,2,3>): Float expected but vector or color expression found.",
         Keyword::Abs,
         {vec(1, 2, 3)},
         "abs: argument 1 must be a float, not a 3-d vector"},
        {"max(1,<1,2,3>)",
         Keyword::Max,
         {1.0, vec(1, 2, 3)},
         "max: argument 2 must be a float, not a 3-d vector"},
        {"select(<1,2,3>,1,2)",
         Keyword::Select,
         {vec(1, 2, 3), 1.0, 2.0},
         "select: argument 1 must be a float"},
        {"vdot(<1,2,3>,<4,5,6,7>): Vector expected but color expression found.",
         Keyword::Vdot,
         {vec(1, 2, 3), vec4(4, 5, 6, 7)},
         "vdot: argument 2 must be a 2-d or 3-d vector, not a 4-d vector"},
        {"vlength(<1,2,3,4,5>)", Keyword::Vlength, {vec5(1, 2, 3, 4, 5)}, "not a 5-d vector"},
        {"vdot(C, x) with C = rgb <1,2,3>",
         Keyword::Vdot,
         {rgbft(1, 2, 3, 0, 0), vec(1, 0, 0)},
         "vdot: argument 1 must be a 2-d or 3-d vector, not a color"},
        {"strlen(3): Expected 'string expression'",
         Keyword::Strlen,
         {3.0},
         "strlen: argument 1 must be a string, not a float"},
        {"concat(\"a\",1)", Keyword::Concat, {text("a"), 1.0}, "concat: argument 2 must be a string"},
        {"vlength(\"a\"): Expected 'numeric expression'", Keyword::Vlength, {text("a")}, "not a string"},
        {"vstr(3,\"a\",\",\",0,0)",
         Keyword::Vstr,
         {3.0, text("a"), text(","), 0.0, 0.0},
         "vstr: argument 2 must be a float, vector or color, not a string"},
    };
    for (const ErrorCase& c : cases) {
        EXPECT_NE(callError(c.keyword, c.arguments).find(c.message), std::string::npos) << c.povray;
    }
}

TEST(BuiltinErrors, ArgumentCounts) {
    // povray: min() is "Expected 'numeric expression', ) found instead".
    EXPECT_EQ(callError(Keyword::Min, {}), "min: expects at least 1 argument, got 0");
    EXPECT_EQ(callError(Keyword::Select, {1.0, 2.0}), "select: expects 3 or 4 arguments, got 2");
    EXPECT_EQ(callError(Keyword::Sqrt, {1.0, 2.0}), "sqrt: expects 1 argument, got 2");
    EXPECT_EQ(callError(Keyword::Str, {1.0}), "str: expects 3 arguments, got 1");
    EXPECT_EQ(callError(Keyword::Datetime, {}), "datetime: expects 1 or 2 arguments, got 0");
    EXPECT_EQ(callError(Keyword::Pi, {1.0}), "pi takes no arguments");
    EXPECT_EQ(callError(Keyword::Sphere, {}), "'sphere' is not a built-in function");
}

TEST(BuiltinErrors, ErrorsAreAtTheCallsLocation) {
    BuiltinContext context;
    try {
        callBuiltin(Keyword::Sqrt, {-1.0}, SourceLocation{3, 14, 15}, context);
        FAIL() << "no error";
    } catch (const SceneError& error) {
        EXPECT_EQ(error.location().file, 3u);
        EXPECT_EQ(error.location().line, 14u);
        EXPECT_EQ(error.location().column, 15u);
    }
}

// povray warns (and goes on) for these; the other calls here give no warning.
TEST(BuiltinWarnings, WherePovrayWarns) {
    const auto warningsOf = [](Keyword keyword, const std::vector<Value>& arguments) {
        BuiltinContext context;
        call(keyword, arguments, context);
        return context.warnings;
    };
    // "Domain error in acos." / "Domain error in asin.", and the argument is clamped (see the table).
    ASSERT_EQ(warningsOf(Keyword::Acos, {2.0}).size(), 1u);
    EXPECT_EQ(warningsOf(Keyword::Acos, {2.0})[0].message, "acos: argument 2 is outside [-1, 1]; using 1");
    EXPECT_EQ(warningsOf(Keyword::Acos, {2.0})[0].severity, Severity::Warning);
    EXPECT_EQ(warningsOf(Keyword::Asin, {-3.0}).size(), 1u);
    EXPECT_TRUE(warningsOf(Keyword::Acos, {1.0}).empty());
    // "Possible Parse Error: Normalizing zero-length vector."
    ASSERT_EQ(warningsOf(Keyword::Vnormalize, {vec(0, 0, 0)}).size(), 1u);
    EXPECT_TRUE(warningsOf(Keyword::Vnormalize, {vec(1, 0, 0)}).empty());
    // "Non-ASCII charcater in string, strupr may not work as expected."; asc(strupr("\u00e9")) is 233.
    BuiltinContext context;
    EXPECT_EQ(call(Keyword::Strupr, {text("a\u00e9")}, context).string(), "A\u00e9");
    EXPECT_EQ(context.warnings.size(), 1u);
    EXPECT_EQ(call(Keyword::Strlwr, {text("A\u00c9")}, context).string(), "a\u00c9");
    EXPECT_EQ(context.warnings.size(), 2u);
    EXPECT_TRUE(warningsOf(Keyword::Strupr, {text("abc")}).empty());
}

// ---------------------------------------------------------------------------------------------------
// Constants, the context, the table

TEST(BuiltinConstants, Values) {
    EXPECT_EQ(fixed(call(Keyword::Pi, {}).number()), "3.14159265358979311600");  // str(pi, 0, 20)
    // tau is reserved from POV-Ray 3.7.1 on, so povray 3.7.0 cannot confirm it; 3.7.1 defines it as 2 pi.
    EXPECT_EQ(call(Keyword::Tau, {}).number(), 2 * call(Keyword::Pi, {}).number());
    // povray: true + yes + on is 3, false + no + off is 0.
    for (Keyword k : {Keyword::True, Keyword::Yes, Keyword::On}) EXPECT_EQ(call(k, {}).number(), 1.0);
    for (Keyword k : {Keyword::False, Keyword::No, Keyword::Off}) EXPECT_EQ(call(k, {}).number(), 0.0);
    // povray: vstr(5, ...) of x, u, v, t is 1,0,0,0,0 / 1,0,0,0,0 / 0,1,0,0,0 / 0,0,0,1,0, and vlength(t) is
    // rejected as a colour expression, so t has four components; u and v add to <0,0,0> as 2-d vectors.
    const auto vectorOf = [](Keyword k) { return call(k, {}).vector(); };
    EXPECT_EQ(fixed(vectorOf(Keyword::X)), fixed(vec(1, 0, 0).vector()));
    EXPECT_EQ(fixed(vectorOf(Keyword::Y)), fixed(vec(0, 1, 0).vector()));
    EXPECT_EQ(fixed(vectorOf(Keyword::Z)), fixed(vec(0, 0, 1).vector()));
    EXPECT_EQ(vectorOf(Keyword::X).size, 3);
    EXPECT_EQ(vectorOf(Keyword::U).size, 2);
    EXPECT_EQ(vectorOf(Keyword::U)[0], 1.0);
    EXPECT_EQ(vectorOf(Keyword::V).size, 2);
    EXPECT_EQ(vectorOf(Keyword::V)[1], 1.0);
    EXPECT_EQ(vectorOf(Keyword::T).size, 4);
    EXPECT_EQ(vectorOf(Keyword::T)[3], 1.0);
}

TEST(BuiltinContext, NowComesFromTheContext) {
    BuiltinContext context;
    context.now = [] { return 1234.5; };
    EXPECT_EQ(call(Keyword::Now, {}, context).number(), 1234.5);
    // The default reads the clock. povray printed 9844.16 for `now` when this test was written (2026-12-14
    // UTC); any date from 2024 on is after day 8766.
    EXPECT_GT(BuiltinContext::defaultNow(), 8766.0);
    EXPECT_LT(BuiltinContext::defaultNow(), 40000.0);
}

TEST(BuiltinContext, FileExistsAsksTheContextWithNonAsciiAsSpaces) {
    BuiltinContext context;
    std::vector<std::string> asked;
    context.fileExists = [&](const std::string& name) {
        asked.push_back(name);
        return name == "found.txt";
    };
    EXPECT_EQ(call(Keyword::FileExists, {text("found.txt")}, context).number(), 1.0);
    EXPECT_EQ(call(Keyword::FileExists, {text("missing")}, context).number(), 0.0);
    EXPECT_EQ(call(Keyword::FileExists, {text("a\u00e9b")}, context).number(), 0.0);
    EXPECT_EQ(asked.back(), "a b");
}

TEST(BuiltinContext, DefaultFileExistsWantsARegularFile) {
    // povray: file_exists is 1 for a file, 0 for a folder and for a name without its extension.
    const auto folder = std::filesystem::temp_directory_path() / "povtrace_builtins_test";
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "foo.txt") << "x";
    EXPECT_TRUE(BuiltinContext::defaultFileExists((folder / "foo.txt").string()));
    EXPECT_FALSE(BuiltinContext::defaultFileExists((folder / "foo").string()));
    EXPECT_FALSE(BuiltinContext::defaultFileExists(folder.string()));
    std::filesystem::remove_all(folder);
}

TEST(BuiltinTable, Signatures) {
    const BuiltinSignature* select = findBuiltin(Keyword::Select);
    ASSERT_NE(select, nullptr);
    EXPECT_TRUE(select->parenthesized);
    EXPECT_FALSE(select->acceptsCount(2));
    EXPECT_TRUE(select->acceptsCount(3));
    EXPECT_TRUE(select->acceptsCount(4));
    EXPECT_FALSE(select->acceptsCount(5));

    const BuiltinSignature* concat = findBuiltin(Keyword::Concat);
    ASSERT_NE(concat, nullptr);
    EXPECT_FALSE(concat->acceptsCount(0));
    EXPECT_TRUE(concat->acceptsCount(9));
    EXPECT_EQ(concat->argumentKind(8), ArgumentKind::String);

    const BuiltinSignature* vstr = findBuiltin(Keyword::Vstr);
    ASSERT_NE(vstr, nullptr);
    EXPECT_EQ(vstr->argumentKind(0), ArgumentKind::Float);
    EXPECT_EQ(vstr->argumentKind(1), ArgumentKind::Any);
    EXPECT_EQ(vstr->argumentKind(2), ArgumentKind::String);

    const BuiltinSignature* datetime = findBuiltin(Keyword::Datetime);
    ASSERT_NE(datetime, nullptr);
    EXPECT_EQ(datetime->argumentKind(1), ArgumentKind::String);

    const BuiltinSignature* vrotate = findBuiltin(Keyword::Vrotate);
    ASSERT_NE(vrotate, nullptr);
    EXPECT_EQ(vrotate->argumentKind(1), ArgumentKind::Vector);

    for (Keyword k : {Keyword::Pi, Keyword::Now, Keyword::True, Keyword::X, Keyword::T}) {
        ASSERT_NE(findBuiltin(k), nullptr) << keywordName(k);
        EXPECT_FALSE(findBuiltin(k)->parenthesized) << keywordName(k);
        EXPECT_TRUE(findBuiltin(k)->acceptsCount(0)) << keywordName(k);
    }
    // Left to the parser, or not functions at all.
    for (Keyword k :
         {Keyword::Defined, Keyword::DimensionSize, Keyword::Dimensions, Keyword::Vturbulence, Keyword::Clock,
          Keyword::Version, Keyword::Sum, Keyword::Prod, Keyword::Sqr, Keyword::Sphere, Keyword::None}) {
        EXPECT_EQ(findBuiltin(k), nullptr) << keywordName(k);
    }
}

TEST(BuiltinTable, EveryFunctionOfTheTablesIsCovered) {
    // Every parenthesized built-in appears in a table above, or in a test of its own.
    std::vector<Keyword> tested;
    for (const auto* table : {&kFloatCases, &kVectorCases, &kStringCases}) {
        for (const Case& c : *table) tested.push_back(c.keyword);
    }
    for (Keyword k : {Keyword::Rand, Keyword::Seed, Keyword::FileExists}) tested.push_back(k);
    for (int i = 1; i < static_cast<int>(Keyword::Count); ++i) {
        const auto keyword = static_cast<Keyword>(i);
        const BuiltinSignature* signature = findBuiltin(keyword);
        if (!signature || !signature->parenthesized) continue;
        EXPECT_NE(std::find(tested.begin(), tested.end(), keyword), tested.end()) << keywordName(keyword);
    }
}

TEST(BuiltinInt, PovrayInt) {
    // int() in the table covers these through the function; the helper itself:
    EXPECT_EQ(povrayInt(-2.7), -2);
    EXPECT_EQ(povrayInt(2147483647.9), 2147483647);
    EXPECT_EQ(povrayInt(-2147483648.9), INT_MIN);
    EXPECT_EQ(povrayInt(2147483648.0), INT_MIN);
    EXPECT_EQ(povrayInt(notANumber()), INT_MIN);
    EXPECT_EQ(povrayInt(-infinity()), INT_MIN);
}

// ---------------------------------------------------------------------------------------------------
// Value promotions (parser/value.cpp), as povray shows them through vstr(5, ..., ",", 0, 1)

TEST(ValuePromotion, FloatFillsEveryComponent) {
    // `#declare C = color 0.5;` gives 0.5,0.5,0.5,0.5,0.5: filter and transmit too.
    const ColorValue c = Value(0.5).asColor();
    for (double channel : c.channels) EXPECT_EQ(channel, 0.5);
    // `<0,0> + 5` is 5,5 and `<0,0,0,0> + 5` is 5,5,5,5.
    const VectorValue v = Value(5.0).asVector(2);
    EXPECT_EQ(v.size, 2);
    EXPECT_EQ(v[0], 5.0);
    EXPECT_EQ(v[1], 5.0);
    EXPECT_EQ(Value(5.0).asVector(4)[3], 5.0);
    EXPECT_EQ(Value(5.0).asVector(4)[4], 0.0);
}

TEST(ValuePromotion, ShortVectorsArePaddedWithZeros) {
    // `<1,2> + <0,0,5>` is 1,2,5: <1,2> as a 3-d vector is <1,2,0>.
    const VectorValue v = vec2(1, 2).asVector(3);
    EXPECT_EQ(v.size, 3);
    EXPECT_EQ(fixed(v), fixed(vec(1, 2, 0).vector()));
    // `color <1,2,3>` is 1,2,3,0,0; `color <1,2,3,4>` is 1,2,3,4,0 (the 4th is filter).
    const ColorValue c3 = vec(1, 2, 3).asColor();
    EXPECT_EQ(c3.channels, (std::array<double, 5>{1, 2, 3, 0, 0}));
    const ColorValue c4 = vec4(1, 2, 3, 4).asColor();
    EXPECT_EQ(c4.channels, (std::array<double, 5>{1, 2, 3, 4, 0}));
    EXPECT_EQ(c4.toColor().filter, 4.0);
}

TEST(ValuePromotion, LongerValuesAreTruncated) {
    EXPECT_EQ(vec5(1, 2, 3, 4, 5).asVector(3).size, 3);
    EXPECT_EQ(fixed(vec5(1, 2, 3, 4, 5).asVector(3)), fixed(vec(1, 2, 3).vector()));
    EXPECT_EQ(fixed(rgbft(1, 2, 3, 4, 5).asVector(3)), fixed(vec(1, 2, 3).vector()));
    EXPECT_EQ(rgbft(1, 2, 3, 4, 5).asColor().channels, (std::array<double, 5>{1, 2, 3, 4, 5}));
}

TEST(ValuePromotion, KindNames) {
    EXPECT_EQ(Value(1.0).kindName(), "float");
    EXPECT_EQ(vec(1, 2, 3).kindName(), "vector");
    EXPECT_EQ(rgbft(1, 2, 3, 0, 0).kindName(), "color");
    EXPECT_EQ(text("a").kindName(), "string");
    EXPECT_EQ(Value(std::make_shared<const DeclaredThing>(DeclaredThing{Texture{}})).kindName(), "texture");
    EXPECT_THROW(text("a").asVector(), std::logic_error);
    EXPECT_THROW(text("a").asColor(), std::logic_error);
}

}  // namespace
}  // namespace povtrace

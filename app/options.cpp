#include "app/options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace povtrace {

namespace fs = std::filesystem;

namespace {

// POV-Ray gives up on INI files nested deeper than this; it also stops include loops.
constexpr int kMaxIniDepth = 10;

bool isBlank(char c) { return c == ' ' || c == '\t'; }
bool isQuote(char c) { return c == '"' || c == '\''; }
bool isAlpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool isIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
char toLower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }
char toUpper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return toLower(x) == toLower(y); });
}

bool iendsWith(std::string_view text, std::string_view suffix) {
    return text.size() >= suffix.size() && iequals(text.substr(text.size() - suffix.size()), suffix);
}

std::string_view trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return text;
}

size_t skipBlanks(std::string_view text, size_t pos) {
    while (pos < text.size() && isBlank(text[pos])) ++pos;
    return pos;
}

// 'text' or "text" loses its quotes; an unclosed quote runs to the end.
std::string unquote(std::string_view text) {
    if (text.empty() || !isQuote(text.front())) return std::string(text);
    size_t close = text.find(text.front(), 1);
    return std::string(text.substr(1, close == std::string_view::npos ? std::string_view::npos : close - 1));
}

// Splits a command-line argument or an INI line into items at blanks. Quotes and [section] brackets
// hold blanks inside one item and stay in it; in INI text ';' and '#' start a comment.
std::vector<std::string> splitItems(std::string_view text, bool iniComments) {
    std::vector<std::string> items;
    std::string current;
    char closer = 0;
    for (char c : text) {
        if (closer != 0) {
            current += c;
            if (c == closer) closer = 0;
        } else if (isBlank(c) || c == '\n' || c == '\r') {
            if (!current.empty()) items.push_back(std::move(current));
            current.clear();
        } else if (iniComments && (c == ';' || c == '#')) {
            break;
        } else {
            current += c;
            if (isQuote(c)) closer = c;
            if (c == '[') closer = ']';
        }
    }
    if (!current.empty()) items.push_back(std::move(current));
    return items;
}

// POV-Ray reads numbers with sscanf: leading blanks and a sign are fine, and reading stops at the
// first character that cannot continue the number. `rest` gets what follows it.
template <typename Number>
std::optional<Number> leadingNumber(std::string_view text, std::string_view& rest) {
    text = trim(text);
    std::string_view digits = text;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    Number value{};
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end == digits.data()) return std::nullopt;
    if constexpr (std::is_floating_point_v<Number>) {
        if (!std::isfinite(value)) return std::nullopt;
    }
    rest = std::string_view(end, static_cast<size_t>(digits.data() + digits.size() - end));
    return value;
}

// POV-Ray's truth test compares only as many letters as the shorter word has, so "y", "onion",
// "10" and even an empty value read as true; everything else is false.
bool povrayTruth(std::string_view value) {
    for (std::string_view word : {"on", "true", "yes", "1"}) {
        size_t n = std::min(word.size(), value.size());
        if (iequals(word.substr(0, n), value.substr(0, n))) return true;
    }
    return false;
}

bool isBoolWord(std::string_view value) {
    for (std::string_view word : {"on", "off", "true", "false", "yes", "no", "1", "0"})
        if (iequals(word, value)) return true;
    return false;
}

bool isIdentifier(std::string_view name) {
    return !name.empty() && !std::isdigit(static_cast<unsigned char>(name.front())) &&
           std::all_of(name.begin(), name.end(), isIdentifierChar);
}

std::string numberText(double value) {
    char buffer[32];
    auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return error == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

std::optional<std::string> readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool isReadableFile(const fs::path& path) {
    std::error_code error;
    return fs::is_regular_file(path, error) && std::ifstream(path).good();
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// One setting being applied: a switch (+W320) or a key (Width=320), wherever it was written.

enum class Param { None, Optional, Required };  // what may follow a switch's letters

struct Setting {
    OptionParser& parser;
    Options& options;
    std::string place;  // "render.ini:12" or the command-line item itself, for messages
    std::string name;   // as the user would recognise it: "+W" or "Width"
    std::string value;  // quotes removed
    bool fromSwitch = false;
    bool on = true;          // a switch's sign: + is on, - is off
    bool hasValue = true;    // false for a bare switch such as +A

    void warn(const std::string& text) { parser.note(false, place, text); }
    void fail(const std::string& text) { parser.note(true, place, text); }
    void includeIni(const std::string& specification) { parser.parseIniSpecification(specification, place); }

    template <typename Number>
    std::optional<Number> read(const char* what) {
        std::string_view rest;
        std::optional<Number> number = leadingNumber<Number>(value, rest);
        if (!number) {
            fail(name + " needs " + what + ", not '" + value + "'");
        } else if (!trim(rest).empty()) {
            warn("ignoring '" + std::string(trim(rest)) + "' after " + name + "'s number");
        }
        return number;
    }
    std::optional<int> integer() { return read<int>("a whole number"); }
    std::optional<double> number() { return read<double>("a number"); }

    bool boolean() {
        bool truth = povrayTruth(value);
        if (!isBoolWord(value))
            warn(name + "='" + value + "' is not on/off, true/false, yes/no or 1/0; read as " +
                 (truth ? "on" : "off") + ", as POV-Ray does");
        return truth;
    }
};

namespace {

using Apply = void (*)(Setting&);

// One option: its INI key, its switch letters, or both. A switch sets `toggle` from its sign, then
// `apply` sees what follows the letters. An INI key goes to `apply`, or when there is none, sets
// `toggle` from its on/off value.
struct OptionSpec {
    const char* key;
    const char* letters;
    Param param;
    bool Options::*toggle;
    Apply apply;
};

void clampWithWarning(Setting& s, int& field, int value, int low, int high) {
    field = std::clamp(value, low, high);
    if (field != value) s.warn(s.name + " must be " + std::to_string(low) + " to " + std::to_string(high) +
                               "; using " + std::to_string(field));
}

void setBitDepth(Setting& s, int bits) { clampWithWarning(s, s.options.bitDepth, bits, 5, 16); }

// +FN16 / +FNg / -FT; the INI key Output_File_Type reads only the letter, so POV-Ray (and
// Debian's povray.ini) write Output_File_Type=N8 and the 8 means nothing.
void setFileType(Setting& s) {
    if (!s.hasValue) return;
    std::string_view spec = trim(s.value);
    constexpr std::string_view formats = "BCEHJNPT";
    char letter = spec.empty() ? '\0' : toUpper(spec.front());
    if (letter == '\0' || formats.find(letter) == std::string_view::npos) {
        s.fail("unknown output file type '" + std::string(spec.substr(0, 1)) +
               "' (B bmp, C compressed tga, E exr, H hdr, J jpeg, N png, P ppm, T tga)");
        return;
    }
    s.options.outputFormat = letter;
    if (!s.fromSwitch) return;
    std::string_view modifier = spec.substr(1);
    if (modifier.empty()) return;
    if (toLower(modifier.front()) == 'g' && modifier.size() == 1) {
        if (letter != 'N' && letter != 'P')
            s.fail("grayscale output needs PNG or PPM, not +F" + std::string(1, letter));
        else
            s.warn("grayscale output is not supported; writing colour");
        return;
    }
    std::string_view rest;
    std::optional<int> bits = std::isdigit(static_cast<unsigned char>(modifier.front()))
                                  ? leadingNumber<int>(modifier, rest)
                                  : std::nullopt;
    if (!bits || !rest.empty()) {
        s.fail("+F" + std::string(1, letter) + " may be followed by a bit depth or 'g', not '" +
               std::string(modifier) + "'");
        return;
    }
    setBitDepth(s, *bits);
}

// ---- what each option does

void setInput(Setting& s) { s.options.inputFile = s.value; }
void setOutput(Setting& s) { s.options.outputFile = s.value; }
void setIncludeHeader(Setting& s) { s.options.includeHeader = s.value; }
void includeIni(Setting& s) { s.includeIni(s.value); }

void setPositive(Setting& s, int& field) {
    if (std::optional<int> v = s.integer()) {
        if (*v < 1)
            s.fail(s.name + " must be at least 1, not " + std::to_string(*v));
        else
            field = *v;
    }
}
void setWidth(Setting& s) { setPositive(s, s.options.width); }
void setHeight(Setting& s) { setPositive(s, s.options.height); }

void setBits(Setting& s) {
    if (std::optional<int> v = s.integer()) setBitDepth(s, *v);
}
void setCompression(Setting& s) {
    if (std::optional<int> v = s.integer()) s.options.compression = std::clamp(*v, 0, 100);  // POV-Ray clips
}
void setVersion(Setting& s) {
    if (std::optional<double> v = s.number()) s.options.languageVersion = *v;
}
void setClock(Setting& s) {
    if (std::optional<double> v = s.number()) {
        s.options.clock = *v;
        s.options.clockGiven = true;
    }
}

template <std::optional<int> Options::*frame>
void setFrame(Setting& s) {
    if (std::optional<int> v = s.integer()) s.options.*frame = *v;
}
template <std::optional<double> Options::*frame>
void setSubsetFrame(Setting& s) {
    if (std::optional<double> v = s.number()) s.options.*frame = *v;
}
template <double Options::*clock>
void setAnimationClock(Setting& s) {
    if (std::optional<double> v = s.number()) s.options.*clock = *v;
}
void setFrameStep(Setting& s) {
    if (std::optional<int> v = s.integer()) s.options.frameStep = *v;
}

template <RegionBound Options::*bound>
void setBound(Setting& s) {
    if (std::optional<double> v = s.number()) s.options.*bound = RegionBound{*v, true};
}

void setThreshold(Setting& s) {
    if (!s.hasValue) return;  // a bare +A keeps the threshold
    if (std::optional<double> v = s.number()) s.options.antialiasThreshold = *v;
}
void setSamplingMethod(Setting& s) {
    if (std::optional<int> v = s.integer()) clampWithWarning(s, s.options.samplingMethod, *v, 1, 2);
}
void setDepth(Setting& s) {
    if (std::optional<int> v = s.integer()) clampWithWarning(s, s.options.antialiasDepth, *v, 1, 9);
}
void setJitterAmount(Setting& s) {
    if (!s.hasValue) return;
    if (std::optional<double> v = s.number()) {
        s.options.jitterAmount = *v;
        if (*v <= 0) s.options.jitter = false;  // the manual: an amount <= 0 turns jitter off
    }
}
void setAntialiasGamma(Setting& s) {
    std::optional<double> v = s.number();
    if (v && *v <= 0) s.fail(s.name + " must be positive, not " + s.value);
    if (v && *v > 0) s.options.antialiasGamma = *v;
}

void setThreads(Setting& s) {
    std::optional<int> v = s.integer();
    if (v && *v < 0) s.fail(s.name + " must be 0 (every core) or more, not " + std::to_string(*v));
    if (v && *v >= 0) clampWithWarning(s, s.options.threads, *v, 0, 512);  // POV-Ray's limit
}

// "sRGB" or a positive number, as POV-Ray 3.7 takes Display_Gamma and File_Gamma.
std::optional<double> readGamma(Setting& s, bool& isSRGB) {
    isSRGB = iequals(trim(s.value), "srgb");
    if (isSRGB) return std::nullopt;
    std::string_view rest;
    std::optional<double> gamma = leadingNumber<double>(s.value, rest);
    if (gamma && *gamma > 0) return gamma;
    s.fail(s.name + " must be sRGB or a positive number, not '" + s.value + "'");
    return std::nullopt;
}
void setDisplayGamma(Setting& s) {
    bool isSRGB = false;
    std::optional<double> gamma = readGamma(s, isSRGB);
    if (isSRGB) s.options.displayGamma.reset();
    if (gamma) s.options.displayGamma = gamma;
}
void setFileGamma(Setting& s) {
    bool isSRGB = false;
    std::optional<double> gamma = readGamma(s, isSRGB);
    if (isSRGB) s.options.fileGamma = "sRGB";
    if (gamma) s.options.fileGamma = numberText(*gamma);
}

// Declare=Name=Value, read as POV-Ray 3.7 reads it: a value holding a double quote is the string
// between the first two quotes (Declare='Name="text"'), anything else the number C's atof sees.
void addDeclaration(Setting& s) {
    size_t equals = s.value.find('=');
    std::string name(trim(std::string_view(s.value).substr(0, equals)));
    std::string value(equals == std::string::npos ? "" : trim(std::string_view(s.value).substr(equals + 1)));
    if (value.empty()) {
        s.warn("Declare=" + s.value + " has no value; ignored (write Declare=Name=Value)");
        return;
    }
    if (!isIdentifier(name)) {
        s.warn("Declare: '" + name + "' is not an identifier; ignored");
        return;
    }
    Options::Declaration declaration;
    declaration.name = name;
    declaration.value = value;
    if (size_t quote = value.find('"'); quote != std::string::npos) {
        size_t close = value.find('"', quote + 1);
        declaration.isString = true;
        declaration.text = value.substr(quote + 1, close == std::string::npos ? close : close - quote - 1);
    } else {
        declaration.number = std::atof(value.c_str());
        std::string_view rest;
        if (!leadingNumber<double>(value, rest) || !trim(rest).empty())
            s.warn("Declare=" + name + ": '" + value + "' is not a number; declared as " +
                   numberText(declaration.number) + ", as POV-Ray does");
    }
    auto& all = s.options.declarations;
    if (std::any_of(all.begin(), all.end(), [&](const auto& d) { return d.name == name; })) {
        s.warn("Declare=" + name + " was given before; POV-Ray keeps the first value, and so does povtrace");
        return;
    }
    all.push_back(std::move(declaration));
}

void addLibraryPath(Setting& s) {
    if (s.value.empty()) {
        s.warn(s.name + " is empty; ignored");
        return;
    }
    auto& paths = s.options.libraryPaths;
    if (std::find(paths.begin(), paths.end(), fs::path(s.value)) == paths.end()) paths.emplace_back(s.value);
}

void setDebugFile(Setting& s) {
    // A bare +GD names no file (POV-Ray 3.7 then writes none); Debug_File=off neither.
    if (!s.hasValue || !s.on || (!s.fromSwitch && isBoolWord(s.value) && !povrayTruth(s.value))) return;
    s.options.debugFile = s.value;
}

// Options that do not change povtrace's picture: checked as POV-Ray checks them, then dropped.
void ignore(Setting&) {}

void setVerbose(Setting& s) {
    const bool on = s.fromSwitch ? s.on : s.boolean();
    s.options.verbose = on;
    s.options.progress = on;
}

// +GS[file] keeps the statistics on the console (no file is written); -GS turns them off.
void setStatisticFile(Setting& s) {
    if (s.fromSwitch) s.options.statistics = s.on;
}
void ignoreBool(Setting& s) {
    if (!s.fromSwitch) s.boolean();
}
void ignoreInt(Setting& s) {
    if (s.hasValue) s.integer();
}
void ignoreFloat(Setting& s) {
    if (s.hasValue) s.number();
}

// Options that would change the result but povtrace does not implement: warned about, then dropped.
void unsupportedBool(Setting& s) {
    if (s.fromSwitch ? s.on : s.boolean()) s.warn(s.name + " is not supported by povtrace; ignored");
}
void unsupportedValue(Setting& s) {
    if (s.hasValue && !trim(s.value).empty()) s.warn(s.name + " is not supported by povtrace; ignored");
}
void unsupportedCreateIni(Setting& s) {  // a file name, on (scene.ini) or off
    bool off = !s.fromSwitch && isBoolWord(s.value) && !povrayTruth(s.value);
    if (!off) unsupportedValue(s);
}
void unsupportedDitherMethod(Setting& s) {  // +TH turns dithering on; the key only picks the method
    if (s.fromSwitch) unsupportedBool(s);
}
void unsupportedQuality(Setting& s) {  // 9 to 11 are all full quality
    if (std::optional<int> v = s.integer(); v && *v < 9)
        s.warn(s.name + " below 9 is not supported; rendering at full quality");
}
void unsupportedCommand(Setting& s) {  // the _Return partners mean nothing without a command
    if (!trim(s.value).empty()) s.warn(s.name + ": povtrace does not run shell commands; ignored");
}
void deprecated(Setting& s) { s.warn(s.name + " is no longer used by POV-Ray 3.7; ignored"); }

// POV-Ray 3.7's options, as its processrenderoptions.cpp lists them. `param` matters for switches
// only; their letters are matched longest first, so AM is tried before A.
const OptionSpec kOptions[] = {
    // What to read and where to write.
    {"Input_File_Name", "I", Param::Required, nullptr, setInput},
    {"Output_File_Name", "O", Param::Required, nullptr, setOutput},
    {"Output_To_File", nullptr, Param::None, &Options::outputToFile, nullptr},
    {"Output_File_Type", "F", Param::Optional, &Options::outputToFile, setFileType},
    {"Bits_Per_Color", nullptr, Param::None, nullptr, setBits},
    {"Bits_Per_Colour", nullptr, Param::None, nullptr, setBits},
    {"Compression", nullptr, Param::None, nullptr, setCompression},
    {"Output_Alpha", "UA", Param::None, &Options::outputAlpha, nullptr},
    {"Library_Path", "L", Param::Required, nullptr, addLibraryPath},
    {"Include_Ini", nullptr, Param::None, nullptr, includeIni},
    {"Include_Header", "HI", Param::Required, nullptr, setIncludeHeader},
    {"Declare", nullptr, Param::None, nullptr, addDeclaration},
    {"Version", "MV", Param::Required, nullptr, setVersion},
    {"Clock", "K", Param::Required, nullptr, setClock},

    // The image.
    {"Width", "W", Param::Required, nullptr, setWidth},
    {"Height", "H", Param::Required, nullptr, setHeight},
    {"Start_Row", "SR", Param::Required, nullptr, setBound<&Options::startRow>},
    {"End_Row", "ER", Param::Required, nullptr, setBound<&Options::endRow>},
    {"Start_Column", "SC", Param::Required, nullptr, setBound<&Options::startColumn>},
    {"End_Column", "EC", Param::Required, nullptr, setBound<&Options::endColumn>},
    {"File_Gamma", nullptr, Param::None, nullptr, setFileGamma},

    // Anti-aliasing. +A0.3 and +J0.5 turn the feature on and set its amount in one go.
    {"Antialias", nullptr, Param::None, &Options::antialias, nullptr},
    {"Antialias_Threshold", "A", Param::Optional, &Options::antialias, setThreshold},
    {"Sampling_Method", "AM", Param::Required, nullptr, setSamplingMethod},
    {"Antialias_Depth", "R", Param::Required, nullptr, setDepth},
    {"Jitter", nullptr, Param::None, &Options::jitter, nullptr},
    {"Jitter_Amount", "J", Param::Optional, &Options::jitter, setJitterAmount},
    {"Antialias_Gamma", "AG", Param::Required, nullptr, setAntialiasGamma},

    // The run itself.
    {"Work_Threads", "WT", Param::Required, nullptr, setThreads},
    {"Display", nullptr, Param::None, &Options::display, nullptr},
    {"Video_Mode", "D", Param::Optional, &Options::display, ignore},  // +D0T: mode 0, palette T
    {"Palette", nullptr, Param::None, nullptr, ignore},
    {"Display_Gamma", nullptr, Param::None, nullptr, setDisplayGamma},
    {"Verbose", "V", Param::None, &Options::verbose, setVerbose},
    {"Pause_When_Done", "P", Param::None, &Options::pauseWhenDone, nullptr},

    // Accepted and ignored: they tune speed, memory or console output, not the picture.
    {"All_Console", nullptr, Param::None, nullptr, ignoreBool},
    {"All_File", "GA", Param::Optional, nullptr, ignore},
    {"Debug_Console", nullptr, Param::None, &Options::debugConsole, nullptr},
    {"Debug_File", "GD", Param::Optional, nullptr, setDebugFile},
    {"Fatal_Console", nullptr, Param::None, nullptr, ignoreBool},
    {"Fatal_File", "GF", Param::Optional, nullptr, ignore},
    {"Render_Console", nullptr, Param::None, nullptr, ignoreBool},
    {"Render_File", "GR", Param::Optional, nullptr, ignore},
    {"Statistic_Console", nullptr, Param::None, &Options::statistics, nullptr},
    {"Statistic_File", "GS", Param::Optional, nullptr, setStatisticFile},
    {"Warning_Console", nullptr, Param::None, nullptr, ignoreBool},
    {"Warning_File", "GW", Param::Optional, nullptr, ignore},
    {"Append_File", "GP", Param::None, nullptr, ignoreBool},
    {"Warning_Level", "WL", Param::Required, nullptr, ignoreInt},
    {"Bounding", "B", Param::None, nullptr, ignoreBool},
    {"Bounding_Threshold", "MB", Param::Optional, nullptr, ignoreInt},
    {"Bounding_Method", "BM", Param::Required, nullptr, ignoreInt},
    {"BSP_BaseAccessCost", nullptr, Param::None, nullptr, ignoreFloat},
    {"BSP_ChildAccessCost", nullptr, Param::None, nullptr, ignoreFloat},
    {"BSP_ISectCost", nullptr, Param::None, nullptr, ignoreFloat},
    {"BSP_MaxDepth", nullptr, Param::None, nullptr, ignoreInt},
    {"BSP_MissChance", nullptr, Param::None, nullptr, ignoreFloat},
    {"Light_Buffer", "UL", Param::None, nullptr, ignoreBool},
    {"Vista_Buffer", "UV", Param::None, nullptr, ignoreBool},
    {"Draw_Vistas", "UD", Param::None, nullptr, ignoreBool},
    {"Remove_Bounds", "UR", Param::None, nullptr, ignoreBool},
    {"Split_Unions", "SU", Param::None, nullptr, ignoreBool},
    {"High_Reproducibility", "HR", Param::None, nullptr, ignoreBool},
    {"Real_Time_Raytracing", "RTR", Param::None, nullptr, ignoreBool},
    {"Radiosity_Vain_Pretrace", "RVP", Param::None, nullptr, ignoreBool},
    {"Max_Image_Buffer_Memory", "MI", Param::Required, nullptr, ignoreInt},
    {"Preview_Start_Size", "SP", Param::Required, nullptr, ignoreInt},
    {"Preview_End_Size", "EP", Param::Required, nullptr, ignoreInt},
    {"Render_Block_Size", "BS", Param::Required, nullptr, ignoreInt},
    {"Render_Block_Step", "RS", Param::Required, nullptr, ignoreInt},
    {"Render_Pattern", "RP", Param::Required, nullptr, ignoreInt},
    {"Test_Abort", nullptr, Param::None, nullptr, ignoreBool},
    {"Test_Abort_Count", "X", Param::Optional, nullptr, ignoreInt},
    {"Create_Continue_Trace_Log", "CC", Param::None, nullptr, ignoreBool},
    {"Radiosity_File_Name", "RF", Param::Required, nullptr, ignore},
    // Animation (app/animation.h).
    {"Initial_Frame", "KFI", Param::Required, nullptr, setFrame<&Options::initialFrame>},
    {"Final_Frame", "KFF", Param::Required, nullptr, setFrame<&Options::finalFrame>},
    {"Initial_Clock", "KI", Param::Required, nullptr, setAnimationClock<&Options::initialClock>},
    {"Final_Clock", "KF", Param::Required, nullptr, setAnimationClock<&Options::finalClock>},
    {"Subset_Start_Frame", "SF", Param::Required, nullptr, setSubsetFrame<&Options::subsetStartFrame>},
    {"Subset_End_Frame", "EF", Param::Required, nullptr, setSubsetFrame<&Options::subsetEndFrame>},
    {"Frame_Step", "STP", Param::Required, nullptr, setFrameStep},
    {"Cyclic_Animation", "KC", Param::None, &Options::cyclicAnimation, nullptr},
    {"Clockless_Animation", "KLA", Param::None, nullptr, ignoreBool},
    {"Odd_Field", "UO", Param::None, nullptr, ignoreBool},
    {"Pre_Scene_Return", nullptr, Param::None, nullptr, ignore},
    {"Pre_Frame_Return", nullptr, Param::None, nullptr, ignore},
    {"Post_Frame_Return", nullptr, Param::None, nullptr, ignore},
    {"Post_Scene_Return", nullptr, Param::None, nullptr, ignore},
    {"User_Abort_Return", nullptr, Param::None, nullptr, ignore},
    {"Fatal_Error_Return", nullptr, Param::None, nullptr, ignore},

    // Accepted with a warning: they would change the result, and povtrace does not do them.
    {"Quality", "Q", Param::Required, nullptr, unsupportedQuality},
    {"Field_Render", "UF", Param::None, nullptr, unsupportedBool},
    {"Continue_Trace", "C", Param::None, nullptr, unsupportedBool},
    {"Create_Ini", "GI", Param::Required, nullptr, unsupportedCreateIni},
    {"Dither", nullptr, Param::None, nullptr, unsupportedBool},
    {"Dither_Method", "TH", Param::Optional, nullptr, unsupportedDitherMethod},
    {"Grayscale_Output", nullptr, Param::None, nullptr, unsupportedBool},
    {"Greyscale_Output", nullptr, Param::None, nullptr, unsupportedBool},
    {"Radiosity_From_File", "RFI", Param::None, nullptr, unsupportedBool},
    {"Radiosity_To_File", "RFO", Param::None, nullptr, unsupportedBool},
    {"Pre_Scene_Command", nullptr, Param::None, nullptr, unsupportedCommand},
    {"Pre_Frame_Command", nullptr, Param::None, nullptr, unsupportedCommand},
    {"Post_Frame_Command", nullptr, Param::None, nullptr, unsupportedCommand},
    {"Post_Scene_Command", nullptr, Param::None, nullptr, unsupportedCommand},
    {"User_Abort_Command", nullptr, Param::None, nullptr, unsupportedCommand},
    {"Fatal_Error_Command", nullptr, Param::None, nullptr, unsupportedCommand},
    {"Buffer_Output", nullptr, Param::None, nullptr, deprecated},
    {"Buffer_Size", nullptr, Param::None, nullptr, deprecated},
    {"Create_Histogram", nullptr, Param::None, nullptr, deprecated},
    {"Histogram_Name", nullptr, Param::None, nullptr, deprecated},
    {"Histogram_Grid_Size", nullptr, Param::None, nullptr, deprecated},
    {"Histogram_Type", nullptr, Param::None, nullptr, deprecated},
};

const OptionSpec* findKey(std::string_view key) {
    for (const OptionSpec& spec : kOptions)
        if (spec.key != nullptr && iequals(spec.key, key)) return &spec;
    return nullptr;
}

// The switch whose letters begin `body` ("WT4" -> WT, "W320" -> W), longest letters first; a switch
// that takes no value does not match when something follows its letters (+UA, not +U with "A").
const OptionSpec* findSwitch(std::string_view body) {
    const OptionSpec* best = nullptr;
    for (const OptionSpec& spec : kOptions) {
        if (spec.letters == nullptr) continue;
        std::string_view letters = spec.letters;
        if (body.size() < letters.size() || !iequals(body.substr(0, letters.size()), letters)) continue;
        if (spec.param == Param::None && body.size() > letters.size()) continue;
        if (best == nullptr || letters.size() > std::string_view(best->letters).size()) best = &spec;
    }
    return best;
}

// Shell commands are passed on as written, quotes and all; Declare keeps its inner quotes too
// (Declare=Name="text"), so both take the rest of the line rather than one value.
bool isShellCommand(const OptionSpec& spec) { return std::string_view(spec.key).ends_with("_Command"); }
bool takesRestOfLine(const OptionSpec& spec) { return isShellCommand(spec) || iequals(spec.key, "Declare"); }

void applyKey(OptionParser& parser, const OptionSpec& spec, std::string value, const std::string& place) {
    Setting s{parser, parser.options(), place, spec.key, std::move(value)};
    if (spec.apply != nullptr)
        spec.apply(s);
    else
        parser.options().*spec.toggle = s.boolean();
}

void applySwitch(OptionParser& parser, const OptionSpec& spec, char sign, std::string_view rest,
                 const std::string& place) {
    Setting s{parser, parser.options(), place, std::string(1, sign) + spec.letters, unquote(rest), true,
              sign == '+', !rest.empty()};
    if (spec.param == Param::Required && rest.empty()) {
        s.fail(s.name + " needs a value");
        return;
    }
    if (spec.toggle != nullptr) parser.options().*spec.toggle = s.on;
    if (spec.apply != nullptr) spec.apply(s);
}

// The text up to a comment, leaving ';' and '#' inside quotes alone.
std::string restOfLine(std::string_view line, size_t pos) {
    char quote = 0;
    size_t end = pos;
    for (; end < line.size(); ++end) {
        char c = line[end];
        if (quote != 0) {
            if (c == quote) quote = 0;
        } else if (isQuote(c)) {
            quote = c;
        } else if (c == ';' || c == '#') {
            break;
        }
    }
    return std::string(trim(line.substr(pos, end - pos)));
}

// One value of Key=Value in an INI file, starting at `pos`; returns where it ends. Unquoted values
// end at a blank, unless what follows is neither a comment, a switch nor another key: then it is
// taken for a path with blanks in it and runs to the end of the line, as POV-Ray guesses too.
size_t readIniValue(std::string_view line, size_t pos, std::string& value) {
    if (pos < line.size() && isQuote(line[pos])) {
        size_t close = line.find(line[pos], pos + 1);
        value = std::string(line.substr(pos + 1, close == std::string_view::npos ? close : close - pos - 1));
        return close == std::string_view::npos ? line.size() : close + 1;
    }
    size_t start = pos;
    for (; pos < line.size(); ++pos) {
        char c = line[pos];
        if (c == ';' || c == '#' || c == ',' || isQuote(c)) break;
        if (!isBlank(c)) continue;
        size_t next = skipBlanks(line, pos);
        if (next == line.size() || std::string_view(";#,").find(line[next]) != std::string_view::npos) break;
        bool sign = line[next] == '+' || line[next] == '-';
        if (sign && next + 1 < line.size() && isAlpha(line[next + 1])) break;  // a switch
        size_t word = next;
        while (word < line.size() && isIdentifierChar(line[word])) ++word;
        if (word > next && findKey(line.substr(next, word - next)) != nullptr) break;
        size_t comment = line.find_first_of(";#", pos);
        if (comment == std::string_view::npos) comment = line.size();
        value = std::string(trim(line.substr(start, comment - start)));
        return comment;
    }
    value = std::string(line.substr(start, pos - start));
    return pos;
}

// Key=Value in an INI file, `pos` just after the '='. Key=a, b, c applies a, b and c in turn
// (Library_Path=/x, /y adds both). Anything else on the line is ignored, as POV-Ray does.
void applyIniKey(OptionParser& parser, const OptionSpec& spec, std::string_view line, size_t pos,
                 const std::string& place) {
    if (takesRestOfLine(spec)) {
        std::string value = restOfLine(line, pos);
        applyKey(parser, spec, isShellCommand(spec) ? value : unquote(value), place);
        return;
    }
    while (true) {
        std::string value;
        pos = skipBlanks(line, readIniValue(line, pos, value));
        applyKey(parser, spec, value, place);
        if (pos >= line.size() || line[pos] != ',') break;
        pos = skipBlanks(line, pos + 1);
    }
    std::string_view rest = trim(line.substr(pos));
    if (!rest.empty() && rest.front() != ';' && rest.front() != '#') {
        Setting s{parser, parser.options(), place, spec.key, {}};
        s.warn("ignoring '" + std::string(rest) + "' after " + s.name + "'s value: one setting per line");
    }
}

std::optional<fs::path> findIniFile(const std::string& name, const std::vector<fs::path>& libraryPaths) {
    std::vector<std::string> names;
    if (fs::path(name).has_extension()) names.push_back(name);
    names.push_back(name + ".ini");
    names.push_back(name + ".INI");
    std::vector<fs::path> directories{fs::path()};
    if (fs::path(name).is_relative())
        directories.insert(directories.end(), libraryPaths.begin(), libraryPaths.end());
    for (const fs::path& directory : directories)
        for (const std::string& candidate : names)
            if (fs::path path = directory / candidate; isReadableFile(path)) return path;
    return std::nullopt;
}

}  // namespace

// ------------------------------------------------------------------------------------------------

void OptionParser::note(bool fatal, const std::string& place, const std::string& text) {
    messages_.push_back({fatal, place.empty() ? text : place + ": " + text});
}

bool OptionParser::hasFatal() const {
    return std::any_of(messages_.begin(), messages_.end(), [](const OptionMessage& m) { return m.fatal; });
}

void OptionParser::readDefaultIni(const fs::path& fallbackLibraryPath) {
    auto tryRead = [this](const fs::path& path) {
        if (!isReadableFile(path)) return false;
        parseIniFile(path);
        return true;
    };
    bool found = false;
    if (const char* povini = std::getenv("POVINI")) {
        found = tryRead(povini);
        if (!found) note(false, "", "POVINI environment: cannot open '" + std::string(povini) + "'");
    }
    const char* home = std::getenv("HOME");
    std::vector<fs::path> candidates{"./povray.ini"};
    if (home != nullptr && *home != '\0') candidates.push_back(fs::path(home) / ".povray/3.7/povray.ini");
    candidates.push_back("/etc/povray/3.7/povray.ini");
    // POV-Ray 3.5's places, which 3.7 still reads when the others are missing.
    if (home != nullptr && *home != '\0') candidates.push_back(fs::path(home) / ".povrayrc");
    candidates.push_back("/etc/povray.ini");
    for (const fs::path& candidate : candidates) {
        if (found) break;
        found = tryRead(candidate);
    }
    if (!found) {
        note(false, "", "cannot open an INI file, adding the default library path '" +
                            fallbackLibraryPath.string() + "'");
        Setting s{*this, options_, "", "library path", fallbackLibraryPath.string()};
        addLibraryPath(s);
    }
    if (const char* povinc = std::getenv("POVINC"); povinc != nullptr && *povinc != '\0') {
        Setting s{*this, options_, "POVINC environment", "POVINC", povinc};
        addLibraryPath(s);
    }
}

void OptionParser::parseArgument(const std::string& argument) {
    for (const std::string& item : splitItems(argument, false)) parseItem(item, item);
}

// An item on the command line or among an INI line's switches. `place` names it in messages.
void OptionParser::parseItem(const std::string& item, const std::string& place) {
    // The Unix front end answers these before anything else is read.
    auto isOneOf = [&item](std::initializer_list<std::string_view> words) {
        return std::find(words.begin(), words.end(), item) != words.end();
    };
    if (isOneOf({"-h", "-?", "-help", "--help"})) {
        options_.showHelp = true;
        return;
    }
    if (isOneOf({"--version", "-version", "--V"})) {
        options_.showVersion = true;
        return;
    }

    if (item.front() == '+' || item.front() == '-') {
        std::string_view body = std::string_view(item).substr(1);
        if (const OptionSpec* spec = findSwitch(body)) {
            std::string_view rest = body.substr(std::string_view(spec->letters).size());
            applySwitch(*this, *spec, item.front(), rest, place);
        } else {
            note(false, place, "unknown switch '" + item + "', ignored");
        }
        return;
    }

    // Key=Value, which POV-Ray takes on the command line too: Width=320, Declare=N=3.
    size_t equals = item.find('=');
    if (equals != std::string::npos && isIdentifier(std::string_view(item).substr(0, equals))) {
        std::string key = item.substr(0, equals);
        if (const OptionSpec* spec = findKey(key)) {
            std::string_view value = std::string_view(item).substr(equals + 1);
            applyKey(*this, *spec, isShellCommand(*spec) ? std::string(value) : unquote(value), place);
        } else {
            note(false, place, "unknown key '" + key + "', ignored");
        }
        return;
    }

    // Otherwise a file: the scene, a library directory, or an INI file.
    std::string name = unquote(item);
    if (iendsWith(name, ".pov")) {
        options_.inputFile = name;
    } else if (!name.empty() && name.back() == '/') {
        Setting s{*this, options_, place, "library path", name};
        addLibraryPath(s);
    } else {
        parseIniSpecification(name, place);
    }
}

// "file.ini", "file" (meaning file.ini) or "file.ini[Section]".
void OptionParser::parseIniSpecification(const std::string& specification, const std::string& place) {
    std::string name = specification;
    std::string section;
    if (size_t open = specification.find('['); open != std::string::npos) {
        size_t close = specification.find(']', open);
        if (close == std::string::npos) {
            note(true, place, "'" + specification + "' lacks the ']' that ends its section name");
            return;
        }
        name = specification.substr(0, open);
        section = specification.substr(open + 1, close - open - 1);
    }
    if (std::optional<fs::path> path = findIniFile(name, options_.libraryPaths))
        parseIniFile(*path, section);
    else
        note(true, place, "cannot open INI file '" + name + "'");
}

void OptionParser::parseIniFile(const fs::path& path, const std::string& section) {
    std::optional<std::string> text = isReadableFile(path) ? readFile(path) : std::nullopt;
    if (!text) {
        note(true, "", "cannot open INI file '" + path.string() + "'");
        return;
    }
    parseIniText(*text, path.string(), section);
}

void OptionParser::parseIniText(const std::string& text, const std::string& origin,
                                const std::string& section) {
    if (iniDepth_ >= kMaxIniDepth) {
        note(true, origin, "INI files nested more than " + std::to_string(kMaxIniDepth) +
                               " deep; does one include itself?");
        return;
    }
    ++iniDepth_;
    std::string_view rest = text;
    if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);  // a UTF-8 byte order mark
    bool reading = true;  // the part before the first label is always read
    bool sectionFound = section.empty();
    for (int number = 1;; ++number) {
        size_t end = rest.find_first_of("\r\n");
        std::string line(rest.substr(0, end));
        rest.remove_prefix(end == std::string_view::npos ? rest.size() : end);
        rest.remove_prefix(rest.starts_with("\r\n") ? 2 : std::min<size_t>(rest.size(), 1));  // the line end

        std::string place = origin + ":" + std::to_string(number);
        size_t start = skipBlanks(line, 0);
        if (start < line.size() && line[start] == '[') {
            size_t close = line.find(']', start);
            if (close == std::string::npos) {
                note(false, place, "section label without ']'; taking the rest of the line as its name");
                close = line.size();
            }
            std::string label = line.substr(start + 1, close - start - 1);
            reading = !section.empty() && iequals(label, section);
            sectionFound = sectionFound || reading;
            line.erase(0, std::min(close + 1, line.size()));  // "[Low] +W80" is allowed
        }
        if (reading) parseIniLine(line, place);
        if (rest.empty()) break;
    }
    if (!sectionFound)
        note(false, origin, "no section [" + section + "]; read only the part before the first label");
    --iniDepth_;
}

void OptionParser::parseIniLine(const std::string& line, const std::string& place) {
    size_t pos = skipBlanks(line, 0);
    if (pos == line.size() || line[pos] == ';' || line[pos] == '#') return;
    if (line.compare(pos, 2, "//") == 0) return;  // not POV-Ray syntax, but plainly meant as a comment

    if (isIdentifierChar(line[pos])) {
        size_t keyEnd = pos;
        while (keyEnd < line.size() && isIdentifierChar(line[keyEnd])) ++keyEnd;
        size_t equals = skipBlanks(line, keyEnd);
        if (equals < line.size() && line[equals] == '=') {
            std::string key = line.substr(pos, keyEnd - pos);
            if (const OptionSpec* spec = findKey(key))
                applyIniKey(*this, *spec, line, skipBlanks(line, equals + 1), place);
            else
                note(false, place, "unknown key '" + key + "', ignored");
            return;
        }
    }
    // Switches ("+W320 +H240"), nested INI files, the scene: as on the command line.
    for (const std::string& item : splitItems(std::string_view(line).substr(pos), true))
        parseItem(item, place);
}

// ------------------------------------------------------------------------------------------------

std::string formatExtension(char outputFormat) {
    switch (toUpper(outputFormat)) {
    case 'B': return ".bmp";
    case 'C': return ".tga";
    case 'E': return ".exr";
    case 'H': return ".hdr";
    case 'J': return ".jpg";
    case 'N': return ".png";
    case 'P': return ".ppm";
    case 'T': return ".tga";
    default: return {};
    }
}

fs::path defaultOutputFile(const Options& options) {
    std::string output = options.outputFile.string();
    if (output == "-") return output;
    std::string extension = formatExtension(options.outputFormat);
    if (output.empty() || output.back() == '/') {
        fs::path scene = options.inputFile.empty() ? fs::path("object.pov") : options.inputFile;
        fs::path name = scene.filename().replace_extension(extension);
        return output.empty() ? scene.parent_path() / name : fs::path(output) / name;
    }
    // POV-Ray compares the extension case-sensitively: +Ofoo.PNG writes foo.PNG.png.
    if (!std::string_view(output).ends_with(extension)) output += extension;
    return output;
}

std::optional<RenderRegion> renderRegion(const Options& options, std::string* error) {
    // POV-Ray's arithmetic (view.cpp), 0-based and inclusive. POV-Ray keeps the bounds as floats, and
    // that shows: End_Row=0.7 of 10 rows ends at row 6, since 0.7f * 10 is just under 7.
    auto first = [](const RegionBound& bound, int size) {
        if (!bound.given) return 0;
        double value = static_cast<float>(bound.value);
        return value >= 0 && value < 1 ? int(size * value) : int(value) - 1;
    };
    auto last = [](const RegionBound& bound, int size) {
        if (!bound.given) return size - 1;
        double value = static_cast<float>(bound.value);
        return value >= 0 && value <= 1 ? int(size * value) - 1 : int(value - 1);
    };
    const int width = options.width, height = options.height;
    RenderRegion region{first(options.startColumn, width), first(options.startRow, height),
                        last(options.endColumn, width) + 1, last(options.endRow, height) + 1};

    std::string problem;
    if (region.left < 0 || region.left >= width)
        problem = "the start column (+SC/Start_Column " + numberText(options.startColumn.value) + ")";
    else if (region.top < 0 || region.top >= height)
        problem = "the start row (+SR/Start_Row " + numberText(options.startRow.value) + ")";
    else if (region.right < 1 || region.right > width)
        problem = "the end column (+EC/End_Column " + numberText(options.endColumn.value) + ")";
    else if (region.bottom < 1 || region.bottom > height)
        problem = "the end row (+ER/End_Row " + numberText(options.endRow.value) + ")";
    if (!problem.empty()) {
        if (error != nullptr)
            *error = problem + " lies outside the " + std::to_string(width) + "x" + std::to_string(height) +
                     " image";
        return std::nullopt;
    }
    region.right = std::max(region.right, region.left);  // a start past the end renders nothing
    region.bottom = std::max(region.bottom, region.top);
    return region;
}

}  // namespace povtrace

#pragma once
// POV-Ray's command line and INI files. povtrace is a drop-in for `povray`: the same switches
// (+W320, -A, +A0.3, Width=320 in an INI file, ...) mean the same thing, and are applied in the same
// order: the default INI file first, then each argument left to right (an INI file given as an
// argument is read in place). Where POV-Ray 3.7 and its manual disagree, povtrace does what the
// program does; the comments below say where that matters.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace povtrace {

// A bound of the render region as given: +SR0.25 is a fraction of the image, +SR60 a row. Which
// numbers are fractions differs between start and end (+SR1 is the first row, +ER1 the whole
// image), so read bounds through renderRegion() rather than by hand.
struct RegionBound {
    double value = 0;
    bool given = false;  // false: the image's edge
};

struct Options {
    std::filesystem::path inputFile;   // +I / Input_File_Name / a bare *.pov; empty: the default scene
    std::filesystem::path outputFile;  // +O / Output_File_Name as given; read it through defaultOutputFile()
    bool outputToFile = true;          // +F / -F / Output_To_File

    int width = 160;   // +W / Width      (POV-Ray's own defaults; Debian's povray.ini sets 800x600)
    int height = 120;  // +H / Height

    bool antialias = false;          // +A / -A / Antialias
    double antialiasThreshold = 0.3; // +A0.3 / Antialias_Threshold (+A0.3 also turns anti-aliasing on)
    int samplingMethod = 1;          // +AM1 / Sampling_Method: 1 or 2
    int antialiasDepth = 3;          // +R3 / Antialias_Depth: 1 to 9
    bool jitter = true;              // +J / -J / Jitter; an amount <= 0 turns it off
    double jitterAmount = 1.0;       // +J0.5 / Jitter_Amount
    std::optional<double> antialiasGamma;  // +AG / Antialias_Gamma; unset: POV-Ray's 2.5

    int threads = 0;  // +WT / Work_Threads; 0: every core

    // +L / Library_Path / a bare argument ending in '/': in the order given, each path once.
    std::vector<std::filesystem::path> libraryPaths;

    // +F letter / Output_File_Type: N png, T tga, C compressed (RLE) tga, P ppm, E exr, H hdr, B bmp,
    // J jpeg. Always upper case.
    char outputFormat = 'N';
    int bitDepth = 8;          // +FN16 / Bits_Per_Color: bits per channel, 5 to 16
    int compression = 0;       // Compression: JPEG quality 2 to 100; 0 or 1: POV-Ray's default (85)
    bool outputAlpha = false;  // +UA / Output_Alpha

    bool display = false;        // +D / Display (+D0T etc. accepted): povtrace never opens a window
    bool verbose = false;        // +V / Verbose
    // A progress line on stderr while tracing, when stderr is a terminal; -V / Verbose=off turns it off.
    bool progress = true;
    bool statistics = true;      // Statistic_Console / -GS: POV-Ray's render statistics after the picture
    bool pauseWhenDone = false;  // +P / Pause_When_Done: accepted, nothing to wait for

    std::optional<double> displayGamma;    // Display_Gamma; unset: sRGB (Display_Gamma=sRGB unsets it)
    std::optional<std::string> fileGamma;  // File_Gamma: "sRGB" or a positive number ("2.2"); unset: sRGB

    // +GDname / Debug_File: the #debug stream also goes to this file, wrapped at 80 columns as POV-Ray
    // writes it; a relative name is beside the output picture. Empty: no file.
    std::filesystem::path debugFile;
    bool debugConsole = true;  // Debug_Console: the #debug stream on stderr

    double clock = 0.0;  // +K / Clock
    bool clockGiven = false;  // clock_on is true in a still only when Clock was given

    // Animation. POV-Ray animates unless Initial_Frame and Final_Frame are both unset (or 0) or both 1;
    // app/animation.h turns these into the frames and the clock of each.
    std::optional<int> initialFrame;        // +KFI / Initial_Frame
    std::optional<int> finalFrame;          // +KFF / Final_Frame
    double initialClock = 0.0;              // +KI / Initial_Clock
    double finalClock = 1.0;                // +KF / Final_Clock
    std::optional<double> subsetStartFrame; // +SF / Subset_Start_Frame: a frame, or a fraction of them
    std::optional<double> subsetEndFrame;   // +EF / Subset_End_Frame
    int frameStep = 1;                      // +STP / Frame_Step
    bool cyclicAnimation = false;           // +KC / Cyclic_Animation

    std::filesystem::path includeHeader;    // +HI / Include_Header: read before the scene; empty: none
    std::optional<double> languageVersion;  // +MV / Version: the #version the scene starts with

    // Declare=Name=Value: identifiers the scene sees as if #declared before it. As in POV-Ray 3.7 the
    // first declaration of a name wins, so OptionParser keeps only that one (and warns of the rest).
    struct Declaration {
        std::string name;
        std::string value;      // the text after the second '=', as given
        bool isString = false;  // Declare='Name="text"': the value had a double quote
        std::string text;       // isString: the text between the first two double quotes
        double number = 0;      // otherwise: the leading number of value, as C's atof reads it
    };
    std::vector<Declaration> declarations;

    // +SR +ER +SC +EC / Start_Row End_Row Start_Column End_Column.
    RegionBound startRow, endRow, startColumn, endColumn;

    bool showHelp = false;     // -h, -?, -help, --help: print usage and exit
    bool showVersion = false;  // --version, -version, --V: print the version and exit
};

// A problem with a switch or an INI file. `fatal` problems stop povtrace with exit status 1; others
// are warnings, printed and passed over. povtrace is more forgiving than POV-Ray here: unknown
// switches and keys, which stop POV-Ray 3.7, are warnings.
struct OptionMessage {
    bool fatal = false;
    std::string text;  // carries its place: "povray.ini:12: unknown key 'Foo'" or "+Wabc: ..."
};

class OptionParser {
public:
    // Reads the first INI file found of: $POVINI, ./povray.ini, ~/.povray/3.7/povray.ini,
    // /etc/povray/3.7/povray.ini, ~/.povrayrc, /etc/povray.ini. Finding none, it warns and adds
    // `fallbackLibraryPath`. Then, as POV-Ray on Unix does, it adds $POVINC as a library path.
    void readDefaultIni(const std::filesystem::path& fallbackLibraryPath = "/usr/share/povray-3.7/include");
    // One command-line argument. As in POV-Ray it may hold several items separated by blanks, and
    // quotes group blanks into one item: +I"my file.pov". Each item is a switch (+X/-X), a Key=Value
    // setting, the scene (*.pov), a library path (ending in '/') or else an INI file, optionally
    // with a section: "file.ini[Section]" ("file" alone means file.ini).
    void parseArgument(const std::string& argument);
    // The lines of one INI file. The part before the first [section] label is always read; a named
    // section is read as well (POV-Ray 3.7 does this, although its manual says the top part is
    // skipped). A missing file is fatal. Nested INI files are looked for in the current directory,
    // then in the library paths.
    void parseIniFile(const std::filesystem::path& path, const std::string& section = {});
    void parseIniText(const std::string& text, const std::string& origin, const std::string& section = {});

    const Options& options() const { return options_; }
    Options& options() { return options_; }
    const std::vector<OptionMessage>& messages() const { return messages_; }
    bool hasFatal() const;

private:
    friend struct Setting;  // options.cpp: applies one switch or key, and may read an INI file

    void parseItem(const std::string& item, const std::string& place);
    void parseIniSpecification(const std::string& specification, const std::string& place);
    void parseIniLine(const std::string& line, const std::string& place);
    void note(bool fatal, const std::string& place, const std::string& text);

    Options options_;
    std::vector<OptionMessage> messages_;
    int iniDepth_ = 0;  // INI files being read, one inside another
};

// The image file POV-Ray would write: "-" for standard output (+O-); the scene's name with the
// format's extension in the scene's directory (+Iscenes/a.pov writes scenes/a.png), or in the
// +O directory when +O ends in '/'; otherwise +O with the extension appended unless it already
// ends in it (+Ofoo writes foo.png, +Ofoo.tga with PNG output foo.tga.png, as POV-Ray does).
// An empty inputFile stands for POV-Ray's default scene, object.pov.
std::filesystem::path defaultOutputFile(const Options& options);

// ".png" for 'N' and so on; empty for a letter that is not a format.
std::string formatExtension(char outputFormat);

// The pixels to render, 0-based and half-open: columns [left, right), rows [top, bottom). POV-Ray's
// rule: a start bound in [0, 1) and an end bound in [0, 1] are fractions of the image, any other
// number a 1-based column or row (so +SR1 is the first row and +ER1 the last). A start beyond the
// end gives an empty region, as in POV-Ray.
struct RenderRegion {
    int left = 0, top = 0, right = 0, bottom = 0;
};
// nullopt, with the reason in *error, when a bound lies outside the image (POV-Ray: "Invalid start
// column or row").
std::optional<RenderRegion> renderRegion(const Options& options, std::string* error = nullptr);

}  // namespace povtrace

// The command line and INI files. Where a test states POV-Ray's behaviour, it was checked against
// Debian's povray 3.7.0.10.

#include "app/options.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <unistd.h>

namespace povtrace {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(POVTRACE_TEST_DATA_DIR) / "options";

OptionParser parse(std::initializer_list<std::string> arguments) {
    OptionParser parser;
    for (const std::string& argument : arguments) parser.parseArgument(argument);
    return parser;
}

OptionParser ini(const std::string& text, const std::string& section = {}) {
    OptionParser parser;
    parser.parseIniText(text, "test.ini", section);
    return parser;
}

// Whether some message of that severity contains `fragment`.
bool said(const OptionParser& parser, bool fatal, const std::string& fragment) {
    for (const OptionMessage& message : parser.messages())
        if (message.fatal == fatal && message.text.find(fragment) != std::string::npos) return true;
    return false;
}

std::string allMessages(const OptionParser& parser) {
    std::string text;
    for (const OptionMessage& message : parser.messages())
        text += (message.fatal ? "fatal: " : "warning: ") + message.text + "\n";
    return text;
}

#define EXPECT_QUIET(parser) EXPECT_TRUE((parser).messages().empty()) << allMessages(parser)

// A file under the system's temporary directory, removed when the test ends.
class TempFile {
public:
    TempFile(const std::string& name, const std::string& text)
        : path_(fs::temp_directory_path() / ("povtrace_options_" + std::to_string(getpid()) + "_" + name)) {
        std::ofstream(path_, std::ios::binary) << text;
    }
    ~TempFile() { fs::remove(path_); }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

// ---- defaults -----------------------------------------------------------------------------------

TEST(Options, DefaultsArePovRaysOwn) {
    OptionParser parser;
    const Options& o = parser.options();
    EXPECT_EQ(o.width, 160);
    EXPECT_EQ(o.height, 120);
    EXPECT_FALSE(o.antialias);
    EXPECT_DOUBLE_EQ(o.antialiasThreshold, 0.3);
    EXPECT_EQ(o.samplingMethod, 1);
    EXPECT_EQ(o.antialiasDepth, 3);
    EXPECT_TRUE(o.jitter);
    EXPECT_DOUBLE_EQ(o.jitterAmount, 1.0);
    EXPECT_FALSE(o.antialiasGamma);
    EXPECT_TRUE(o.outputToFile);
    EXPECT_EQ(o.outputFormat, 'N');
    EXPECT_EQ(o.bitDepth, 8);
    EXPECT_FALSE(o.outputAlpha);
    EXPECT_FALSE(o.display);
    EXPECT_FALSE(o.verbose);
    EXPECT_EQ(o.threads, 0);
    EXPECT_DOUBLE_EQ(o.clock, 0.0);
    EXPECT_TRUE(o.inputFile.empty());
    EXPECT_TRUE(o.outputFile.empty());
    EXPECT_TRUE(o.libraryPaths.empty());
    EXPECT_FALSE(parser.hasFatal());
}

// ---- image size ---------------------------------------------------------------------------------

TEST(Options, WidthAndHeightBySwitchAndKey) {
    OptionParser a = parse({"+W320", "-H240"});  // + and - mean the same for value switches
    EXPECT_EQ(a.options().width, 320);
    EXPECT_EQ(a.options().height, 240);
    EXPECT_QUIET(a);

    OptionParser b = parse({"+w64", "Width=32", "height=16"});  // letters and keys ignore case
    EXPECT_EQ(b.options().width, 32);
    EXPECT_EQ(b.options().height, 16);
    EXPECT_QUIET(b);
}

TEST(Options, MalformedWidthIsFatalAndNamesTheSwitch) {
    OptionParser letters = parse({"+Wabc"});
    EXPECT_TRUE(letters.hasFatal());
    EXPECT_TRUE(said(letters, true, "+Wabc: +W needs a whole number, not 'abc'")) << allMessages(letters);
    EXPECT_EQ(letters.options().width, 160);

    EXPECT_TRUE(said(parse({"+W-5"}), true, "+W must be at least 1, not -5"));
    EXPECT_TRUE(said(parse({"+W0"}), true, "at least 1"));
    EXPECT_TRUE(said(parse({"+W"}), true, "+W needs a value"));
    EXPECT_TRUE(said(parse({"Width="}), true, "Width needs a whole number, not ''"));
    EXPECT_TRUE(said(parse({"+H.5"}), true, "+H needs a whole number"));
}

TEST(Options, TrailingTextAfterANumberIsWarnedAndDropped) {
    OptionParser parser = parse({"+W320x"});  // POV-Ray's sscanf reads 320 and stops
    EXPECT_EQ(parser.options().width, 320);
    EXPECT_FALSE(parser.hasFatal());
    EXPECT_TRUE(said(parser, false, "ignoring 'x'"));
}

// ---- anti-aliasing ------------------------------------------------------------------------------

TEST(Options, AntialiasSwitchSetsThresholdAndTurnsItOn) {
    EXPECT_TRUE(parse({"+A"}).options().antialias);
    EXPECT_DOUBLE_EQ(parse({"+A"}).options().antialiasThreshold, 0.3);

    OptionParser on = parse({"+A0.1"});
    EXPECT_TRUE(on.options().antialias);
    EXPECT_DOUBLE_EQ(on.options().antialiasThreshold, 0.1);
    EXPECT_QUIET(on);

    OptionParser off = parse({"-A0.2"});  // off, with the threshold kept for later
    EXPECT_FALSE(off.options().antialias);
    EXPECT_DOUBLE_EQ(off.options().antialiasThreshold, 0.2);

    OptionParser again = parse({"-A0.2", "+A"});
    EXPECT_TRUE(again.options().antialias);
    EXPECT_DOUBLE_EQ(again.options().antialiasThreshold, 0.2);

    EXPECT_FALSE(parse({"+A0.5", "-A"}).options().antialias);
    EXPECT_TRUE(said(parse({"+Axyz"}), true, "+A needs a number"));
}

TEST(Options, AntialiasKeysAreSeparate) {
    OptionParser threshold = parse({"Antialias_Threshold=0.5"});  // does not turn anti-aliasing on
    EXPECT_FALSE(threshold.options().antialias);
    EXPECT_DOUBLE_EQ(threshold.options().antialiasThreshold, 0.5);
    EXPECT_TRUE(parse({"Antialias=on"}).options().antialias);
    EXPECT_FALSE(parse({"+A", "Antialias=off"}).options().antialias);
}

TEST(Options, SamplingMethodAndDepth) {
    EXPECT_EQ(parse({"+AM2"}).options().samplingMethod, 2);
    EXPECT_EQ(parse({"Sampling_Method=2", "+am1"}).options().samplingMethod, 1);
    EXPECT_TRUE(said(parse({"+AMx"}), true, "+AM needs a whole number, not 'x'"));
    OptionParser three = parse({"+AM3"});  // POV-Ray accepts it and uses method 2
    EXPECT_EQ(three.options().samplingMethod, 2);
    EXPECT_TRUE(said(three, false, "+AM must be 1 to 2"));
    EXPECT_FALSE(parse({"+AM2"}).options().antialias);  // choosing a method does not turn AA on

    EXPECT_EQ(parse({"+R4"}).options().antialiasDepth, 4);
    EXPECT_EQ(parse({"Antialias_Depth=2"}).options().antialiasDepth, 2);
    EXPECT_EQ(parse({"+R0"}).options().antialiasDepth, 1);  // POV-Ray clamps to 1..9
    EXPECT_EQ(parse({"+R10"}).options().antialiasDepth, 9);
    EXPECT_TRUE(said(parse({"+R10"}), false, "+R must be 1 to 9; using 9"));
}

TEST(Options, Jitter) {
    EXPECT_FALSE(parse({"-J"}).options().jitter);
    EXPECT_TRUE(parse({"-J", "+J"}).options().jitter);

    OptionParser amount = parse({"-J", "+J0.5"});
    EXPECT_TRUE(amount.options().jitter);
    EXPECT_DOUBLE_EQ(amount.options().jitterAmount, 0.5);

    OptionParser later = parse({"-J0.25"});
    EXPECT_FALSE(later.options().jitter);
    EXPECT_DOUBLE_EQ(later.options().jitterAmount, 0.25);

    EXPECT_FALSE(parse({"+J0"}).options().jitter);  // an amount <= 0 turns jitter off
    EXPECT_FALSE(parse({"Jitter_Amount=0"}).options().jitter);
    EXPECT_TRUE(parse({"Jitter_Amount=0.7"}).options().jitter);
    EXPECT_FALSE(parse({"Jitter=off"}).options().jitter);
}

TEST(Options, AntialiasGamma) {
    EXPECT_DOUBLE_EQ(*parse({"+AG1.8"}).options().antialiasGamma, 1.8);
    EXPECT_DOUBLE_EQ(*parse({"Antialias_Gamma=2.2"}).options().antialiasGamma, 2.2);
    EXPECT_TRUE(said(parse({"+AG0"}), true, "+AG must be positive"));
}

// ---- output -------------------------------------------------------------------------------------

TEST(Options, EveryOutputFileTypeLetter) {
    for (char letter : std::string("BCEHJNPT")) {
        OptionParser upper = parse({std::string("+F") + letter});
        EXPECT_EQ(upper.options().outputFormat, letter);
        EXPECT_QUIET(upper);
        OptionParser lower = parse({std::string("+f") + char(std::tolower(letter))});
        EXPECT_EQ(lower.options().outputFormat, letter);
        OptionParser key = parse({std::string("Output_File_Type=") + letter});
        EXPECT_EQ(key.options().outputFormat, letter);
    }
}

TEST(Options, OutputFileTypeSwitchForms) {
    OptionParser deep = parse({"+FN16"});
    EXPECT_EQ(deep.options().outputFormat, 'N');
    EXPECT_EQ(deep.options().bitDepth, 16);
    EXPECT_TRUE(deep.options().outputToFile);
    EXPECT_EQ(parse({"+FP12"}).options().bitDepth, 12);

    OptionParser none = parse({"-F"});
    EXPECT_FALSE(none.options().outputToFile);
    EXPECT_EQ(none.options().outputFormat, 'N');

    OptionParser later = parse({"-FT"});  // off, but Targa if turned on again
    EXPECT_FALSE(later.options().outputToFile);
    EXPECT_EQ(later.options().outputFormat, 'T');
    OptionParser again = parse({"-FT", "+F"});
    EXPECT_TRUE(again.options().outputToFile);
    EXPECT_EQ(again.options().outputFormat, 'T');

    EXPECT_FALSE(parse({"Output_To_File=off"}).options().outputToFile);
    EXPECT_TRUE(parse({"Output_To_File=off", "+F"}).options().outputToFile);
}

TEST(Options, BadOutputFileTypesAreFatal) {
    EXPECT_TRUE(said(parse({"+FX"}), true, "unknown output file type 'X'"));
    EXPECT_TRUE(said(parse({"+FS"}), true, "unknown output file type 'S'"));  // Debian's build has none
    EXPECT_TRUE(said(parse({"Output_File_Type=q"}), true, "unknown output file type 'q'"));
    EXPECT_TRUE(said(parse({"Output_File_Type="}), true, "unknown output file type"));
    EXPECT_TRUE(said(parse({"+FN8x"}), true, "+FN may be followed by a bit depth or 'g', not '8x'"));
    EXPECT_TRUE(said(parse({"+FNx"}), true, "not 'x'"));
    EXPECT_TRUE(said(parse({"+FTg"}), true, "grayscale output needs PNG or PPM"));
    EXPECT_TRUE(said(parse({"+FNg"}), false, "grayscale output is not supported"));
}

TEST(Options, BitDepth) {
    // The key takes the letter only: Debian's povray.ini says N8, and Output_File_Type=N16 gives 8 bits.
    EXPECT_EQ(parse({"Output_File_Type=N16"}).options().bitDepth, 8);
    EXPECT_EQ(parse({"Bits_Per_Color=12"}).options().bitDepth, 12);
    EXPECT_EQ(parse({"Bits_Per_Colour=10"}).options().bitDepth, 10);
    OptionParser low = parse({"+FN4"});
    EXPECT_EQ(low.options().bitDepth, 5);
    EXPECT_TRUE(said(low, false, "must be 5 to 16"));
}

TEST(Options, AlphaAndCompression) {
    EXPECT_TRUE(parse({"+UA"}).options().outputAlpha);
    EXPECT_FALSE(parse({"+UA", "-UA"}).options().outputAlpha);
    EXPECT_TRUE(parse({"Output_Alpha=yes"}).options().outputAlpha);
    EXPECT_EQ(parse({"Compression=90"}).options().compression, 90);
    EXPECT_EQ(parse({"Compression=120"}).options().compression, 100);
}

TEST(Options, InputAndOutputFileNames) {
    EXPECT_EQ(parse({"+Iscenes/a.pov"}).options().inputFile, "scenes/a.pov");
    EXPECT_EQ(parse({"Input_File_Name=b.pov"}).options().inputFile, "b.pov");
    EXPECT_EQ(parse({"scene.pov"}).options().inputFile, "scene.pov");  // a bare *.pov is the scene
    EXPECT_EQ(parse({"SCENE.POV"}).options().inputFile, "SCENE.POV");
    EXPECT_EQ(parse({"+I\"my scene.pov\""}).options().inputFile, "my scene.pov");
    EXPECT_EQ(parse({"+I'my scene.pov'"}).options().inputFile, "my scene.pov");
    EXPECT_EQ(parse({"+Oout.png"}).options().outputFile, "out.png");
    EXPECT_EQ(parse({"-O-"}).options().outputFile, "-");
    EXPECT_EQ(parse({"Output_File_Name=pics/"}).options().outputFile, "pics/");
    EXPECT_TRUE(parse({"+Ox.png", "Output_File_Name="}).options().outputFile.empty());
    EXPECT_TRUE(said(parse({"+O"}), true, "+O needs a value"));
}

TEST(Options, OneArgumentMayHoldSeveralItems) {
    OptionParser parser = parse({"+W8 +H6  -A0.1"});  // POV-Ray splits arguments at blanks
    EXPECT_EQ(parser.options().width, 8);
    EXPECT_EQ(parser.options().height, 6);
    EXPECT_DOUBLE_EQ(parser.options().antialiasThreshold, 0.1);
    EXPECT_QUIET(parser);
}

TEST(Options, DefaultOutputFileFollowsTheScene) {
    Options o;
    o.inputFile = "scenes/a.pov";
    EXPECT_EQ(defaultOutputFile(o), "scenes/a.png");  // next to the scene, as povray writes it
    o.outputFormat = 'T';
    EXPECT_EQ(defaultOutputFile(o), "scenes/a.tga");
    o.outputFormat = 'C';
    EXPECT_EQ(defaultOutputFile(o), "scenes/a.tga");
    o.outputFormat = 'J';
    EXPECT_EQ(defaultOutputFile(o), "scenes/a.jpg");
    o.inputFile = "/abs/b.x.pov";
    o.outputFormat = 'E';
    EXPECT_EQ(defaultOutputFile(o), "/abs/b.x.exr");
    o.inputFile = "c.inc";
    o.outputFormat = 'H';
    EXPECT_EQ(defaultOutputFile(o), "c.hdr");
    o.inputFile.clear();
    o.outputFormat = 'N';
    EXPECT_EQ(defaultOutputFile(o), "object.png");  // POV-Ray's default scene name
}

TEST(Options, DefaultOutputFileWithPlusO) {
    Options o;
    o.inputFile = "scenes/a.pov";
    o.outputFile = "renders/";  // a directory: the scene's name goes in it
    EXPECT_EQ(defaultOutputFile(o), "renders/a.png");
    o.outputFile = "renders";  // no slash: a file name, even if such a directory exists
    EXPECT_EQ(defaultOutputFile(o), "renders.png");
    o.outputFile = "foo.png";
    EXPECT_EQ(defaultOutputFile(o), "foo.png");
    o.outputFile = "foo.PNG";  // povray compares case-sensitively
    EXPECT_EQ(defaultOutputFile(o), "foo.PNG.png");
    o.outputFile = "foo.tga";
    EXPECT_EQ(defaultOutputFile(o), "foo.tga.png");
    o.outputFile = "-";
    EXPECT_EQ(defaultOutputFile(o), "-");  // standard output
    o.outputFile = "x.ppm";
    o.outputFormat = 'P';
    EXPECT_EQ(defaultOutputFile(o), "x.ppm");
}

TEST(Options, FormatExtensions) {
    EXPECT_EQ(formatExtension('N'), ".png");
    EXPECT_EQ(formatExtension('P'), ".ppm");
    EXPECT_EQ(formatExtension('B'), ".bmp");
    EXPECT_EQ(formatExtension('t'), ".tga");
    EXPECT_EQ(formatExtension('Z'), "");
}

// ---- display, verbosity, threads, clock, gamma --------------------------------------------------

TEST(Options, DisplayVerbosePause) {
    EXPECT_TRUE(parse({"+D"}).options().display);
    EXPECT_FALSE(parse({"+D", "-D"}).options().display);
    EXPECT_TRUE(parse({"+D0T"}).options().display);  // mode and palette letters are accepted
    EXPECT_FALSE(parse({"+D", "-DGT"}).options().display);
    EXPECT_TRUE(parse({"Display=on"}).options().display);
    OptionParser mode = parse({"Video_Mode=1", "Palette=T"});
    EXPECT_FALSE(mode.options().display);
    EXPECT_QUIET(mode);

    EXPECT_TRUE(parse({"+V"}).options().verbose);
    EXPECT_FALSE(parse({"Verbose=on", "-V"}).options().verbose);
    EXPECT_TRUE(parse({"+P"}).options().pauseWhenDone);
    EXPECT_TRUE(parse({"Pause_When_Done=true"}).options().pauseWhenDone);
}

TEST(Options, WorkThreads) {
    EXPECT_EQ(parse({"+WT4"}).options().threads, 4);
    EXPECT_EQ(parse({"Work_Threads=2"}).options().threads, 2);
    EXPECT_EQ(parse({"+W100"}).options().threads, 0);  // W is not WT
    EXPECT_TRUE(said(parse({"+WT"}), true, "+WT needs a value"));
    EXPECT_TRUE(said(parse({"+WTx"}), true, "+WT needs a whole number"));
    EXPECT_TRUE(said(parse({"+WT-1"}), true, "must be 0"));
    EXPECT_EQ(parse({"+WT1000"}).options().threads, 512);
}

TEST(Options, Clock) {
    EXPECT_DOUBLE_EQ(parse({"+K1.5"}).options().clock, 1.5);
    EXPECT_DOUBLE_EQ(parse({"Clock=2.25"}).options().clock, 2.25);
    EXPECT_DOUBLE_EQ(parse({"+K-2"}).options().clock, -2);
    EXPECT_DOUBLE_EQ(parse({"+K.5"}).options().clock, 0.5);
    EXPECT_TRUE(said(parse({"+Kabc"}), true, "+K needs a number, not 'abc'"));
}

TEST(Options, DisplayAndFileGamma) {
    EXPECT_DOUBLE_EQ(*parse({"Display_Gamma=2.2"}).options().displayGamma, 2.2);
    EXPECT_FALSE(parse({"Display_Gamma=2.2", "Display_Gamma=sRGB"}).options().displayGamma);
    EXPECT_TRUE(said(parse({"Display_Gamma=abc"}), true, "Display_Gamma must be sRGB or a positive number"));
    EXPECT_TRUE(said(parse({"Display_Gamma=0"}), true, "positive"));

    EXPECT_EQ(*parse({"File_Gamma=sRGB"}).options().fileGamma, "sRGB");
    EXPECT_EQ(*parse({"File_Gamma=srgb"}).options().fileGamma, "sRGB");
    EXPECT_EQ(*parse({"File_Gamma=1.8"}).options().fileGamma, "1.8");
    EXPECT_TRUE(said(parse({"File_Gamma=bt709"}), true, "File_Gamma must be sRGB"));  // not in 3.7
    EXPECT_TRUE(said(parse({"File_Gamma=-2"}), true, "File_Gamma must be sRGB"));
}

TEST(Options, LibraryPathsAccumulateOnce) {
    OptionParser parser = parse({"+L/a", "Library_Path=/b", "+L/a", "/c/", "-L/d"});
    std::vector<fs::path> expected{"/a", "/b", "/c/", "/d"};
    EXPECT_EQ(parser.options().libraryPaths, expected);
    EXPECT_QUIET(parser);
}

TEST(Options, IncludeHeaderAndVersion) {
    EXPECT_EQ(parse({"+HIdefs.inc"}).options().includeHeader, "defs.inc");
    EXPECT_EQ(parse({"Include_Header=x.inc"}).options().includeHeader, "x.inc");
    EXPECT_DOUBLE_EQ(*parse({"+MV3.5"}).options().languageVersion, 3.5);
    EXPECT_DOUBLE_EQ(*parse({"Version=3.7"}).options().languageVersion, 3.7);
}

TEST(Options, HelpAndVersionRequests) {
    for (const char* help : {"-h", "-?", "--help", "-help"})
        EXPECT_TRUE(parse({help}).options().showHelp) << help;
    for (const char* version : {"--version", "-version", "--V"})
        EXPECT_TRUE(parse({version}).options().showVersion) << version;
    EXPECT_TRUE(said(parse({"+H"}), true, "+H needs a value"));  // as povray: not a help request
    OptionParser both = parse({"-h", "+W99"});
    EXPECT_TRUE(both.options().showHelp);
    EXPECT_EQ(both.options().width, 99);
}

// ---- Declare ------------------------------------------------------------------------------------

TEST(Options, DeclareNumbers) {
    OptionParser parser = parse({"Declare=Foo=3.5", "declare=n=1e3"});
    ASSERT_EQ(parser.options().declarations.size(), 2u);
    const auto& foo = parser.options().declarations[0];
    EXPECT_EQ(foo.name, "Foo");
    EXPECT_EQ(foo.value, "3.5");
    EXPECT_FALSE(foo.isString);
    EXPECT_DOUBLE_EQ(foo.number, 3.5);
    EXPECT_EQ(parser.options().declarations[1].name, "n");  // identifiers keep their case
    EXPECT_DOUBLE_EQ(parser.options().declarations[1].number, 1000);
    EXPECT_QUIET(parser);
}

TEST(Options, DeclareNonNumbersAsPovRayDoes) {
    OptionParser word = parse({"Declare=N=abc"});  // POV-Ray's atof gives 0
    ASSERT_EQ(word.options().declarations.size(), 1u);
    EXPECT_DOUBLE_EQ(word.options().declarations[0].number, 0);
    EXPECT_TRUE(said(word, false, "'abc' is not a number"));

    OptionParser expression = parse({"Declare=N=2*3"});
    EXPECT_DOUBLE_EQ(expression.options().declarations[0].number, 2);
    EXPECT_FALSE(expression.hasFatal());
}

TEST(Options, DeclareStrings) {
    OptionParser cli = parse({"Declare='Bar=\"hello world\"'"});  // the shell's Declare='Bar="hello world"'
    ASSERT_EQ(cli.options().declarations.size(), 1u);
    EXPECT_TRUE(cli.options().declarations[0].isString);
    EXPECT_EQ(cli.options().declarations[0].text, "hello world");
    EXPECT_QUIET(cli);

    OptionParser file = ini("Declare=Bar=\"hi; there\"  ; comment\n");
    ASSERT_EQ(file.options().declarations.size(), 1u);
    EXPECT_EQ(file.options().declarations[0].text, "hi; there");
    EXPECT_QUIET(file);
}

TEST(Options, DeclareFirstWins) {
    OptionParser parser = parse({"Declare=Foo=7", "Declare=Foo=8"});  // what POV-Ray 3.7 does
    ASSERT_EQ(parser.options().declarations.size(), 1u);
    EXPECT_DOUBLE_EQ(parser.options().declarations[0].number, 7);
    EXPECT_TRUE(said(parser, false, "keeps the first value"));
}

TEST(Options, DeclareWithoutValueIsIgnored) {
    for (const char* bad : {"Declare=N", "Declare=N=", "Declare=2x=1"}) {
        OptionParser parser = parse({bad});
        EXPECT_TRUE(parser.options().declarations.empty()) << bad;
        EXPECT_FALSE(parser.hasFatal()) << bad;
        EXPECT_FALSE(parser.messages().empty()) << bad;
    }
}

// ---- render region ------------------------------------------------------------------------------

RenderRegion region(std::initializer_list<std::string> arguments) {
    OptionParser parser = parse(arguments);
    std::string error;
    std::optional<RenderRegion> result = renderRegion(parser.options(), &error);
    EXPECT_TRUE(result) << error;
    return result.value_or(RenderRegion{});
}

void expectRegion(const RenderRegion& r, int left, int top, int right, int bottom) {
    EXPECT_EQ(r.left, left);
    EXPECT_EQ(r.top, top);
    EXPECT_EQ(r.right, right);
    EXPECT_EQ(r.bottom, bottom);
}

TEST(Options, RegionBoundsAreStored) {
    OptionParser parser = parse({"+SR0.25", "End_Row=60", "+SC3", "Start_Column=0.5", "+EC0.75"});
    EXPECT_TRUE(parser.options().startRow.given);
    EXPECT_DOUBLE_EQ(parser.options().startRow.value, 0.25);
    EXPECT_DOUBLE_EQ(parser.options().endRow.value, 60);
    EXPECT_DOUBLE_EQ(parser.options().startColumn.value, 0.5);
    EXPECT_DOUBLE_EQ(parser.options().endColumn.value, 0.75);
    EXPECT_FALSE(OptionParser().options().endColumn.given);
}

TEST(Options, RenderRegionFollowsPovRaysRule) {
    // Each expectation is what povray 3.7 reports for a 10x10 image ("rows 6 to 10", 1-based).
    expectRegion(region({"+W10", "+H10"}), 0, 0, 10, 10);
    expectRegion(region({"+W10", "+H10", "+SR0.5"}), 0, 5, 10, 10);
    expectRegion(region({"+W10", "+H10", "+SR0.1"}), 0, 1, 10, 10);
    expectRegion(region({"+W10", "+H10", "+SR1"}), 0, 0, 10, 10);    // start 1: the first row
    expectRegion(region({"+W10", "+H10", "+SR1.0"}), 0, 0, 10, 10);  // the same number
    expectRegion(region({"+W10", "+H10", "+SR2"}), 0, 1, 10, 10);
    expectRegion(region({"+W10", "+H10", "+SR1.5"}), 0, 0, 10, 10);
    expectRegion(region({"+W10", "+H10", "+ER1"}), 0, 0, 10, 10);    // end 1: the whole image
    expectRegion(region({"+W10", "+H10", "+ER0.5"}), 0, 0, 10, 5);
    expectRegion(region({"+W10", "+H10", "+ER5"}), 0, 0, 10, 5);
    expectRegion(region({"+W10", "+H10", "+SC0.25", "+EC0.75"}), 2, 0, 7, 10);
    expectRegion(region({"+W10", "+H10", "+SC3", "+EC6"}), 2, 0, 6, 10);
    expectRegion(region({"+W10", "+H10", "End_Column=0.999"}), 0, 0, 9, 10);
    expectRegion(region({"+W10", "+H10", "Start_Row=0.3", "End_Row=0.7"}), 0, 3, 10, 6);  // 0.7f * 10 < 7
    expectRegion(region({"+W10", "+H10", "+SR6", "+ER3"}), 0, 5, 10, 5);  // empty, not an error
}

TEST(Options, RenderRegionOutsideTheImageIsAnError) {
    for (const char* bound : {"+SR20", "+SR-1", "+SC11", "+ER0", "+EC11", "+ER20"}) {
        OptionParser parser = parse({"+W10", "+H10", bound});
        std::string error;
        EXPECT_FALSE(renderRegion(parser.options(), &error)) << bound;
        EXPECT_NE(error.find("lies outside the 10x10 image"), std::string::npos) << error;
    }
}

// ---- booleans -----------------------------------------------------------------------------------

TEST(Options, BoolWords) {
    for (const char* yes : {"on", "On", "TRUE", "yes", "1"}) {
        OptionParser parser = parse({std::string("Antialias=") + yes});
        EXPECT_TRUE(parser.options().antialias) << yes;
        EXPECT_QUIET(parser);
    }
    for (const char* no : {"off", "OFF", "false", "No", "0"}) {
        OptionParser parser = parse({"+A", std::string("Antialias=") + no});
        EXPECT_FALSE(parser.options().antialias) << no;
        EXPECT_QUIET(parser);
    }
}

TEST(Options, OtherBoolValuesAreReadAsPovRayReadsThem) {
    OptionParser maybe = parse({"Antialias=maybe"});
    EXPECT_FALSE(maybe.options().antialias);
    EXPECT_TRUE(said(maybe, false, "read as off"));
    // POV-Ray compares only the shorter word's letters: "onion" starts like "on", and "" like all.
    EXPECT_TRUE(parse({"Antialias=onion"}).options().antialias);
    EXPECT_TRUE(parse({"Antialias=y"}).options().antialias);
    OptionParser empty = parse({"Antialias="});
    EXPECT_TRUE(empty.options().antialias);
    EXPECT_TRUE(said(empty, false, "read as on"));
}

// ---- what povtrace does not do ------------------------------------------------------------------

TEST(Options, UnknownSwitchesAndKeysWarn) {
    OptionParser parser = parse({"+ZZ", "Foo=3", "+W100"});
    EXPECT_FALSE(parser.hasFatal());
    EXPECT_TRUE(said(parser, false, "+ZZ: unknown switch '+ZZ', ignored"));
    EXPECT_TRUE(said(parser, false, "Foo=3: unknown key 'Foo', ignored"));
    EXPECT_EQ(parser.options().width, 100);
    EXPECT_TRUE(said(parse({"+UAX"}), false, "unknown switch"));  // UA takes no value
}

TEST(Options, PovRayOptionsThatDoNotChangeThePictureAreSilent) {
    OptionParser parser = parse({"+MB25", "-MB", "-UR", "+SU", "+UL", "+UV", "+UD", "+X", "-X100", "+GA",
                                 "-GS", "+GWwarn.out", "+GP", "+WL5", "+BS16", "+BM2", "+RS3", "+RP2", "+HR",
                                 "+SP16", "+EP1", "+MI256", "+Q9", "+Q11", "-C", "+KFI1", "+KI0", "+KF1",
                                 "+KC", "+SF0.5", "+EF0.5", "+STP2", "+RVP", "+RTR", "+UO", "+CC", "-TH",
                                 "-UF", "+KFF-1"});
    EXPECT_QUIET(parser);
    OptionParser keys = ini("Bounding=on\nBounding_Threshold=3\nBounding_Method=1\nLight_Buffer=off\n"
                            "Vista_Buffer=off\nRemove_Bounds=on\nSplit_Unions=off\nTest_Abort=on\n"
                            "Test_Abort_Count=100\nAll_Console=On\nDebug_Console=off\nWarning_File=w.out\n"
                            "Render_Block_Size=32\nBSP_MaxDepth=128\nBSP_MissChance=0.2\nQuality=9\n"
                            "Continue_Trace=off\nCreate_Ini=off\nPre_Frame_Command=\nPre_Frame_Return=\n"
                            "Pre_Scene_Return=-q\nInitial_Frame=1\nFinal_Frame=-1\nCyclic_Animation=off\n"
                            "Field_Render=off\nDither=off\nDither_Method=FS\nHigh_Reproducibility=off\n"
                            "Radiosity_File_Name=r.rad\nRadiosity_From_File=off\nWarning_Level=10\n");
    EXPECT_QUIET(keys);
}

TEST(Options, PovRayOptionsThatPovtraceLacksWarn) {
    for (const char* argument : {"+C", "+UF", "+GIrerun.ini", "+TH", "+RFI", "+RFO", "+Q4",
                                 "Create_Ini=on", "Dither=on", "Grayscale_Output=on", "Quality=2",
                                 "Pre_Scene_Command=make", "Buffer_Output=on", "Histogram_Type=C"}) {
        OptionParser parser = parse({argument});
        EXPECT_FALSE(parser.hasFatal()) << argument;
        EXPECT_EQ(parser.messages().size(), 1u) << argument << "\n" << allMessages(parser);
    }
    EXPECT_TRUE(said(parse({"+Qabc"}), true, "+Q needs a whole number"));  // still checked
}

// ---- INI syntax ---------------------------------------------------------------------------------

TEST(Options, IniKeysCommentsAndBlankLines) {
    OptionParser parser = ini("; a comment\n"
                              "# another\n"
                              "// and one written the C++ way\n"
                              "\n"
                              "   Width = 320   ; trailing comment\n"
                              "height=240 # trailing hash comment\n"
                              "ANTIALIAS\t=\tOn\n");
    EXPECT_EQ(parser.options().width, 320);
    EXPECT_EQ(parser.options().height, 240);
    EXPECT_TRUE(parser.options().antialias);
    EXPECT_QUIET(parser);
}

TEST(Options, IniSwitchLines) {
    OptionParser parser = ini("+W80 +H60 -J ; switches, several to a line\n+A0.2\n");
    EXPECT_EQ(parser.options().width, 80);
    EXPECT_EQ(parser.options().height, 60);
    EXPECT_FALSE(parser.options().jitter);
    EXPECT_TRUE(parser.options().antialias);
    EXPECT_DOUBLE_EQ(parser.options().antialiasThreshold, 0.2);
    EXPECT_QUIET(parser);
}

TEST(Options, IniLineEndingsAndByteOrderMark) {
    OptionParser parser = ini("\xEF\xBB\xBFWidth=10\r\nHeight=20\rVerbose=on");
    EXPECT_EQ(parser.options().width, 10);
    EXPECT_EQ(parser.options().height, 20);
    EXPECT_TRUE(parser.options().verbose);
    EXPECT_QUIET(parser);
}

TEST(Options, IniQuotedAndUnquotedValues) {
    OptionParser parser = ini("Library_Path=\"/tmp/with space\"\n"
                              "Library_Path='/tmp/single'\n"
                              "Output_File_Name=out file.png ; blanks in an unquoted path\n"
                              "Input_File_Name=\"a;b#c.pov\"\n");
    std::vector<fs::path> paths{"/tmp/with space", "/tmp/single"};
    EXPECT_EQ(parser.options().libraryPaths, paths);
    EXPECT_EQ(parser.options().outputFile, "out file.png");
    EXPECT_EQ(parser.options().inputFile, "a;b#c.pov");
    EXPECT_QUIET(parser);
}

TEST(Options, IniValueLists) {
    OptionParser parser = ini("Library_Path=/a, /b,\"/c d\"\nAntialias_Threshold=0.2,0.4\n");
    std::vector<fs::path> paths{"/a", "/b", "/c d"};
    EXPECT_EQ(parser.options().libraryPaths, paths);
    EXPECT_DOUBLE_EQ(parser.options().antialiasThreshold, 0.4);  // each value in turn: the last wins
}

TEST(Options, IniOneSettingPerLine) {
    // POV-Ray drops what follows a value; povtrace says so.
    OptionParser parser = ini("Width=20 +H10\nHeight=30 Width=40\n");
    EXPECT_EQ(parser.options().width, 20);
    EXPECT_EQ(parser.options().height, 30);
    EXPECT_TRUE(said(parser, false, "test.ini:1: ignoring '+H10' after Width's value"));
    EXPECT_TRUE(said(parser, false, "test.ini:2: ignoring 'Width=40'"));
}

TEST(Options, IniMessagesCarryFileAndLine) {
    OptionParser parser = ini("Width=10\nFoo=1\n+ZZ\nHeight=abc\n");
    EXPECT_TRUE(said(parser, false, "test.ini:2: unknown key 'Foo', ignored"));
    EXPECT_TRUE(said(parser, false, "test.ini:3: unknown switch '+ZZ', ignored"));
    EXPECT_TRUE(said(parser, true, "test.ini:4: Height needs a whole number, not 'abc'"));
}

const char* const kSections = "+W120 +H100 ; unlabelled\n"
                              "Antialias=on\n"
                              "[Low]\n"
                              "+W80 +H60\n"
                              "[Med]\n"
                              "Width=320\n"
                              "[Really High]\n"
                              "+W800 +H600\n"
                              "[Tail] +W7\n";

TEST(Options, IniWithoutSectionReadsOnlyTheTop) {
    OptionParser parser = ini(kSections);
    EXPECT_EQ(parser.options().width, 120);
    EXPECT_EQ(parser.options().height, 100);
    EXPECT_QUIET(parser);
}

TEST(Options, IniSectionAddsToTheTop) {
    // povray 3.7 reads the unlabelled top and then the section (its manual says the top is skipped).
    OptionParser med = ini(kSections, "Med");
    EXPECT_EQ(med.options().width, 320);
    EXPECT_EQ(med.options().height, 100);
    EXPECT_TRUE(med.options().antialias);
    EXPECT_QUIET(med);

    EXPECT_EQ(ini(kSections, "low").options().width, 80);  // labels ignore case
    EXPECT_EQ(ini(kSections, "Really High").options().height, 600);
    EXPECT_EQ(ini(kSections, "tail").options().width, 7);  // settings may follow the label
}

TEST(Options, IniMissingSectionWarns) {
    OptionParser parser = ini(kSections, "Nope");
    EXPECT_EQ(parser.options().width, 120);
    EXPECT_FALSE(parser.hasFatal());
    EXPECT_TRUE(said(parser, false, "no section [Nope]"));
}

TEST(Options, IniFileFromDisk) {
    TempFile file("render.ini", "Width=33\nHeight=22\n[Big]\nWidth=330\n");
    OptionParser parser;
    parser.parseIniFile(file.path());
    EXPECT_EQ(parser.options().width, 33);
    parser.parseIniFile(file.path(), "big");
    EXPECT_EQ(parser.options().width, 330);
    EXPECT_QUIET(parser);

    OptionParser bad;
    bad.parseIniFile(file.path().string() + ".missing");
    EXPECT_TRUE(said(bad, true, "cannot open INI file '" + file.path().string() + ".missing'"));
}

TEST(Options, IniFileMessagesNameTheFile) {
    TempFile file("bad.ini", "Width=1\n\nWidth=x\n");
    OptionParser parser;
    parser.parseIniFile(file.path());
    EXPECT_TRUE(said(parser, true, file.path().string() + ":3: Width needs a whole number"));
}

TEST(Options, IniArgumentsAreReadInPlace) {
    std::string res = (kData / "opt_res.ini").string();
    OptionParser parser = parse({"+W5", res, "+H7"});
    EXPECT_EQ(parser.options().width, 120);
    EXPECT_EQ(parser.options().height, 7);
    EXPECT_QUIET(parser);

    EXPECT_EQ(parse({res + "[Med]"}).options().width, 320);
    EXPECT_EQ(parse({res + "[Really High]"}).options().width, 800);  // one argument, blank and all
    EXPECT_EQ(parse({"\"" + res + "[Really High]\""}).options().width, 800);
    EXPECT_EQ(parse({(kData / "opt_res").string() + "[Low]"}).options().width, 80);  // .ini assumed
}

TEST(Options, MissingIniArgumentIsFatal) {
    OptionParser parser = parse({"no_such_options_file.ini"});
    EXPECT_TRUE(said(parser, true, "options_file.ini: cannot open INI file 'no_such_options_file.ini'"))
        << allMessages(parser);
    EXPECT_TRUE(said(parse({"no_such_options_file"}), true, "cannot open INI file"));  // not a scene
    EXPECT_TRUE(said(parse({"file.ini[Low"}), true, "lacks the ']'"));
}

TEST(Options, NestedIniFilesAreFoundOnTheLibraryPath) {
    OptionParser parser = parse({"+L" + kData.string(), "opt_outer"});
    EXPECT_EQ(parser.options().width, 80);   // from opt_res.ini[Low], read last
    EXPECT_EQ(parser.options().height, 60);
    EXPECT_TRUE(parser.options().verbose);   // from opt_inner.ini
    EXPECT_TRUE(parser.options().antialias); // opt_res.ini's unlabelled top
    EXPECT_QUIET(parser);
}

TEST(Options, NestedIniProblems) {
    OptionParser loop = parse({"+L" + kData.string(), "opt_loop.ini"});
    EXPECT_TRUE(said(loop, true, "nested more than 10 deep"));

    OptionParser broken = parse({"+L" + kData.string(), "opt_broken_nest.ini"});
    EXPECT_EQ(broken.options().width, 10);
    EXPECT_TRUE(said(broken, true, "opt_broken_nest.ini:2: cannot open INI file 'no_such_options_file.ini'"))
        << allMessages(broken);
}

TEST(Options, IniLinesMayNameTheSceneAndLibraryPaths) {
    OptionParser parser = ini("scene.pov\n/usr/local/include/\n\"my scene.pov\"\n");
    EXPECT_EQ(parser.options().inputFile, "my scene.pov");
    ASSERT_EQ(parser.options().libraryPaths.size(), 1u);
    EXPECT_EQ(parser.options().libraryPaths[0], "/usr/local/include/");
}

TEST(Options, DebiansPovrayIniGivesPovraysDefaults) {
    OptionParser parser;
    parser.parseIniFile(kData / "debian_povray.ini");
    const Options& o = parser.options();
    EXPECT_EQ(o.width, 800);
    EXPECT_EQ(o.height, 600);
    EXPECT_TRUE(o.display);
    EXPECT_TRUE(o.verbose);
    EXPECT_TRUE(o.outputToFile);
    EXPECT_EQ(o.outputFormat, 'N');
    EXPECT_EQ(o.bitDepth, 8);
    ASSERT_EQ(o.libraryPaths.size(), 3u);
    EXPECT_EQ(o.libraryPaths[2], "/usr/share/povray-3.7/include");
    EXPECT_QUIET(parser);
}

TEST(Options, ReadDefaultIniUsesPovini) {
    TempFile file("povini.ini", "Width=321\nHeight=123\n");
    setenv("POVINI", file.path().c_str(), 1);
    setenv("POVINC", "/opt/povinc", 1);
    OptionParser parser;
    parser.readDefaultIni();
    unsetenv("POVINI");
    unsetenv("POVINC");
    EXPECT_EQ(parser.options().width, 321);
    EXPECT_EQ(parser.options().height, 123);
    std::vector<fs::path> paths{"/opt/povinc"};  // added after the INI file, as povray does
    EXPECT_EQ(parser.options().libraryPaths, paths);
    EXPECT_QUIET(parser);
}

}  // namespace
}  // namespace povtrace

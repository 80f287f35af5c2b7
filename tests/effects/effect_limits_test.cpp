// User effects and inputs that once ran away are refused with a message and exit status 1,
// quickly (too many samplers for the device: tests/device_profiles/sampler_limit_test): a source
// past the size limit, a macro bomb, an array past the element limit (arrays
// inside structs and arrays of structs counted whole), and --effect or
// --assets naming a FIFO (read forever before), /dev/zero or a folder. Each hostile input is
// made in the test's own folder.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "effects_support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace crystals::test;

namespace {

class EffectLimits : public EffectsTest {
  protected:
    // An effect reading the screen, with `declarations` and `body` added.
    fs::path write(const std::string& name, const std::string& declarations,
                   const std::string& body) const {
        const fs::path path = workDir() / name;
        std::ofstream(path) << "#version 330 core\nin vec2 TexCoords;\nout vec4 FragColor;\n"
                            << declarations << "void main() {\n    vec4 c = vec4(0.0);\n"
                            << body << "    FragColor = c;\n}\n";
        return path;
    }
    // A run with ARGS expected to fail with exit status 1 and no picture; its log.
    std::string refused(const std::vector<std::string>& args) const {
        const RunResult r = runCrystals("refused", args);
        EXPECT_EQ(r.status, 1) << r.log;
        EXPECT_FALSE(fs::exists(workDir() / "refused.png"));
        return r.log;
    }
    fs::path fifo() const {
        const fs::path path = workDir() / "fifo";
        EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
        return path;
    }
};

TEST_F(EffectLimits, SourcePastTheSizeLimitIsRefused) {
    std::string body;
    while (body.size() < 40 * 1024) body += "    c += sin(c * 1.0001 + TexCoords.x);\n";
    const fs::path path = write("long.frag", "", body);
    const std::string log = refused({"--effect", path.string()});
    EXPECT_CONTAINS(log, path.string() + ": " + std::to_string(fs::file_size(path)) +
                             " bytes, beyond the limit of 32768 bytes");
}

TEST_F(EffectLimits, ArrayPastTheElementLimitIsRefused) {
    const fs::path path = write("array.frag", "",
                                "    float a[100000000];\n    a[int(TexCoords.x)] = 1.0;\n"
                                "    c = vec4(a[3]);\n");
    const std::string log = refused({"--effect", path.string()});
    EXPECT_CONTAINS(log,
                    path.string() + ": an array of 100000000 elements, beyond the limit of 65536");
}

TEST_F(EffectLimits, ArraysInsideStructsCountTowardTheElementLimit) {
    // Each array is within the limit; an array of structs multiplies them, a struct sums them.
    const fs::path ofStructs = write("array_of_structs.frag", "struct S { float a[300]; };\n",
                                     "    S s[300];\n    s[int(TexCoords.x)].a[3] = 1.0;\n"
                                     "    c = vec4(s[2].a[3]);\n");
    EXPECT_CONTAINS(refused({"--effect", ofStructs.string()}),
                    ofStructs.string() + ": an array of 90000 elements, beyond the limit of 65536");
    const fs::path ofArrays =
        write("struct_of_arrays.frag", "struct T { vec4 a[40000]; vec4 b[40000]; };\n",
              "    T t;\n    t.a[int(TexCoords.x)] = vec4(1.0);\n    c = t.a[3] + t.b[3];\n");
    EXPECT_CONTAINS(refused({"--effect", ofArrays.string()}),
                    ofArrays.string() + ": a struct of 80000 elements, beyond the limit of 65536");
}

// 700 bytes of nested doubling #defines: 5.7 s and gigabytes in glslang before, now refused
// before its preprocessor runs.
TEST_F(EffectLimits, MacroBombIsRefused) {
    std::string declarations = "uniform sampler2D screenTexture;\n#define A0 TexCoords.x\n";
    for (int i = 1; i <= 26; ++i)
        declarations += "#define A" + std::to_string(i) + " (A" + std::to_string(i - 1) + " + A" +
                        std::to_string(i - 1) + ")\n";
    const fs::path path = write("bomb.frag", declarations, "    c = vec4(A26);\n");
    EXPECT_CONTAINS(refused({"--effect", path.string()}),
                    path.string() + ": its macros may expand it beyond the limit of 65536 tokens");
}

TEST_F(EffectLimits, UniformBlockPastTheLimitIsRefused) {
    const fs::path path =
        write("uniforms.frag", "uniform vec4 u[2000];\n", "    c = u[int(TexCoords.x * 10.0)];\n");
    const std::string log = refused({"--effect", path.string()});
    EXPECT_CONTAINS(log, path.string() + ": 32000 bytes of uniforms, beyond the ");
}

TEST_F(EffectLimits, EffectThatIsNotARegularFileIsRefused) {
    EXPECT_CONTAINS(refused({"--effect", fifo().string()}), "fifo: not a regular file (a FIFO)");
    EXPECT_CONTAINS(refused({"--effect", "/dev/zero"}),
                    "/dev/zero: not a regular file (a character device)");
    EXPECT_CONTAINS(refused({"--effect", workDir().string()}),
                    workDir().string() + ": not a regular file (a directory)");
}

TEST_F(EffectLimits, AssetsThatAreNotARegularFileAreRefused) {
    EXPECT_CONTAINS(refused({"--assets", fifo().string()}),
                    "--assets: " + (workDir() / "fifo").string() + ": not a regular file (a FIFO)");
    EXPECT_CONTAINS(refused({"--assets", "/dev/zero"}),
                    "--assets: /dev/zero: not a regular file (a character device)");
}

}  // namespace

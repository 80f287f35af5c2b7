// The extractor of the documents' command examples (doc_examples.hpp) on small documents.
#include <gtest/gtest.h>

#include "doc_examples.hpp"

using namespace crystals::docs;

TEST(DocExtractor, ShellBlockCommandsWithTheirLines) {
    const Document d = parseMarkdown(
        "# Title\n"
        "\n"
        "```sh\n"
        "#!/bin/bash\n"
        "#SBATCH --array=0-3\n"
        "mkdir -p frames   # a comment stays\n"
        "\n"
        "crystals --headless \\\n"
        "    --out 'frames/f-%04d.png'\n"
        "```\n");
    ASSERT_TRUE(d.problems.empty()) << d.problems.front();
    ASSERT_EQ(d.blocks.size(), 1u);
    EXPECT_EQ(d.blocks[0].line, 3);
    EXPECT_EQ(d.blocks[0].language, "sh");
    ASSERT_EQ(d.blocks[0].commands.size(), 2u);
    EXPECT_EQ(d.blocks[0].commands[0].line, 6);
    EXPECT_EQ(d.blocks[0].commands[0].text, "mkdir -p frames   # a comment stays");
    EXPECT_EQ(d.blocks[0].commands[1].line, 8);
    EXPECT_EQ(d.blocks[0].commands[1].text,
              "crystals --headless \\\n    --out 'frames/f-%04d.png'");
    EXPECT_TRUE(d.blocks[0].skipReason.empty());
}

TEST(DocExtractor, ConsoleBlocksRunOnlyThePromptedLines) {
    const Document d = parseMarkdown(
        "```console\n"
        "$ resgen list a.res\n"
        "a\t2\t64\n"
        "$ resgen verify \\\n"
        "  a.res\n"
        "```\n");
    ASSERT_EQ(d.blocks.size(), 1u);
    ASSERT_EQ(d.blocks[0].commands.size(), 2u);
    EXPECT_EQ(d.blocks[0].commands[0].text, "resgen list a.res");
    EXPECT_EQ(d.blocks[0].commands[1].text, "resgen verify \\\n  a.res");
    EXPECT_EQ(d.blocks[0].commands[1].line, 4);
}

TEST(DocExtractor, OtherLanguagesHoldNoCommands) {
    const Document d = parseMarkdown(
        "```text\ncrystals [-f] [-a N]\n```\n"
        "~~~~glsl\n#version 330 core\n```\nstill inside\n~~~~\n"
        "```yaml title=\"job.yaml\"\nkind: Job\n```\n");
    ASSERT_TRUE(d.problems.empty()) << d.problems.front();
    ASSERT_EQ(d.blocks.size(), 3u);
    EXPECT_EQ(d.blocks[0].language, "text");
    EXPECT_EQ(d.blocks[1].language, "glsl");
    EXPECT_EQ(d.blocks[1].body, "#version 330 core\n```\nstill inside\n");
    EXPECT_EQ(d.blocks[2].language, "yaml");
    for (const Block& b : d.blocks) EXPECT_TRUE(b.commands.empty()) << b.language;
}

TEST(DocExtractor, TheMarkerSkipsABlockWithItsReason) {
    const Document d = parseMarkdown(
        "```sh\n#!/bin/bash\n# not run by the tests: needs a Slurm cluster\ncrystals -h\n```\n"
        "```yaml\n# not run by the tests: needs a Kubernetes cluster\nkind: Job\n```\n"
        "```sh\n# not run by the tests:\ncrystals -h\n```\n");
    ASSERT_EQ(d.blocks.size(), 3u);
    EXPECT_EQ(d.blocks[0].skipReason, "needs a Slurm cluster");
    EXPECT_EQ(d.blocks[0].commands.size(), 1u);
    EXPECT_EQ(d.blocks[1].skipReason, "needs a Kubernetes cluster");
    ASSERT_EQ(d.problems.size(), 1u);
    EXPECT_EQ(d.problems[0].rfind("line 11: ", 0), 0u) << d.problems[0];
}

TEST(DocExtractor, TheRunByMarkerNamesTheFolderWhoseTestRunsTheBlock) {
    const Document d = parseMarkdown(
        "```bash\n#SBATCH --array=0-3\n# run by tests/farm: under Slurm\nsh piece.sh\n```\n"
        "```yaml\n# run by tests/k8s\nkind: Job\n```\n"
        "```sh\n# run by hand\ncrystals -h\n```\n");
    ASSERT_TRUE(d.problems.empty()) << d.problems.front();
    ASSERT_EQ(d.blocks.size(), 3u);
    EXPECT_EQ(d.blocks[0].runBy, "tests/farm");
    EXPECT_EQ(d.blocks[0].skipReason, "run by tests/farm: under Slurm");
    EXPECT_EQ(d.blocks[0].commands.size(), 1u);
    EXPECT_EQ(d.blocks[1].runBy, "tests/k8s");
    EXPECT_EQ(d.blocks[1].skipReason, "run by tests/k8s");
    EXPECT_TRUE(d.blocks[2].runBy.empty());  // an ordinary comment
    EXPECT_TRUE(d.blocks[2].skipReason.empty());
}

TEST(DocExtractor, AFenceWithoutALanguageIsAProblem) {
    const Document d = parseMarkdown("text\n\n```\ncrystals --headless\n```\n");
    ASSERT_EQ(d.problems.size(), 1u);
    EXPECT_EQ(d.problems[0].rfind("line 3: a fenced block without a language", 0), 0u)
        << d.problems[0];
}

TEST(DocExtractor, UnclosedFencesAndDanglingContinuationsAreProblems) {
    const Document open = parseMarkdown("```sh\ncrystals --headless\n");
    ASSERT_EQ(open.problems.size(), 1u);
    EXPECT_NE(open.problems[0].find("never closed"), std::string::npos) << open.problems[0];

    const Document dangling = parseMarkdown("```sh\ncrystals --headless \\\n```\n");
    ASSERT_EQ(dangling.problems.size(), 1u);
    EXPECT_NE(dangling.problems[0].find("past the end"), std::string::npos) << dangling.problems[0];
}

TEST(DocExtractor, ProgramIsTheFirstWordAfterAssignments) {
    EXPECT_EQ(programOf("parallel crystals --headless ::: 0 150"), "parallel");
    EXPECT_EQ(programOf("scripts/run    # install what is missing"), "scripts/run");
    EXPECT_EQ(programOf("ANIM_ROUNDS=3 FOO=bar scripts/bench anim"), "scripts/bench");
    EXPECT_EQ(programOf("crystals --events F@0,G@12"), "crystals");
    EXPECT_EQ(programOf("./a=b"), "./a=b");
}

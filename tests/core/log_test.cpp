// Log lines: "HH:MM:SS.mmm [level] message", the threshold, and colour only on a terminal.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/log.hpp"

namespace crystals {
namespace {

// "HH:MM:SS.mmm " at the start of `line` (std::regex trips GCC 12 warnings under ASan).
bool hasTimeStamp(std::string_view line) {
    constexpr std::string_view shape = "00:00:00.000 ";
    if (line.size() < shape.size()) return false;
    for (size_t i = 0; i < shape.size(); ++i) {
        const bool digit = line[i] >= '0' && line[i] <= '9';
        if (shape[i] == '0' ? !digit : line[i] != shape[i]) return false;
    }
    return true;
}

// Everything written to `file` so far.
std::string contents(std::FILE* file) {
    std::fflush(file);
    std::rewind(file);
    std::string text;
    char buffer[256];
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
    return text;
}

// A temporary file, closed on destruction (the base FileLog's Log is built after).
struct TemporaryFile {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file{std::tmpfile(), std::fclose};
    TemporaryFile() {
        if (!file) throw std::runtime_error("tmpfile failed");
    }
};

// A log at `threshold` writing to a temporary file; text(): what it wrote so far.
class FileLog : TemporaryFile, public Log {
  public:
    explicit FileLog(LogLevel threshold) : Log(threshold, file.get()) {}
    std::string text() const { return contents(file.get()); }
};

// `text` holds none of `absent` and each of `present`.
void expectParts(const std::string& text, std::initializer_list<std::string_view> absent,
                 std::initializer_list<std::string_view> present) {
    for (std::string_view part : absent)
        EXPECT_EQ(text.find(part), std::string::npos) << part << " in: " << text;
    for (std::string_view part : present)
        EXPECT_NE(text.find(part), std::string::npos) << part << " not in: " << text;
}

TEST(Log, LineFormat) {
    const FileLog log(LogLevel::Debug);
    log.warning("disk almost full");
    const std::string text = log.text();
    EXPECT_TRUE(hasTimeStamp(text)) << text;
    EXPECT_EQ(text.substr(13), "[warning] disk almost full\n") << text;
    EXPECT_EQ(text.find('\x1b'), std::string::npos);  // not a terminal: no colour
}

TEST(Log, LevelNames) {
    const FileLog log(LogLevel::Debug);
    log.debug("a");
    log.normal("b");
    log.info("c");
    log.warning("d");
    log.error("e");
    log.write(LogLevel::Critical, "f");
    const std::string text = log.text();
    std::vector<std::string> levels, messages;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        EXPECT_TRUE(hasTimeStamp(line)) << line;
        const size_t open = line.find('['), close = line.find("] ");
        ASSERT_EQ(open, 13u) << line;
        ASSERT_NE(close, std::string::npos) << line;
        levels.push_back(line.substr(open + 1, close - open - 1));
        messages.push_back(line.substr(close + 2));
    }
    EXPECT_EQ(levels, (std::vector<std::string>{"debug", "normal", "info", "warning", "error",
                                                "critical"}));
    EXPECT_EQ(messages, (std::vector<std::string>{"a", "b", "c", "d", "e", "f"}));
}

TEST(Log, Threshold) {
    const FileLog log(LogLevel::Warning);
    EXPECT_EQ(log.threshold(), LogLevel::Warning);
    EXPECT_FALSE(log.enabled(LogLevel::Info));
    EXPECT_TRUE(log.enabled(LogLevel::Warning));
    EXPECT_TRUE(log.enabled(LogLevel::Critical));
    log.debug("hidden-debug");
    log.normal("hidden-normal");
    log.info("hidden-info");
    log.warning("shown-warning");
    log.error("shown-error");
    expectParts(log.text(), {"hidden"}, {"[warning] shown-warning", "[error] shown-error"});
}

TEST(Log, DefaultThresholdShowsAllButDebug) {
    const FileLog log(LogLevel::Info);
    log.debug("x");
    log.info("y");
    log.normal("z");
    expectParts(log.text(), {"[debug]"}, {"[info] y", "[normal] z"});
    EXPECT_EQ(Log().threshold(), LogLevel::Info);
}

// The numbers read by severity: info (details) is below normal (results), so -l 2 keeps the
// "wrote ..." lines and drops the details, and -l N shows N and everything above it.
TEST(Log, LevelsAscendBySeverity) {
    EXPECT_EQ(int(LogLevel::Debug), 0);
    EXPECT_EQ(int(LogLevel::Info), 1);
    EXPECT_EQ(int(LogLevel::Normal), 2);
    EXPECT_EQ(int(LogLevel::Warning), 3);
    const FileLog log(LogLevel::Normal);
    log.info("detail");
    log.normal("wrote x.png");
    expectParts(log.text(), {"detail"}, {"[normal] wrote x.png"});
}

TEST(Log, ColouredOnATerminal) {
    const int master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0)
        GTEST_SKIP() << "no pseudo-terminal here";
    const int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
    ASSERT_GE(slave, 0);
    std::FILE* terminal = fdopen(slave, "w");
    ASSERT_NE(terminal, nullptr);
    {
        const Log log(LogLevel::Debug, terminal);
        log.warning("hello");
        log.error("oops");
    }
    std::string text;
    char buffer[512];
    // Both lines are flushed on write; read until both have arrived.
    while (text.find("oops") == std::string::npos) {
        const ssize_t n = read(master, buffer, sizeof buffer);
        if (n <= 0) break;
        text.append(buffer, static_cast<size_t>(n));
    }
    std::fclose(terminal);
    close(master);
    EXPECT_NE(text.find("\x1b[33m"), std::string::npos) << text;  // warning: yellow
    EXPECT_NE(text.find("\x1b[31m"), std::string::npos) << text;  // error: red
    EXPECT_NE(text.find("[warning] hello"), std::string::npos) << text;
    EXPECT_NE(text.find("\x1b[0m"), std::string::npos) << text;  // reset at the end of a line
}

}  // namespace
}  // namespace crystals

#include "compare/pairs.hpp"

#include <algorithm>
#include <map>
#include <system_error>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace crystals::compare {
namespace {

// The PNG files directly in `dir`, by name.
std::map<std::string, fs::path> pngsIn(const fs::path& dir) {
    std::map<std::string, fs::path> files;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".png" && !it->is_directory())
            files[it->path().filename().string()] = it->path();
    }
    if (ec) throw Error("cannot list \"" + dir.string() + "\": " + ec.message());
    return files;
}

std::vector<Pair> folderPairs(const fs::path& expected, const fs::path& actual) {
    const auto e = fs::exists(expected) ? pngsIn(expected) : std::map<std::string, fs::path>{};
    const auto a = fs::exists(actual) ? pngsIn(actual) : std::map<std::string, fs::path>{};
    std::map<std::string, Pair> byName;
    for (const auto& [name, path] : e) byName[name].expected = path;
    for (const auto& [name, path] : a) byName[name].actual = path;
    std::vector<Pair> pairs;
    for (auto& [name, pair] : byName) {
        pair.name = name;
        pairs.push_back(std::move(pair));
    }
    return pairs;
}

std::vector<FieldDifference> fieldDifferences(const std::vector<PngTextField>& expected,
                                              const std::vector<PngTextField>& actual) {
    if (expected.empty() || actual.empty()) return {};  // one records nothing: no comparison
    std::map<std::string, FieldDifference> byKey;
    std::vector<std::string> order;
    const auto add = [&](const PngTextField& f, bool isExpected) {
        auto [it, added] = byKey.try_emplace(f.key, FieldDifference{f.key, {}, {}});
        if (added) order.push_back(f.key);
        (isExpected ? it->second.expected : it->second.actual) = f.value;
    };
    for (const auto& f : expected) add(f, true);
    for (const auto& f : actual) add(f, false);
    std::vector<FieldDifference> differences;
    for (const std::string& key : order)
        if (byKey[key].expected != byKey[key].actual) differences.push_back(byKey[key]);
    return differences;
}

std::string formatText(const PngFile& f) {
    return std::to_string(f.bitDepth) + "-bit " + f.colour;
}

std::string sizeText(const Image& i) {
    return std::to_string(i.width) + "x" + std::to_string(i.height);
}

// Both loaded: the reason they cannot be measured, if any.
std::string incomparable(const PngFile& e, const PngFile& a) {
    if (e.bitDepth != a.bitDepth) return "format " + formatText(a) + ", expected " + formatText(e);
    if (e.image.width != a.image.width || e.image.height != a.image.height)
        return "size " + sizeText(a.image) + ", expected " + sizeText(e.image);
    return {};
}

}  // namespace

const char* verdictName(Verdict v) {
    return v == Verdict::Match ? "match" : v == Verdict::Differs ? "DIFFERS" : "MISSING";
}

std::vector<Pair> pairsOf(const fs::path& expected, const fs::path& actual) {
    std::error_code ec;
    const bool eExists = fs::exists(expected, ec), aExists = fs::exists(actual, ec);
    if (!eExists && !aExists)
        throw Error("neither \"" + expected.string() + "\" nor \"" + actual.string() + "\" exists");
    const bool eFolder = fs::is_directory(expected, ec), aFolder = fs::is_directory(actual, ec);
    if ((eExists && aExists && eFolder != aFolder))
        throw Error("\"" + (eFolder ? expected : actual).string() + "\" is a folder and \"" +
                    (eFolder ? actual : expected).string() +
                    "\" a file: compare two files or two folders");
    if (eFolder || aFolder) return folderPairs(expected, actual);
    Pair pair{(aExists ? actual : expected).filename().string(), {}, {}};
    if (eExists) pair.expected = expected;
    if (aExists) pair.actual = actual;
    return {pair};
}

Outcome comparePair(const Pair& pair, const Tolerance& t) {
    Outcome out{.pair = pair};
    if (!pair.expected || !pair.actual) {
        out.verdict = Verdict::Missing;
        out.reason = pair.expected ? "only in EXPECTED" : "only in ACTUAL";
    }
    std::string errors;
    const auto load = [&](const std::optional<fs::path>& path, std::optional<PngFile>& into) {
        if (!path) return;
        try {
            into = loadPngFile(*path);
        } catch (const Error& e) {
            errors += (errors.empty() ? "" : "; ") + std::string(e.what());
        }
    };
    load(pair.expected, out.expected);
    load(pair.actual, out.actual);
    if (out.verdict == Verdict::Missing) return out;
    if (!errors.empty()) {
        out.reason = errors;
        return out;
    }
    out.reason = incomparable(*out.expected, *out.actual);
    out.result = compareImages(out.actual->image, out.expected->image, t);
    if (out.reason.empty() && out.result.passed) {
        out.verdict = Verdict::Match;
        return out;
    }
    if (out.reason.empty() && !out.result.comparable) out.reason = out.result.summary;
    out.provenance = fieldDifferences(out.expected->text, out.actual->text);
    return out;
}

}  // namespace crystals::compare

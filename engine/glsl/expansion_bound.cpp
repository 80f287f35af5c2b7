#include "glsl/expansion_bound.hpp"

#include "glsl/preprocessor_tokens.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace glsl::detail {
namespace {

using Tokens = std::span<const std::string_view>;

// Tokens of a use: c + sum of k[i] * (tokens of argument i). `tail`: the function-like macros
// whose name it may end with (a "(" right after it then calls one of them).
struct Form {
    uint64_t c = 0;
    std::vector<uint64_t> k;
    std::set<std::string_view> tail;
};

struct Definition {
    std::vector<std::string_view> params;
    std::vector<std::string_view> body;
};

struct Macro {
    std::vector<Definition> objects, functions;  // every #define of the name (#undef ignored)
};

class Bound {
  public:
    Bound(std::string_view source, uint64_t limit)
        : text_(withoutComments(source)), cap_(limit + 1) {
        std::string_view rest = text_;
        while (!rest.empty()) {
            const size_t end = std::min(rest.find('\n'), rest.size());
            addLine(rest.substr(0, end));
            rest.remove_prefix(std::min(end + 1, rest.size()));
        }
        for (const auto& [name, macro] : macros_)
            if (!macro.functions.empty()) functionNames_.insert(name);
    }

    std::optional<uint64_t> run() {
        const uint64_t total = eval(main_, {}).c;
        if (steps_ > kMaxSteps) return std::nullopt;
        return total;
    }

  private:
    static constexpr uint64_t kMaxSteps = uint64_t{1} << 22;
    static constexpr size_t kMaxDepth = 256;

    struct Nested {
        explicit Nested(size_t& depth) : depth_(++depth) {}
        ~Nested() { --depth_; }
        Nested(const Nested&) = delete;
        Nested& operator=(const Nested&) = delete;
        size_t& depth_;
    };

    uint64_t add(uint64_t a, uint64_t b) const { return std::min(cap_, a + b); }  // both <= cap_
    uint64_t mul(uint64_t a, uint64_t b) const {
        return a == 0 || b == 0 ? 0 : a > cap_ / b ? cap_ : std::min(cap_, a * b);
    }
    void addScaled(Form& into, const Form& f, uint64_t scale) const {
        into.c = add(into.c, mul(scale, f.c));
        for (size_t i = 0; i < into.k.size() && i < f.k.size(); ++i)
            into.k[i] = add(into.k[i], mul(scale, f.k[i]));
    }
    static void raise(Form& to, const Form& f) {
        to.c = std::max(to.c, f.c);
        to.tail.insert(f.tail.begin(), f.tail.end());
        if (to.k.size() < f.k.size()) to.k.resize(f.k.size());
        for (size_t i = 0; i < f.k.size(); ++i) to.k[i] = std::max(to.k[i], f.k[i]);
    }

    void addLine(std::string_view line) {
        std::vector<std::string_view> t = tokens(line);
        if (t.empty() || t[0] != "#") {
            main_.insert(main_.end(), t.begin(), t.end());
            return;
        }
        if (t.size() < 3 || t[1] != "define") return;
        const std::string_view name = t[2];
        const char* after = name.data() + name.size();
        const bool function = after < line.data() + line.size() && *after == '(';
        Definition d;
        size_t i = 3;
        if (function) {
            for (++i; i < t.size() && t[i] != ")"; ++i)
                if (t[i] != ",") d.params.push_back(t[i]);
            ++i;
        }
        if (i < t.size()) d.body.assign(t.begin() + static_cast<long>(i), t.end());
        Macro& m = macros_[name];
        (function ? m.functions : m.objects).push_back(std::move(d));
    }

    // The arguments of a call whose "(" is at `at`; `at` moves past the ")". `raw`: the tokens
    // of the parentheses and commas.
    std::vector<Tokens> arguments(Tokens t, size_t& at, uint64_t& raw) const {
        std::vector<Tokens> args;
        size_t start = ++at, depth = 1;
        raw = 2;
        for (; at < t.size(); ++at) {
            if (t[at] == "(") ++depth;
            if (t[at] == ")" && --depth == 0) break;
            if (t[at] == "," && depth == 1) {
                args.push_back(t.subspan(start, at - start));
                start = at + 1;
                ++raw;
            }
        }
        args.push_back(t.subspan(start, std::min(at, t.size()) - start));
        if (at < t.size()) ++at;
        return args;
    }

    // `function` called with `args`: its tokens over the caller's `paramCount` parameters.
    Form apply(const Form& function, const std::vector<Form>& args, size_t paramCount) const {
        Form f;
        f.k.assign(paramCount, 0);
        f.c = function.c;
        for (size_t i = 0; i < args.size() && i < function.k.size(); ++i)
            addScaled(f, args[i], function.k[i]);
        f.tail = function.tail;
        return f;
    }

    // Parentheses (`raw` tokens) holding `args` after what may end with one of `names`: the
    // tokens as they are, or the costliest of those calls.
    Form parenthesized(const std::set<std::string_view>& names, const std::vector<Form>& args,
                       uint64_t raw, size_t paramCount) {
        Form costliest;
        costliest.k.assign(paramCount, 0);
        costliest.c = raw;
        for (const Form& a : args) addScaled(costliest, a, 1);
        for (const std::string_view name : names)
            if (!active_.count(name))
                raise(costliest, apply(formsOf(name).second, args, paramCount));
        return costliest;
    }

    std::vector<Form> evalArguments(Tokens t, size_t& at,
                                    const std::vector<std::string_view>& params, uint64_t& raw) {
        std::vector<Form> args;
        for (const Tokens arg : arguments(t, at, raw)) args.push_back(eval(arg, params));
        return args;
    }

    // Each "(" after what may end with the name of a function-like macro of `tail`. Returns
    // what the result may end with.
    std::set<std::string_view> indirectCall(Tokens t, size_t& at,
                                            const std::vector<std::string_view>& params, Form& f,
                                            std::set<std::string_view> tail) {
        while (!tail.empty() && at < t.size() && t[at] == "(") {
            uint64_t raw = 0;
            const std::vector<Form> args = evalArguments(t, at, params, raw);
            Form part = parenthesized(tail, args, raw, params.size());
            addScaled(f, part, 1);
            tail = std::move(part.tail);
        }
        return tail;
    }

    // The function-like macros a parameter may name: pasted ("prefix ## p ## ... ## suffix",
    // `at` then moves past the chain), those whose names fit the words around it that are not
    // parameters themselves.
    std::set<std::string_view> namesFor(Tokens t, size_t p, size_t& at, Form& f,
                                        const std::vector<std::string_view>& params) const {
        const auto pasted = [&](size_t hash) {
            return hash + 2 < t.size() && t[hash] == "#" && t[hash + 1] == "#";
        };
        const auto known = [&](std::string_view word) {
            return std::find(params.begin(), params.end(), word) == params.end() ? word : "";
        };
        const std::string_view prefix = p >= 3 && pasted(p - 2) ? known(t[p - 3]) : "";
        std::string_view suffix;
        for (at = p + 1; pasted(at); at += 3) {
            suffix = known(t[at + 2]);
            f.c = add(f.c, 3);  // more than the one token they become
        }
        std::set<std::string_view> names;
        for (const std::string_view n : functionNames_)
            if (n.starts_with(prefix) && n.ends_with(suffix)) names.insert(n);
        return names;
    }

    // The object-like and function-like forms of `name`, the greatest over its definitions;
    // memoized unless they depend on which macros were being expanded around it.
    std::pair<Form, Form> formsOf(std::string_view name) {
        if (const auto found = forms_.find(name); found != forms_.end()) return found->second;
        const size_t depth = active_.size();
        active_[name] = depth;
        const size_t outerHit = lowestHit_;
        lowestHit_ = SIZE_MAX;
        std::pair<Form, Form> result;
        const Macro& m = macros_.at(name);
        for (const Definition& d : m.objects) raise(result.first, eval(d.body, d.params));
        for (const Definition& d : m.functions) raise(result.second, eval(d.body, d.params));
        active_.erase(name);
        if (lowestHit_ >= depth) forms_[name] = result;
        lowestHit_ = std::min(outerHit, lowestHit_ < depth ? lowestHit_ : SIZE_MAX);
        return result;
    }

    Form eval(Tokens t, const std::vector<std::string_view>& params) {
        Form f;
        f.k.assign(params.size(), 0);
        // Calls nested in arguments, macros in macros: the recursion is bounded, not the stack.
        if (depth_ >= kMaxDepth) steps_ = kMaxSteps + 1;
        const Nested nested(depth_);
        for (size_t at = 0; at < t.size();) {
            if (++steps_ > kMaxSteps) return f;
            const size_t p = at;
            const std::string_view token = t[at++];
            std::set<std::string_view> tail;
            const auto param = std::find(params.begin(), params.end(), token);
            const auto macro = macros_.find(token);
            const auto active = active_.find(token);
            if (param != params.end()) {
                const auto i = static_cast<size_t>(param - params.begin());
                f.k[i] = add(f.k[i], 1);
                tail = namesFor(t, p, at, f, params);  // the argument may name a macro
            } else if (macro == macros_.end() || active != active_.end()) {
                // Not a macro, or one being expanded, which stays itself for good.
                if (active != active_.end()) lowestHit_ = std::min(lowestHit_, active->second);
                f.c = add(f.c, 1);
            } else {
                const Macro& m = macro->second;
                const auto [object, function] = formsOf(token);
                if (at < t.size() && t[at] == "(" && !m.functions.empty()) {
                    uint64_t raw = 0;
                    const std::vector<Form> args = evalArguments(t, at, params, raw);
                    Form costliest = apply(function, args, params.size());
                    if (!m.objects.empty()) {  // #defined both ways: either reading, the costlier
                        Form objectReading = parenthesized(object.tail, args, raw, params.size());
                        objectReading.c = add(objectReading.c, object.c);
                        raise(costliest, objectReading);
                    }
                    addScaled(f, costliest, 1);
                    tail = std::move(costliest.tail);
                } else if (!m.objects.empty()) {
                    f.c = add(f.c, object.c);
                    tail = object.tail;
                } else {
                    f.c = add(f.c, 1);  // a function-like name without arguments stays itself
                    tail = {token};
                }
            }
            f.tail = indirectCall(t, at, params, f, std::move(tail));
        }
        return f;
    }

    std::string text_;
    uint64_t cap_;
    std::vector<std::string_view> main_;  // the tokens outside directives
    std::map<std::string_view, Macro> macros_;
    std::set<std::string_view> functionNames_;
    std::map<std::string_view, std::pair<Form, Form>> forms_;
    std::map<std::string_view, size_t> active_;  // macros being expanded -> depth
    size_t lowestHit_ = SIZE_MAX;                // the outermost active macro met
    uint64_t steps_ = 0;
    size_t depth_ = 0;
};

}  // namespace

std::optional<uint64_t> expandedTokenBound(std::string_view source, uint64_t limit) {
    return Bound(source, limit).run();
}

}  // namespace glsl::detail

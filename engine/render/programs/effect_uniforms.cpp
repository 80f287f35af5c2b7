#include "render/programs/effect_uniforms.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "render/programs/engine_uniforms.hpp"

namespace crystals {
namespace {

// 1 for float, N for vecN; 0 for a type --uniform does not set.
uint32_t floatComponents(glsl::UniformType type) {
    switch (type) {
        case glsl::UniformType::Float:
            return 1;
        case glsl::UniformType::Vec2:
            return 2;
        case glsl::UniformType::Vec3:
            return 3;
        case glsl::UniformType::Vec4:
            return 4;
        default:
            return 0;
    }
}

std::string typeOf(const glsl::Uniform& u) {
    std::string t(glsl::uniformTypeName(u.type));
    // appended piecewise: GCC 12 warns falsely on chained + (-Wrestrict)
    if (u.arrayCount != 1) t.append("[").append(std::to_string(u.arrayCount)).append("]");
    return t;
}

// "fx.frag: float gain, vec3 tint; blur: none"
std::string ownUniformList(std::span<const EffectUniforms> effects) {
    std::string list;
    for (const EffectUniforms& e : effects) {
        std::string own;
        for (const glsl::Uniform& u : e.reflection->uniforms)
            if (!isEngineName(u.name)) own += (own.empty() ? "" : ", ") + typeOf(u) + " " + u.name;
        list += (list.empty() ? "" : "; ") + *e.label + ": " + (own.empty() ? "none" : own);
    }
    return list.empty() ? "the chain is empty" : list;
}

// The effects `s` sets, checked; throws UniformSettingError.
std::vector<const EffectUniforms*> targetsOf(const UniformSetting& s,
                                             std::span<const EffectUniforms> effects) {
    std::vector<const EffectUniforms*> named, declaring;
    for (const EffectUniforms& e : effects)
        if (s.effect.empty() || *e.label == s.effect) named.push_back(&e);
    if (effects.empty())
        throw UniformSettingError(s.text + ": the chain has no effect to set it in (--effects " +
                                  "none); --uniform sets an effect's own uniforms");
    if (named.empty()) {
        std::string labels;
        for (const EffectUniforms& e : effects) labels += (labels.empty() ? "" : ", ") + *e.label;
        throw UniformSettingError(s.text + ": no effect of the chain is named " + s.effect +
                                  " (the chain: " + (labels.empty() ? "empty" : labels) + ")");
    }
    for (const EffectUniforms* e : named) {
        const glsl::Uniform* u = e->reflection->findUniform(s.name);
        if (!u) continue;
        const uint32_t n = u->arrayCount == 1 ? floatComponents(u->type) : 0;
        if (n == 0)
            throw UniformSettingError(s.text + ": " + s.name + " is declared as " + typeOf(*u) +
                                      " in " + *e->label +
                                      "; --uniform sets float and vec2 to vec4 uniforms");
        if (n != s.values.size())
            throw UniformSettingError(s.text + ": " + s.name + " is a " + typeOf(*u) + " in " +
                                      *e->label + ": expected " + std::to_string(n) +
                                      (n == 1 ? " number" : " numbers") + ", got " +
                                      std::to_string(s.values.size()));
        declaring.push_back(e);
    }
    if (declaring.empty())
        throw UniformSettingError(
            s.text + ": " +
            (s.effect.empty() ? "no effect of the chain declares a uniform "
                              : s.effect + " declares no uniform ") +
            s.name +
            " (one declared but unused is compiled out); own uniforms: " + ownUniformList(effects));
    return declaring;
}

// "float", "vec3": the type of a settable uniform of `components`.
std::string settableType(uint32_t components) {
    if (components == 1) return "float";
    std::string type = "vec";  // appended: GCC 12 warns falsely on "vec" + (-Wrestrict)
    return type.append(std::to_string(components));
}

// What a reload would do to a --uniform value `u`: nothing (empty), or why it would drop it.
std::string droppedSetting(const OwnUniform& u, const glsl::Reflection& reflection) {
    const glsl::Uniform* now = reflection.findUniform(u.name);
    const uint32_t n = now && now->arrayCount == 1 ? floatComponents(now->type) : 0;
    if (n == u.components) return {};
    std::string why = "--uniform ";
    why.append(u.setting).append(" sets a ").append(settableType(u.components));
    if (now)
        why.append(", and the reloaded program declares ").append(typeOf(*now)).append(" ");
    else
        why.append(", and the reloaded program no longer declares ");
    why.append(u.name);
    if (!now) why.append(" (or it is unused and compiled out)");
    return why.append(
        ": a reload keeps every --uniform value, so this one is refused (restart with a "
        "--uniform that fits the new program)");
}

}  // namespace

std::vector<OwnUniform> ownUniformsOf(const glsl::Reflection& reflection) {
    std::vector<OwnUniform> own;
    for (const glsl::Uniform& u : reflection.uniforms) {
        const uint32_t n = u.arrayCount == 1 ? floatComponents(u.type) : 0;
        if (n != 0 && !isEngineName(u.name)) own.push_back({u.name, n});
    }
    return own;
}

std::vector<OwnUniform> carryOver(const std::vector<OwnUniform>& old,
                                  const glsl::Reflection& reflection) {
    for (const OwnUniform& u : old)
        if (u.given)
            if (const std::string why = droppedSetting(u, reflection); !why.empty())
                throw Error(why);
    std::vector<OwnUniform> now = ownUniformsOf(reflection);
    for (OwnUniform& u : now) {
        const auto was = std::find_if(old.begin(), old.end(), [&](const OwnUniform& o) {
            return o.name == u.name && o.components == u.components;
        });
        if (was != old.end()) u = *was;
    }
    return now;
}

std::string unfilledOf(const glsl::Reflection& reflection, const std::vector<OwnUniform>& own,
                       const glsl::Reflection* before) {
    std::string list;
    const auto add = [&](const std::string& item) { list += (list.empty() ? "" : ", ") + item; };
    for (const glsl::Uniform& u : reflection.uniforms) {
        const bool set = std::any_of(own.begin(), own.end(), [&](const OwnUniform& o) {
            return o.name == u.name && o.given;
        });
        const glsl::Uniform* was = before ? before->findUniform(u.name) : nullptr;
        const bool reported = was && was->type == u.type && was->arrayCount == u.arrayCount;
        if (!isEngineName(u.name) && !set && !reported) add(typeOf(u) + " " + u.name);
    }
    for (const glsl::Sampler& s : reflection.samplers) {
        const glsl::Sampler* was = before ? before->findSampler(s.name) : nullptr;
        if (!isEngineName(s.name) && !(was && was->kind == s.kind))
            add(std::string(glsl::samplerKindName(s.kind)) + " " + s.name);
    }
    return list;
}

std::string unfilledWarning(const std::string& label, const std::string& unfilled) {
    return "effect " + label + ": the engine does not fill " + unfilled +
           " (uniforms stay zero unless --uniform sets them, samplers read black); it fills "
           "float time, int frame, vec2 resolution, vec2 mouse, sampler2D screenTexture and "
           "depthTexture";
}

void writeOwnUniforms(const std::vector<OwnUniform>& own, UniformBlock& block) {
    for (const OwnUniform& u : own) {
        const auto& v = u.value;
        if (u.components == 1) block.set(u.name, v[0]);
        if (u.components == 2) block.set(u.name, glm::vec2(v[0], v[1]));
        if (u.components == 3) block.set(u.name, glm::vec3(v[0], v[1], v[2]));
        if (u.components == 4) block.set(u.name, glm::vec4(v[0], v[1], v[2], v[3]));
    }
}

void applyUniformSettings(std::span<const UniformSetting> settings,
                          std::span<const EffectUniforms> effects) {
    std::vector<std::vector<const EffectUniforms*>> targets;
    for (const UniformSetting& s : settings) targets.push_back(targetsOf(s, effects));
    for (size_t i = 0; i < settings.size(); ++i)
        for (const EffectUniforms* e : targets[i])
            for (OwnUniform& u : *e->own)
                if (u.name == settings[i].name) {
                    std::copy(settings[i].values.begin(), settings[i].values.end(),
                              u.value.begin());
                    u.initial = u.value;
                    u.given = true;
                    u.setting = settings[i].text;
                }
}

}  // namespace crystals

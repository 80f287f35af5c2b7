#include "app/overlay/overlay_uniforms.hpp"

namespace crystals {

std::vector<UniformSlider> uniformSliders(const std::vector<OwnUniform>& own) {
    std::vector<UniformSlider> sliders;
    for (size_t u = 0; u < own.size(); ++u)
        for (uint32_t c = 0; c < own[u].components; ++c) {
            UniformSlider s;
            s.label = own[u].name;
            if (own[u].components > 1) s.label += std::string(".") + "xyzw"[c];
            s.uniform = u;
            s.component = c;
            s.value = own[u].value[c];
            const float v = own[u].initial[c];
            if (own[u].given && v > 0.0f) s.max = 2.0f * v;
            if (own[u].given && v < 0.0f) s = {s.label, u, c, s.value, 2.0f * v, 0.0f};
            sliders.push_back(std::move(s));
        }
    return sliders;
}

}  // namespace crystals

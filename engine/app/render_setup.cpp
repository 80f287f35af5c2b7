#include "app/render_setup.hpp"

namespace crystals {

RendererConfig rendererConfig(const Options& o, VkExtent2D extent, const vk::Device& device,
                              const Log& log) {
    RendererConfig config{extent, chooseSampleCount(device, o.msaa, log), o.effects};
    config.chain = o.chain;
    config.shaderDir = o.shaderDir;
    config.log = &log;
    return config;
}

SceneState startScene(const Options& o) {
    SceneState scene;
    if (o.camera) {
        scene.camera.position = o.camera->position;
        scene.camera.direction = o.camera->direction;
    }
    return scene;
}

}  // namespace crystals

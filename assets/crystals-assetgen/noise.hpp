// Seeded 3-D gradient noise (Perlin's improved noise with hashed lattice gradients) and its
// fractal sum. Only +, -, *, / and floor: the same bits on every IEEE machine (the generator is
// compiled with -ffp-contract=off, so no fused multiply-add changes the rounding either).
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

namespace assetgen {

// Gradient noise at p, in about [-1, 1], zero at the lattice points.
float gradientNoise(const glm::vec3& p, uint32_t seed);

// Fractal Brownian motion: octaves of gradientNoise, each at twice the frequency and half the
// amplitude of the previous one, turned between octaves to hide the lattice. Octaves whose
// frequency passes `maxFrequency` fade out (a level of detail, against aliasing): the first
// octave has frequency 1.
float fbm(glm::vec3 p, int octaves, float maxFrequency, uint32_t seed);

}  // namespace assetgen

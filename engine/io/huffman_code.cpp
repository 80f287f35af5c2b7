#include "io/huffman_code.hpp"

#include <algorithm>
#include <numeric>

namespace crystals::deflate {
namespace {

// Depth of each leaf of a Huffman tree over `weights` (all above 0, at least two), built with
// the two-queue method: leaves in ascending weight, internal nodes made in ascending weight.
std::vector<unsigned> leafDepths(const std::vector<uint64_t>& weights) {
    const size_t n = weights.size();
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return weights[a] < weights[b]; });
    // Node ids: 0..n-1 the leaves, n.. the internal nodes in the order they are made.
    std::vector<uint64_t> internalWeight;
    std::vector<size_t> parent(2 * n - 1);
    internalWeight.reserve(n - 1);
    size_t nextLeaf = 0, nextInternal = 0;
    auto takeSmallest = [&]() -> std::pair<size_t, uint64_t> {
        const bool leaf =
            nextLeaf < n && (nextInternal == internalWeight.size() ||
                             weights[order[nextLeaf]] <= internalWeight[nextInternal]);
        if (leaf) {
            const size_t id = order[nextLeaf++];
            return {id, weights[id]};
        }
        const size_t i = nextInternal++;
        return {n + i, internalWeight[i]};
    };
    for (size_t made = 0; made + 1 < n; ++made) {
        const auto [a, wa] = takeSmallest();
        const auto [b, wb] = takeSmallest();
        parent[a] = parent[b] = n + made;
        internalWeight.push_back(wa + wb);
    }
    // The root is the last node made; every parent was made after its children.
    std::vector<unsigned> depth(2 * n - 1, 0);
    for (size_t id = 2 * n - 2; id-- > 0;) depth[id] = depth[parent[id]] + 1;
    depth.resize(n);
    return depth;
}

}  // namespace

std::vector<uint8_t> huffmanLengths(std::span<const uint32_t> counts, unsigned maxBits) {
    std::vector<size_t> used;
    for (size_t s = 0; s < counts.size(); ++s)
        if (counts[s] > 0) used.push_back(s);
    std::vector<uint8_t> lengths(counts.size(), 0);
    if (used.size() < 2) {
        for (size_t s = 0; s < counts.size() && used.size() < 2; ++s)
            if (counts[s] == 0) used.insert(std::upper_bound(used.begin(), used.end(), s), s);
        for (size_t s : used) lengths[s] = 1;
        return lengths;
    }
    std::vector<uint64_t> weights(used.size());
    for (size_t i = 0; i < used.size(); ++i) weights[i] = counts[used[i]];
    // Too deep: halve the weights (rare symbols merge sooner) until the tree fits. All weights
    // at 1 give a balanced tree, which fits since there are at most 2^maxBits symbols.
    for (;;) {
        const std::vector<unsigned> depth = leafDepths(weights);
        if (*std::max_element(depth.begin(), depth.end()) <= maxBits) {
            for (size_t i = 0; i < used.size(); ++i) lengths[used[i]] = uint8_t(depth[i]);
            return lengths;
        }
        for (uint64_t& w : weights) w = std::max<uint64_t>(1, w / 2);
    }
}

std::vector<uint16_t> canonicalCodes(std::span<const uint8_t> lengths) {
    constexpr unsigned kMaxBits = 15;
    unsigned countOfLength[kMaxBits + 1] = {};
    for (uint8_t len : lengths) ++countOfLength[len];
    countOfLength[0] = 0;
    unsigned next[kMaxBits + 1] = {};
    for (unsigned bits = 1, code = 0; bits <= kMaxBits; ++bits) {
        code = (code + countOfLength[bits - 1]) << 1;
        next[bits] = code;
    }
    std::vector<uint16_t> codes(lengths.size(), 0);
    for (size_t s = 0; s < lengths.size(); ++s) {
        const unsigned len = lengths[s];
        if (len == 0) continue;
        const unsigned code = next[len]++;
        unsigned reversed = 0;
        for (unsigned b = 0; b < len; ++b) reversed |= ((code >> b) & 1u) << (len - 1 - b);
        codes[s] = uint16_t(reversed);
    }
    return codes;
}

}  // namespace crystals::deflate

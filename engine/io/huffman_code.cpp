#include "io/huffman_code.hpp"

#include <algorithm>

namespace crystals::deflate {
namespace {

// Depth of each leaf of a Huffman tree over `weights` (ascending, all above 0, at least two),
// built with the two-queue method: leaves in ascending weight, internal nodes made in
// ascending weight. depth[i] is that of weights[i].
std::vector<unsigned> leafDepths(const std::vector<uint64_t>& weights) {
    const size_t n = weights.size();
    // Node ids: 0..n-1 the leaves, n.. the internal nodes in the order they are made.
    std::vector<uint64_t> internalWeight;
    std::vector<size_t> parent(2 * n - 1);
    internalWeight.reserve(n - 1);
    size_t nextLeaf = 0, nextInternal = 0;
    auto takeSmallest = [&]() -> std::pair<size_t, uint64_t> {
        const bool leaf = nextLeaf < n && (nextInternal == internalWeight.size() ||
                                           weights[nextLeaf] <= internalWeight[nextInternal]);
        if (leaf) {
            const size_t id = nextLeaf++;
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

// How many codes of each length 0..maxBits, from the tree's depths, none beyond maxBits: the
// deeper leaves are lifted to maxBits, and the code made complete again by moving leaves of
// maxBits under the deepest shorter leaves, each split in two (zlib's and miniz's way). Only
// the rarest symbols lengthen, unlike halving every weight until the tree fits.
std::vector<unsigned> limitedLengthCounts(const std::vector<unsigned>& depths, unsigned maxBits) {
    std::vector<unsigned> counts(maxBits + 1, 0);
    for (unsigned d : depths) ++counts[std::min(d, maxBits)];
    // Kraft's sum in units of 2^-maxBits: above 2^maxBits while the code is over-full.
    uint64_t sum = 0;
    for (unsigned len = 1; len <= maxBits; ++len) sum += uint64_t{counts[len]} << (maxBits - len);
    for (; sum > (uint64_t{1} << maxBits); --sum) {
        --counts[maxBits];
        for (unsigned len = maxBits - 1; len > 0; --len)
            if (counts[len] > 0) {
                --counts[len];
                counts[len + 1] += 2;
                break;
            }
    }
    return counts;
}

}  // namespace

std::vector<uint8_t> huffmanLengths(std::span<const uint32_t> counts, unsigned maxBits) {
    // The symbols used, in ascending count, ties by symbol: one sort of count:symbol keys.
    std::vector<uint64_t> keys;
    for (size_t s = 0; s < counts.size(); ++s)
        if (counts[s] > 0) keys.push_back(uint64_t{counts[s]} << 32 | s);
    std::vector<uint8_t> lengths(counts.size(), 0);
    if (keys.size() < 2) {
        std::vector<size_t> used;
        for (uint64_t key : keys) used.push_back(size_t(key & 0xffffffffu));
        for (size_t s = 0; s < counts.size() && used.size() < 2; ++s)
            if (counts[s] == 0) used.insert(std::upper_bound(used.begin(), used.end(), s), s);
        for (size_t s : used) lengths[s] = 1;
        return lengths;
    }
    std::sort(keys.begin(), keys.end());
    std::vector<uint64_t> weights(keys.size());
    for (size_t i = 0; i < keys.size(); ++i) weights[i] = keys[i] >> 32;
    const std::vector<unsigned> depths = leafDepths(weights);
    if (*std::max_element(depths.begin(), depths.end()) <= maxBits) {
        for (size_t i = 0; i < keys.size(); ++i)
            lengths[keys[i] & 0xffffffffu] = uint8_t(depths[i]);
        return lengths;
    }
    // Too deep: the limited lengths, the longest to the rarest symbols (there are at most
    // 2^maxBits symbols, so they fit).
    std::vector<unsigned> perLength = limitedLengthCounts(depths, maxBits);
    size_t i = 0;
    for (unsigned len = maxBits; len > 0; --len)
        for (unsigned k = 0; k < perLength[len]; ++k, ++i)
            lengths[keys[i] & 0xffffffffu] = uint8_t(len);
    return lengths;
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

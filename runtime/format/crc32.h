// CRC-32 (IEEE 802.3 / zlib polynomial 0xEDB88320, reflected, init and final
// xor 0xFFFFFFFF): the checksum of every .glim section and of the header.
// Chosen over a 64-bit hash because it detects every 1-, 2- and 3-bit error and
// every burst up to 32 bits in files of this size, any tool (zlib, Python's
// binascii.crc32) reproduces it, and integrity against an adversary is not the
// goal (the validator is). docs/format.md explains the choice.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glim::format {

// Continue a CRC over more bytes: crc32(b, n2, crc32(a, n1)) == crc32(a+b).
uint32_t crc32(const void* data, size_t size, uint32_t previous = 0);

}  // namespace glim::format

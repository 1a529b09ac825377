// apps/session/speck_cmac.cpp — Speck64/128 and CMAC (see speck_cmac.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/session/speck_cmac.hpp"

namespace session {
namespace {

// CMAC's constant R_64 (SP 800-38B 5.3): x^64 + x^4 + x^3 + x + 1.
constexpr uint8_t kSubkeyPolynomial = 0x1B;

uint32_t loadWord(const uint8_t* bytes) {
  return static_cast<uint32_t>(bytes[0]) | (static_cast<uint32_t>(bytes[1]) << 8) |
         (static_cast<uint32_t>(bytes[2]) << 16) | (static_cast<uint32_t>(bytes[3]) << 24);
}

void storeWord(uint32_t word, uint8_t* bytes) {
  bytes[0] = static_cast<uint8_t>(word);
  bytes[1] = static_cast<uint8_t>(word >> 8);
  bytes[2] = static_cast<uint8_t>(word >> 16);
  bytes[3] = static_cast<uint8_t>(word >> 24);
}

// Rotations by whole bytes and by 3: avr-gcc turns the byte rotation into register moves.
inline uint32_t rotateRight8(uint32_t word) { return (word >> 8) | (word << 24); }
// Three one-bit rotations: avr-gcc turns each into four shift/rotate-through-carry instructions,
// where a 3-bit shift of a 32-bit word becomes a loop (measured: 15.2 k against 3.1 k cycles per
// block, docs/radio-session.md).
inline uint32_t rotateLeft1(uint32_t word) { return (word << 1) | (word >> 31); }
inline uint32_t rotateLeft3(uint32_t word) { return rotateLeft1(rotateLeft1(rotateLeft1(word))); }

// The block as a 64-bit string, byte 0 first (SP 800-38B): shift left by one bit and reduce.
void doubleSubkey(uint8_t block[kBlockBytes]) {
  const bool carry = (block[0] & 0x80) != 0;
  for (uint8_t i = 0; i < kBlockBytes - 1; ++i) {
    block[i] = static_cast<uint8_t>((block[i] << 1) | (block[i + 1] >> 7));
  }
  block[kBlockBytes - 1] = static_cast<uint8_t>(block[kBlockBytes - 1] << 1);
  if (carry) {
    block[kBlockBytes - 1] ^= kSubkeyPolynomial;
  }
}

}  // namespace

void speckEncrypt(const Key& key, uint8_t block[kBlockBytes]) {
  uint32_t y = loadWord(block);
  uint32_t x = loadWord(block + 4);
  uint32_t roundKey = loadWord(key.bytes);
  uint32_t l[3] = {loadWord(key.bytes + 4), loadWord(key.bytes + 8), loadWord(key.bytes + 12)};
  uint8_t slot = 0;  // i mod 3: l[i + 3] replaces l[i]
  for (uint8_t i = 0; i < kSpeckRounds; ++i) {
    x = (rotateRight8(x) + y) ^ roundKey;
    y = rotateLeft3(y) ^ x;
    l[slot] = (roundKey + rotateRight8(l[slot])) ^ i;
    roundKey = rotateLeft3(roundKey) ^ l[slot];
    slot = slot == 2 ? 0 : static_cast<uint8_t>(slot + 1);
  }
  storeWord(y, block);
  storeWord(x, block + 4);
}

namespace {

struct OnTheFlyCipher {
  const Key& key;
  void encrypt(uint8_t block[kBlockBytes]) const { speckEncrypt(key, block); }
};

// L = E(0); K1 = L * x; K2 = K1 * x (SP 800-38B 6.1).
template <typename Cipher>
void deriveSubkeys(const Cipher& cipher, uint8_t k1[kBlockBytes], uint8_t k2[kBlockBytes]) {
  for (uint8_t i = 0; i < kBlockBytes; ++i) {
    k1[i] = 0;
  }
  cipher.encrypt(k1);
  doubleSubkey(k1);
  for (uint8_t i = 0; i < kBlockBytes; ++i) {
    k2[i] = k1[i];
  }
  doubleSubkey(k2);
}

template <typename Cipher>
void cmacWith(const Cipher& cipher, const uint8_t k1[kBlockBytes], const uint8_t k2[kBlockBytes],
              const uint8_t* message, uint8_t lengthBytes, uint8_t tag[kTagBytes]) {
  const bool isLastComplete = lengthBytes != 0 && lengthBytes % kBlockBytes == 0;
  const uint8_t* subkey = isLastComplete ? k1 : k2;
  const uint8_t blocks =
      lengthBytes == 0 ? 1 : static_cast<uint8_t>((lengthBytes + kBlockBytes - 1) / kBlockBytes);
  for (uint8_t i = 0; i < kBlockBytes; ++i) {
    tag[i] = 0;
  }
  uint16_t offset = 0;
  for (uint8_t b = 0; b < blocks; ++b) {
    const bool isLast = b + 1 == blocks;
    for (uint8_t i = 0; i < kBlockBytes; ++i, ++offset) {
      uint8_t byte = 0;
      if (offset < lengthBytes) {
        byte = message[offset];
      } else if (offset == lengthBytes) {
        byte = 0x80;  // padding 10*: only in an incomplete last block
      }
      if (isLast) {
        byte ^= subkey[i];
      }
      tag[i] ^= byte;
    }
    cipher.encrypt(tag);
  }
}

}  // namespace

void cmac(const Key& key, const uint8_t* message, uint8_t lengthBytes, uint8_t tag[kTagBytes]) {
  const OnTheFlyCipher cipher = {key};
  uint8_t k1[kBlockBytes];
  uint8_t k2[kBlockBytes];
  deriveSubkeys(cipher, k1, k2);
  cmacWith(cipher, k1, k2, message, lengthBytes, tag);
}

void CmacKey::setKey(const Key& key) {
  uint32_t roundKey = loadWord(key.bytes);
  uint32_t l[3] = {loadWord(key.bytes + 4), loadWord(key.bytes + 8), loadWord(key.bytes + 12)};
  uint8_t slot = 0;
  for (uint8_t i = 0; i < kSpeckRounds; ++i) {
    roundKeys_[i] = roundKey;
    l[slot] = (roundKey + rotateRight8(l[slot])) ^ i;
    roundKey = rotateLeft3(roundKey) ^ l[slot];
    slot = slot == 2 ? 0 : static_cast<uint8_t>(slot + 1);
  }
  deriveSubkeys(*this, k1_, k2_);
}

void CmacKey::encrypt(uint8_t block[kBlockBytes]) const {
  uint32_t y = loadWord(block);
  uint32_t x = loadWord(block + 4);
  for (uint8_t i = 0; i < kSpeckRounds; ++i) {
    x = (rotateRight8(x) + y) ^ roundKeys_[i];
    y = rotateLeft3(y) ^ x;
  }
  storeWord(y, block);
  storeWord(x, block + 4);
}

void CmacKey::mac(const uint8_t* message, uint8_t lengthBytes, uint8_t tag[kTagBytes]) const {
  cmacWith(*this, k1_, k2_, message, lengthBytes, tag);
}

bool isSameTag(const uint8_t* a, const uint8_t* b) {
  uint8_t difference = 0;
  for (uint8_t i = 0; i < kTagBytes; ++i) {
    difference |= static_cast<uint8_t>(a[i] ^ b[i]);
  }
  return difference == 0;
}

}  // namespace session

// apps/session/speck_cmac.hpp — the motion command's message authentication code: CMAC
// (NIST SP 800-38B) over the Speck64/128 block cipher, with the key schedule run on the fly.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace session {

constexpr uint8_t kKeyBytes = 16;
constexpr uint8_t kBlockBytes = 8;
constexpr uint8_t kTagBytes = 8;
constexpr uint8_t kSpeckRounds = 27;

/// The per-deployment 128-bit key. Bytes as the Speck implementation guide orders them: bytes
/// 0..3 are the key word k0 (little-endian), 4..7 l0, 8..11 l1, 12..15 l2.
struct Key {
  uint8_t bytes[kKeyBytes];
};

/// Speck64/128 (27 rounds) encryption of one 8-byte block in place: bytes 0..3 are the word y,
/// 4..7 the word x (little-endian), as in the implementation guide's byte test vector. Round keys
/// are derived while encrypting (no 108-byte schedule in RAM). About 3 k cycles on the AVR
/// (docs/radio-session.md).
void speckEncrypt(const Key& key, uint8_t block[kBlockBytes]);

/// CMAC of `message` (0..255 bytes) under `key`: the full 64-bit tag into `tag`.
void cmac(const Key& key, const uint8_t* message, uint8_t lengthBytes, uint8_t tag[kTagBytes]);

/// The same CMAC with the key expanded once: the 27 round keys and both CMAC subkeys kept
/// (124 B of RAM), so a tag costs the message's blocks only, each about half an on-the-fly
/// block. For the key a node or the robot uses for every command.
class CmacKey {
 public:
  CmacKey() : roundKeys_(), k1_(), k2_() {}
  explicit CmacKey(const Key& key) { setKey(key); }
  void setKey(const Key& key);
  /// Speck64/128 of one block with the stored round keys.
  void encrypt(uint8_t block[kBlockBytes]) const;
  void mac(const uint8_t* message, uint8_t lengthBytes, uint8_t tag[kTagBytes]) const;

 private:
  uint32_t roundKeys_[kSpeckRounds];
  uint8_t k1_[kBlockBytes];
  uint8_t k2_[kBlockBytes];
};

/// True when the two tags are equal; the time does not depend on where they differ.
bool isSameTag(const uint8_t* a, const uint8_t* b);

}  // namespace session

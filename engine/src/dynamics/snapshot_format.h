// The snapshot blob's byte-level format (docs/snapshots.md): the checked header, little-endian scalars, variable
// length integers and the payload checksum. Written and read byte by byte, so the blob is the same on every
// machine whatever its endianness or alignment rules.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace tumble::snapshot {

/// "TMBLSNAP": what a Tumble snapshot starts with.
inline constexpr uint8_t magic[8] = {'T', 'M', 'B', 'L', 'S', 'N', 'A', 'P'};
/// Bumped whenever the payload's layout changes: a blob of another version is refused, never guessed at.
inline constexpr uint16_t formatVersion = 4;
/// magic, version, header size, flags, payload size, body / joint / contact / proxy counts, checksum.
inline constexpr uint32_t headerSize = 8 + 2 + 2 + 4 + 4 + 4 + 4 + 4 + 4 + 8;
/// Header flags: the payload starts with the definitions section (its size, then the bodies' types and shapes and
/// the joints' types and links) that World::CreateFromState builds a world from; RestoreState skips it.
inline constexpr uint32_t flagDefinitions = 1u;
inline constexpr uint32_t knownFlags = flagDefinitions;
/// Limits a blob must respect (far above any real world; they keep a corrupt count from asking for gigabytes).
inline constexpr uint32_t maxCount = 1u << 24;

/// A little-endian 64-bit word from 8 bytes (one load on little-endian machines).
inline uint64_t LoadLittle64(const uint8_t* p) {
    uint64_t word;
    std::memcpy(&word, p, sizeof word);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    word = __builtin_bswap64(word);
#endif
    return word;
}
inline void StoreLittle32(uint8_t* p, uint32_t v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    v = __builtin_bswap32(v);
#endif
    std::memcpy(p, &v, sizeof v);
}

/// A 64-bit checksum of the payload, eight bytes at a time in four independent lanes (fast enough to be a small
/// part of the 1 ms budget, and every bit of the input reaches the result).
inline uint64_t Checksum(const uint8_t* data, std::size_t size) {
    constexpr uint64_t k1 = 0x9E3779B97F4A7C15ull, k2 = 0xff51afd7ed558ccdull;
    uint64_t lane[4] = {k1 ^ size, k2, k1 + k2, ~k1};
    std::size_t i = 0;
    for (; i + 32 <= size; i += 32) {
        for (int l = 0; l < 4; ++l) {
            lane[l] ^= LoadLittle64(data + i + 8 * static_cast<std::size_t>(l));
            lane[l] *= k2;
            lane[l] ^= lane[l] >> 31;
        }
    }
    uint64_t h = lane[0] ^ (lane[1] * k1) ^ (lane[2] * k2) ^ (lane[3] * (k1 + 2));
    for (; i < size; ++i) {
        h ^= data[i];
        h *= 0x100000001b3ull;
    }
    h ^= h >> 29;
    h *= 0xc4ceb9fe1a85ec53ull;
    return h ^ (h >> 32);
}

/// Writes a record of known greatest size into room a Writer made (Writer::Begin), then hands the position back
/// (Writer::End): the same encodings as Writer's, without a bounds check per value. Kept in registers while a
/// record is written: a Writer's members live in memory, and every byte stored could alias them, so each of its
/// calls reloads its position; a record written this way does not.
struct RecordWriter {
    uint8_t* p;
    uint8_t* control;   // the control byte of the current group of packed floats
    uint32_t packCount; // packed floats in that group so far

    void U8(uint32_t v) { *p++ = static_cast<uint8_t>(v); }
    void U16(uint32_t v) {
        p[0] = static_cast<uint8_t>(v);
        p[1] = static_cast<uint8_t>(v >> 8);
        p += 2;
    }
    void U32(uint32_t v) {
        StoreLittle32(p, v);
        p += 4;
    }
    void Float(float x) {
        uint32_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        U32(bits);
    }
    void Var(uint32_t v) {
        while (v >= 0x80u) {
            *p++ = static_cast<uint8_t>((v & 0x7fu) | 0x80u);
            v >>= 7;
        }
        *p++ = static_cast<uint8_t>(v);
    }
    void SignedVar(int32_t v) { Var((static_cast<uint32_t>(v) << 1) ^ static_cast<uint32_t>(v >> 31)); }
    void Packed(float x, uint32_t* previous) {
        uint32_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        const uint32_t d = bits ^ *previous;
        *previous = bits;
        PackedBits(d);
    }
    void Predicted(float x, float prediction) {
        uint32_t bits, predicted;
        std::memcpy(&bits, &x, sizeof bits);
        std::memcpy(&predicted, &prediction, sizeof predicted);
        PackedBits(bits ^ predicted);
    }
    void PackedBits(uint32_t d) {
        const uint32_t zeroBytes = d == 0 ? 3u : static_cast<uint32_t>(__builtin_clz(d)) / 8u;
        const uint32_t code = zeroBytes > 3u ? 3u : zeroBytes;
        if (packCount == 0) {
            control = p;
            *p++ = 0;
        }
        *control = static_cast<uint8_t>(*control | (code << (2 * packCount)));
        packCount = (packCount + 1) & 3u;
        StoreLittle32(p, d); // the low bytes first: only 4 - code of them are kept
        p += 4 - code;
    }
};

/// Greatest sizes of RecordWriter's values, for Writer::Begin.
inline constexpr std::size_t maxVarBytes = 5;
inline constexpr std::size_t maxPackedBytes = 5; // 4 bytes and, for the first of a group, its control byte

/// Writes a byte vector from its start, growing it in large steps and trimming it at the end (Finish). A vector
/// that already has the room is not zero-filled first: every byte up to the end is written, in order.
class Writer {
  public:
    explicit Writer(std::vector<uint8_t>* out, std::size_t expected) : m_out(out) {
        const std::size_t room = expected < 64 ? 64 : expected;
        if (m_out->size() < room) m_out->resize(room);
    }

    void U8(uint32_t v) {
        Need(1);
        (*m_out)[m_size++] = static_cast<uint8_t>(v);
    }
    void U16(uint32_t v) {
        Need(2);
        uint8_t* p = m_out->data() + m_size;
        p[0] = static_cast<uint8_t>(v);
        p[1] = static_cast<uint8_t>(v >> 8);
        m_size += 2;
    }
    void U32(uint32_t v) {
        Need(4);
        StoreLittle32(m_out->data() + m_size, v);
        m_size += 4;
    }
    void U64(uint64_t v) {
        U32(static_cast<uint32_t>(v));
        U32(static_cast<uint32_t>(v >> 32));
    }
    void Float(float x) {
        uint32_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        U32(bits);
    }
    /// Unsigned LEB128: 7 bits a byte, small values in one byte.
    void Var(uint32_t v) {
        One(maxVarBytes, [v](RecordWriter& r) { r.Var(v); });
    }
    /// A signed value, zig-zag coded so that small magnitudes of either sign are short.
    void SignedVar(int32_t v) {
        One(maxVarBytes, [v](RecordWriter& r) { r.SignedVar(v); });
    }
    /// A float as the XOR of its bits with the previous float of its stream (*previous): values close to their
    /// predecessor share their top bytes, which are not written. Four floats share a control byte of 2-bit codes
    /// (how many top bytes were zero, up to 3), placed where the first of the four is.
    void Packed(float x, uint32_t* previous) {
        One(maxPackedBytes, [x, previous](RecordWriter& r) { r.Packed(x, previous); });
    }
    /// A float as the XOR of its bits with a prediction's (computed the same way by the reader).
    void Predicted(float x, float prediction) {
        One(maxPackedBytes, [x, prediction](RecordWriter& r) { r.Predicted(x, prediction); });
    }
    /// Room for a record of up to maxBytes, written with the RecordWriter returned; End takes its position back.
    RecordWriter Begin(std::size_t maxBytes) {
        Need(maxBytes + 4); // + 4: a packed float stores four bytes whatever it keeps
        uint8_t* data = m_out->data();
        return RecordWriter{data + m_size, data + m_controlAt, m_packCount};
    }
    void End(const RecordWriter& r) {
        uint8_t* data = m_out->data();
        m_size = static_cast<std::size_t>(r.p - data);
        m_controlAt = static_cast<std::size_t>(r.control - data);
        m_packCount = r.packCount;
    }
    std::size_t Size() const { return m_size; }
    uint8_t* At(std::size_t offset) { return m_out->data() + offset; }
    /// Trims the vector to what was written.
    void Finish() { m_out->resize(m_size); }

  private:
    /// One value written through a RecordWriter: the encodings are RecordWriter's alone.
    template <typename Write>
    void One(std::size_t maxBytes, const Write& write) {
        RecordWriter r = Begin(maxBytes);
        write(r);
        End(r);
    }
    void Need(std::size_t n) {
        if (m_size + n > m_out->size()) [[unlikely]]
            Grow(n);
    }
    void Grow(std::size_t n) { m_out->resize(2 * (m_size + n)); }

    std::vector<uint8_t>* m_out;
    std::size_t m_size = 0;
    std::size_t m_controlAt = 0; // the control byte of the current group of packed floats
    uint32_t m_packCount = 0;    // packed floats in that group so far
};

/// Reads a byte range; any read past the end sets the failed flag and returns zeros, so a parser can read on and
/// check once (no read ever leaves the range).
class Reader {
  public:
    Reader(const uint8_t* data, std::size_t size) : m_begin(data), m_p(data), m_end(data + size) {}

    bool Failed() const { return m_failed; }
    /// Where the next read is, from the start; At(offset) is a reader from there to the same end.
    std::size_t Offset() const { return static_cast<std::size_t>(m_p - m_begin); }
    Reader At(std::size_t offset) const {
        return Reader(m_begin + offset, static_cast<std::size_t>(m_end - m_begin) - offset, m_begin);
    }
    bool AtEnd() const { return m_p == m_end; }
    void Fail() { m_failed = true; }

    uint32_t U8() {
        if (m_p == m_end) {
            m_failed = true;
            return 0;
        }
        return *m_p++;
    }
    uint32_t U16() {
        const uint32_t lo = U8();
        return lo | (U8() << 8);
    }
    uint32_t U32() {
        if (m_end - m_p < 4) {
            m_failed = true;
            m_p = m_end;
            return 0;
        }
        const uint32_t v =
            uint32_t(m_p[0]) | (uint32_t(m_p[1]) << 8) | (uint32_t(m_p[2]) << 16) | (uint32_t(m_p[3]) << 24);
        m_p += 4;
        return v;
    }
    uint64_t U64() {
        const uint64_t lo = U32();
        return lo | (uint64_t(U32()) << 32);
    }
    float Float() {
        const uint32_t bits = U32();
        float x;
        std::memcpy(&x, &bits, sizeof x);
        return x;
    }
    uint32_t Var() {
        uint32_t v = 0;
        for (int shift = 0; shift < 35; shift += 7) {
            const uint32_t byte = U8();
            if (shift == 28 && byte > 0x0fu) break; // more than 32 bits
            v |= (byte & 0x7fu) << shift;
            if ((byte & 0x80u) == 0) return v;
        }
        m_failed = true;
        return 0;
    }
    int32_t SignedVar() {
        const uint32_t v = Var();
        return static_cast<int32_t>((v >> 1) ^ (0u - (v & 1u)));
    }
    /// Writer::Predicted's float.
    __attribute__((always_inline)) float Predicted(float prediction) {
        uint32_t predicted;
        std::memcpy(&predicted, &prediction, sizeof predicted);
        return Packed(&predicted);
    }
    /// Writer::Packed's float.
    __attribute__((always_inline)) float Packed(uint32_t* previous) {
        if (m_packCount == 0) m_control = U8();
        const uint32_t code = (m_control >> (2 * m_packCount)) & 3u;
        m_packCount = (m_packCount + 1) & 3u;
        const uint32_t bytes = 4 - code;
        uint32_t d = 0;
        if (m_end - m_p >= 4) {
            // One load of four bytes, the unwritten top ones masked off.
            std::memcpy(&d, m_p, sizeof d);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
            d = __builtin_bswap32(d);
#endif
            d &= 0xffffffffu >> (8 * code);
            m_p += bytes;
        } else if (static_cast<std::size_t>(m_end - m_p) < bytes) {
            m_failed = true;
            m_p = m_end;
        } else {
            for (uint32_t i = 0; i < bytes; ++i)
                d |= uint32_t(m_p[i]) << (8 * i);
            m_p += bytes;
        }
        const uint32_t bits = d ^ *previous;
        *previous = bits;
        float x;
        std::memcpy(&x, &bits, sizeof x);
        return x;
    }

  private:
    Reader(const uint8_t* data, std::size_t size, const uint8_t* begin)
        : m_begin(begin), m_p(data), m_end(data + size) {}

    const uint8_t* m_begin;
    const uint8_t* m_p;
    const uint8_t* m_end;
    uint32_t m_control = 0;   // the control byte of the current group of packed floats
    uint32_t m_packCount = 0; // packed floats read from that group
    bool m_failed = false;
};

} // namespace tumble::snapshot

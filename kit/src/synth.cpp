// Sounds made from sines, noise and envelopes (synth.h). Each voice is a few lines of additive or
// subtractive synthesis; a fixed-seed noise generator keeps them identical on every run.
#include <tumble/kit/synth.h>

#include <tumble/kit/sound.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>

namespace tumble::kit {

namespace {

constexpr float twoPi = 6.28318530718f;
constexpr float rate = static_cast<float>(SoundManager::sampleRate);

class Noise {
  public:
    explicit Noise(std::uint32_t seed) : state_(seed) {}
    float Next() { // white noise in [-1, 1)
        state_ = state_ * 1664525u + 1013904223u;
        return static_cast<float>(state_ >> 8) / 8388608.0f - 1.0f;
    }

  private:
    std::uint32_t state_;
};

std::vector<float> Make(float seconds, const std::function<float(float t, int i)>& f) {
    std::vector<float> out(static_cast<std::size_t>(seconds * rate));
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = f(static_cast<float>(i) / rate, static_cast<int>(i));
    // 2 ms fade-in and fade-out, so no voice starts or ends with a click.
    const std::size_t ramp = std::min<std::size_t>(out.size() / 2, 88);
    for (std::size_t i = 0; i < ramp; ++i) {
        const float k = static_cast<float>(i) / static_cast<float>(ramp);
        out[i] *= k;
        out[out.size() - 1 - i] *= k;
    }
    // Every voice peaks at the same level; the settings' volume sets how loud it plays.
    float peak = 0.0f;
    for (float x : out)
        peak = std::max(peak, std::abs(x));
    if (peak > 0.0f)
        for (float& x : out)
            x *= 0.8f / peak;
    return out;
}

float Decay(float t, float tau) {
    return std::exp(-t / tau);
}

// A one-pole low-pass over noise, for thuds and rumbles.
struct LowPass {
    float y = 0.0f;
    float operator()(float x, float cutoff) {
        const float a = 1.0f - std::exp(-twoPi * cutoff / rate);
        y += a * (x - y);
        return y;
    }
};

std::vector<float> Cue() { // the cue tip on the ball: a sharp knock with a woody body
    Noise noise(11);
    LowPass lp;
    return Make(0.18f, [&](float t, int) {
        const float knock = lp(noise.Next(), 3000.0f) * Decay(t, 0.006f) * 1.6f;
        const float body = std::sin(twoPi * 420.0f * t) * Decay(t, 0.03f) * 0.5f +
                           std::sin(twoPi * 1250.0f * t) * Decay(t, 0.012f) * 0.25f;
        return 0.8f * (knock + body);
    });
}

std::vector<float> BallClick() { // two phenolic balls: a bright, short click
    Noise noise(23);
    return Make(0.09f, [&](float t, int) {
        const float tone = std::sin(twoPi * 2900.0f * t) * 0.6f + std::sin(twoPi * 4700.0f * t) * 0.3f;
        return 0.7f * (tone * Decay(t, 0.012f) + noise.Next() * Decay(t, 0.002f) * 0.5f);
    });
}

std::vector<float> Thump(float pitch, std::uint32_t seed) { // a cushion or a wooden thud: falling low sine
    Noise noise(seed);
    LowPass lp;
    return Make(0.25f, [&](float t, int) {
        const float f = pitch * (1.0f + 0.8f * Decay(t, 0.02f));
        const float phase = twoPi * f * t;
        return 0.9f * (std::sin(phase) * Decay(t, 0.07f) + lp(noise.Next(), 900.0f) * Decay(t, 0.015f) * 1.5f);
    });
}

std::vector<float> Pocket() { // the ball dropping into the pocket: a knock and a rattle that dies away
    Noise noise(37);
    LowPass lp;
    return Make(0.5f, [&](float t, int) {
        float s = std::sin(twoPi * 150.0f * t) * Decay(t, 0.05f) * 0.7f;
        for (int k = 0; k < 4; ++k) { // bounces on the pocket's leather, closer and softer each time
            const float tk = 0.06f + 0.09f * static_cast<float>(k) - 0.012f * static_cast<float>(k * k);
            if (t > tk)
                s += std::sin(twoPi * (260.0f - 25.0f * static_cast<float>(k)) * (t - tk)) * Decay(t - tk, 0.03f) *
                     (0.5f / static_cast<float>(k + 1));
        }
        return 0.8f * (s + lp(noise.Next(), 1200.0f) * Decay(t, 0.2f) * 0.6f);
    });
}

std::vector<float> Boing() { // a spring: pitch swoops up and wobbles
    float phase = 0.0f;
    return Make(0.5f, [&](float t, int) {
        const float f =
            180.0f + 160.0f * (1.0f - Decay(t, 0.05f)) + 40.0f * std::sin(twoPi * 14.0f * t) * Decay(t, 0.2f);
        phase += twoPi * f / rate;
        return 0.6f * (std::sin(phase) + 0.3f * std::sin(2.0f * phase)) * Decay(t, 0.16f);
    });
}

std::vector<float> Ow() { // Woodie: a short vowel, a buzzy glottal source through two formants
    float phase = 0.0f;
    float b1 = 0.0f, b2 = 0.0f, c1 = 0.0f, c2 = 0.0f;
    return Make(0.32f, [&](float t, int) {
        const float f0 = 330.0f - 140.0f * t / 0.32f;
        phase += f0 / rate;
        phase -= std::floor(phase);
        const float source = 2.0f * phase - 1.0f; // sawtooth
        // Two resonators at the "ow" formants (about 600 Hz and 1000 Hz).
        auto resonate = [](float x, float freq, float bw, float& y1, float& y2) {
            const float r = std::exp(-3.14159265f * bw / rate);
            const float c = 2.0f * r * std::cos(twoPi * freq / rate);
            const float y = (1.0f - r) * x + c * y1 - r * r * y2;
            y2 = y1;
            y1 = y;
            return y;
        };
        const float v = resonate(source, 620.0f, 90.0f, b1, b2) + 0.6f * resonate(source, 1000.0f, 110.0f, c1, c2);
        const float env = std::min(1.0f, t / 0.03f) * Decay(t, 0.12f);
        return 2.2f * v * env;
    });
}

std::vector<float> Clang() { // metal: inharmonic partials with long decays
    return Make(0.8f, [&](float t, int) {
        const float partials[][3] = {
            {520.0f, 0.5f, 0.35f}, {1370.0f, 0.35f, 0.22f}, {2210.0f, 0.25f, 0.15f}, {3490.0f, 0.15f, 0.08f}};
        float s = 0.0f;
        for (const auto& p : partials)
            s += p[1] * std::sin(twoPi * p[0] * t) * Decay(t, p[2]);
        return 0.8f * s;
    });
}

std::vector<float> Tick() { // a clock's tick
    Noise noise(53);
    return Make(0.04f, [&](float t, int) {
        return 0.5f * (std::sin(twoPi * 1800.0f * t) * Decay(t, 0.004f) + noise.Next() * Decay(t, 0.001f) * 0.4f);
    });
}

std::vector<float> Fire() { // the cannon: a noise blast with a low boom
    Noise noise(71);
    LowPass lp;
    return Make(0.7f, [&](float t, int) {
        const float boom = std::sin(twoPi * (60.0f + 60.0f * Decay(t, 0.05f)) * t) * Decay(t, 0.2f);
        return 0.9f * (boom + lp(noise.Next(), 1800.0f * Decay(t, 0.2f) + 200.0f) * Decay(t, 0.15f) * 2.0f);
    });
}

std::vector<float> Notes(const std::vector<float>& notes, float each) { // a little tune
    return Make(each * static_cast<float>(notes.size()) + 0.3f, [&](float t, int) {
        float s = 0.0f;
        for (std::size_t k = 0; k < notes.size(); ++k) {
            const float tk = t - each * static_cast<float>(k);
            if (tk < 0.0f) continue;
            s += (std::sin(twoPi * notes[k] * tk) + 0.3f * std::sin(twoPi * 2.0f * notes[k] * tk)) * Decay(tk, 0.15f);
        }
        return 0.4f * s;
    });
}

std::vector<float> Click() { // a UI click
    return Make(0.03f, [&](float t, int) { return 0.4f * std::sin(twoPi * 1000.0f * t) * Decay(t, 0.005f); });
}

const std::map<std::string, std::function<std::vector<float>()>, std::less<>>& Voices() {
    static const std::map<std::string, std::function<std::vector<float>()>, std::less<>> voices = {
        {"cue", Cue},
        {"ballclick", BallClick},
        {"thump", [] { return Thump(70.0f, 41); }},
        {"thump2", [] { return Thump(110.0f, 43); }},
        {"pocket", Pocket},
        {"boing", Boing},
        {"ow", Ow},
        {"clang", Clang},
        {"tick", Tick},
        {"fire", Fire},
        {"win",
         [] {
             return Notes({523.3f, 659.3f, 784.0f, 1046.5f}, 0.11f);
         }},
        {"lose",
         [] {
             return Notes({392.0f, 370.0f, 349.2f, 261.6f}, 0.2f);
         }},
        {"click", Click},
    };
    return voices;
}

} // namespace

bool Synthesize(std::string_view voice, std::vector<float>& samples) {
    const auto& voices = Voices();
    auto it = voices.find(voice);
    if (it == voices.end()) return false;
    samples = it->second();
    return true;
}

std::vector<std::string> SynthVoices() {
    std::vector<std::string> names;
    for (const auto& v : Voices())
        names.push_back(v.first);
    return names;
}

} // namespace tumble::kit

// The games' sounds synthesised by code (sines, noise and envelopes), so nothing binary is shipped.
// Voices: cue, ballclick, thump, thump2, pocket, boing, ow, clang, tick, fire, win, lose, click.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tumble::kit {

/// Fills `samples` (mono, -1..1, SoundManager::sampleRate) with the voice's sound. False for an unknown voice.
bool Synthesize(std::string_view voice, std::vector<float>& samples);

/// The voices Synthesize knows.
std::vector<std::string> SynthVoices();

} // namespace tumble::kit

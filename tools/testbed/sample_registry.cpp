// The sample list (sample_registry.h).
#include "sample_registry.h"

#include <algorithm>
#include <cctype>

namespace tumble::testbed {

namespace {

// A function-local list: the samples' initialisers may run before any other of this file's statics.
std::vector<SampleEntry>& List() {
    static std::vector<SampleEntry> list;
    return list;
}

std::string Lower(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

} // namespace

bool RegisterSample(SampleEntry entry) {
    std::vector<SampleEntry>& list = List();
    const auto at = std::lower_bound(list.begin(), list.end(), entry, [](const SampleEntry& a, const SampleEntry& b) {
        return a.category != b.category ? a.category < b.category : a.name < b.name;
    });
    list.insert(at, std::move(entry));
    return true;
}

const std::vector<SampleEntry>& Samples() {
    return List();
}

int FindSample(const std::string& fullName) {
    const std::string wanted = Lower(fullName);
    const std::vector<SampleEntry>& list = List();
    for (std::size_t i = 0; i < list.size(); ++i)
        if (Lower(list[i].FullName()) == wanted) return static_cast<int>(i);
    return -1;
}

} // namespace tumble::testbed

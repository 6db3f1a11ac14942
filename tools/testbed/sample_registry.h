// The list of samples. Each sample file registers itself with TUMBLE_SAMPLE(category, name, class) at start-up
// (the samples are linked as object files, so that none is dropped); the list is sorted by category and name,
// whatever order the files' initialisers ran in.
#pragma once

#include "sample.h"
#include "sample_draw.h" // what a sample file needs besides: its DrawExtras draws with it

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tumble::testbed {

struct SampleEntry {
    std::string category; ///< "Joints"
    std::string name;     ///< "Revolute"
    std::function<std::unique_ptr<Sample>(const SampleContext&)> create;

    /// "Joints/Revolute": the name --sample and --list use.
    std::string FullName() const { return category + "/" + name; }
};

/// Adds a sample; returns true (for the registering initialiser).
bool RegisterSample(SampleEntry entry);

/// Every sample, sorted by category, then name.
const std::vector<SampleEntry>& Samples();

/// The index of the sample called `fullName` ("Category/Name", case-insensitive), or -1.
int FindSample(const std::string& fullName);

} // namespace tumble::testbed

#define TUMBLE_SAMPLE_CONCAT2(a, b) a##b
#define TUMBLE_SAMPLE_CONCAT(a, b) TUMBLE_SAMPLE_CONCAT2(a, b)
/// Registers `Class` (a Sample with a constructor taking const SampleContext&) as "category/name".
#define TUMBLE_SAMPLE(category, name, Class)                                                                           \
    namespace {                                                                                                        \
    const bool TUMBLE_SAMPLE_CONCAT(registered_, Class) = ::tumble::testbed::RegisterSample(                           \
        {category, name,                                                                                               \
         [](const ::tumble::testbed::SampleContext& context) -> std::unique_ptr<::tumble::testbed::Sample> {           \
             return std::make_unique<Class>(context);                                                                  \
         }});                                                                                                          \
    }

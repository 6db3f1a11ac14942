// Reading bench-compare's CSV: a plain RFC 4180 subset (comma-separated, optional double quotes with ""
// inside), one record per line, a header naming the columns.
#include "scaling_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tumble::benchplot {

namespace {

// Splits one line into fields; false when a quoted field is not closed or text follows a closing quote.
bool SplitCsvLine(std::string_view line, std::vector<std::string>& fields) {
    fields.clear();
    std::string field;
    std::size_t i = 0;
    while (true) {
        field.clear();
        if (i < line.size() && line[i] == '"') {
            ++i;
            bool closed = false;
            while (i < line.size()) {
                if (line[i] == '"') {
                    if (i + 1 < line.size() && line[i + 1] == '"') {
                        field += '"';
                        i += 2;
                        continue;
                    }
                    ++i;
                    closed = true;
                    break;
                }
                field += line[i++];
            }
            if (!closed || (i < line.size() && line[i] != ',')) return false;
        } else {
            while (i < line.size() && line[i] != ',')
                field += line[i++];
        }
        fields.push_back(field);
        if (i >= line.size()) return true;
        ++i; // the comma
    }
}

std::string_view Trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

// A whole decimal number in [1, 10^9]; false for anything else (signs, spaces, trailing text).
bool ParseCount(std::string_view s, int& out) {
    if (s.empty() || s.size() > 10) return false;
    long long value = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
        value = value * 10 + (c - '0');
    }
    if (value < 1 || value > 1000000000) return false;
    out = static_cast<int>(value);
    return true;
}

// A finite floating-point number taking the whole field.
bool ParseReal(std::string_view s, double& out) {
    if (s.empty() || s.size() > 64) return false;
    const std::string text(s);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return false;
    out = value;
    return true;
}

int Column(const std::vector<std::string>& header, std::string_view name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (Trim(header[i]) == name) return static_cast<int>(i);
    return -1;
}

} // namespace

bool ParseScalingCsv(std::string_view text, ScalingData& out, std::string& error) {
    std::vector<std::string> header, fields;
    int lineNumber = 0;
    int scene = -1, engine = -1, ms = -1, bodies = -1;
    ScalingData data;
    std::size_t start = 0;
    bool haveHeader = false;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = Trim(text.substr(start, end - start));
        start = end + 1;
        ++lineNumber;
        if (line.empty()) continue;
        const std::string where = "line " + std::to_string(lineNumber) + ": ";
        if (!SplitCsvLine(line, haveHeader ? fields : header)) {
            error = where + "unbalanced quotes";
            return false;
        }
        if (!haveHeader) {
            haveHeader = true;
            scene = Column(header, "scene");
            engine = Column(header, "engine");
            ms = Column(header, "cpu_ms_per_step");
            bodies = Column(header, "bodies");
            for (const auto& [index, name] :
                 {std::pair{scene, "scene"}, std::pair{engine, "engine"}, std::pair{ms, "cpu_ms_per_step"}})
                if (index < 0) {
                    error = where + "the header has no '" + name + "' column (is this bench-compare's CSV?)";
                    return false;
                }
            continue;
        }
        if (fields.size() != header.size()) {
            error =
                where + std::to_string(fields.size()) + " fields where the header has " + std::to_string(header.size());
            return false;
        }
        const std::string_view sceneName = Trim(fields[static_cast<std::size_t>(scene)]);
        if (sceneName.substr(0, 5) != "rain_") continue;
        int n = 0;
        if (!ParseCount(sceneName.substr(5), n)) {
            int count = 0;
            if (bodies < 0 || !ParseCount(Trim(fields[static_cast<std::size_t>(bodies)]), count) || count < 2) {
                error = where + "cannot tell the box count of scene '" + std::string(sceneName) + "'";
                return false;
            }
            n = count - 1;
        }
        const std::string_view msText = Trim(fields[static_cast<std::size_t>(ms)]);
        double value = 0.0;
        if (!ParseReal(msText, value) || !(value > 0.0)) {
            error = where + "cpu_ms_per_step '" + std::string(msText) + "' is not a positive number";
            return false;
        }
        const std::string engineName(Trim(fields[static_cast<std::size_t>(engine)]));
        if (engineName.empty()) {
            error = where + "the engine name is empty";
            return false;
        }
        ScalingSeries* series = nullptr;
        for (ScalingSeries& s : data.series)
            if (s.engine == engineName) series = &s;
        if (!series) {
            data.series.push_back({engineName, {}, {}});
            series = &data.series.back();
        }
        // Insert in order of N; the same engine twice at one N is ambiguous, so it is an error.
        std::size_t at = 0;
        while (at < series->boxes.size() && series->boxes[at] < n)
            ++at;
        if (at < series->boxes.size() && series->boxes[at] == n) {
            error = where + "a second row for " + engineName + " at " + std::to_string(n) + " boxes";
            return false;
        }
        series->boxes.insert(series->boxes.begin() + static_cast<std::ptrdiff_t>(at), n);
        series->msPerStep.insert(series->msPerStep.begin() + static_cast<std::ptrdiff_t>(at), value);
    }
    if (!haveHeader) {
        error = "the file is empty";
        return false;
    }
    if (data.series.empty()) {
        error = "no rain_<N> rows (the scaling scenes) in the file";
        return false;
    }
    out = std::move(data);
    return true;
}

bool LoadScalingCsv(const std::string& file, ScalingData& out, std::string& error) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        error = file + ": is a directory, not a CSV file";
        return false;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = file + ": cannot read (" + std::strerror(errno) + ")";
        return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (!ParseScalingCsv(text.str(), out, error)) {
        error = file + ": " + error;
        return false;
    }
    return true;
}

} // namespace tumble::benchplot

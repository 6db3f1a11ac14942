// The summary's JSON.
#include <tumble/kit/json.h>

#include <cmath>
#include <cstdio>

namespace tumble::kit {

Json& Json::Set(std::string_view key, Json value) {
    if (type_ == Type::Null) type_ = Type::Object;
    for (auto& member : members_)
        if (member.first == key) {
            member.second = std::move(value);
            return *this;
        }
    members_.emplace_back(std::string(key), std::move(value));
    return *this;
}

Json& Json::Push(Json value) {
    if (type_ == Type::Null) type_ = Type::Array;
    items_.push_back(std::move(value));
    return *this;
}

std::string Json::Dump() const {
    std::string out;
    DumpTo(out, 0);
    out += '\n';
    return out;
}

namespace {

void Quote(std::string& out, const std::string& s) {
    out += '"';
    for (const char c : s) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                } else {
                    out += c;
                }
        }
    }
    out += '"';
}

} // namespace

void Json::DumpTo(std::string& out, int depth) const {
    switch (type_) {
        case Type::Null:
            out += "null";
            break;
        case Type::Bool:
            out += bool_ ? "true" : "false";
            break;
        case Type::Number: {
            if (!std::isfinite(number_)) {
                out += "null";
                break;
            }
            char buf[64];
            if (integer_)
                std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(number_));
            else {
                // Three decimals are below anything a game shows and keep equal runs byte-identical.
                std::snprintf(buf, sizeof buf, "%.3f", number_);
                std::string s = buf;
                while (s.back() == '0')
                    s.pop_back();
                if (s.back() == '.') s.pop_back();
                if (s == "-0") s = "0";
                out += s;
                break;
            }
            out += buf;
            break;
        }
        case Type::String:
            Quote(out, string_);
            break;
        case Type::Array:
            out += '[';
            for (std::size_t i = 0; i < items_.size(); ++i) {
                if (i) out += ", ";
                items_[i].DumpTo(out, depth + 1);
            }
            out += ']';
            break;
        case Type::Object:
            out += '{';
            for (std::size_t i = 0; i < members_.size(); ++i) {
                out += i ? "," : "";
                out += depth == 0 ? "\n  " : (i ? " " : "");
                Quote(out, members_[i].first);
                out += ": ";
                members_[i].second.DumpTo(out, depth + 1);
            }
            if (depth == 0 && !members_.empty()) out += '\n';
            out += '}';
            break;
    }
}

} // namespace tumble::kit

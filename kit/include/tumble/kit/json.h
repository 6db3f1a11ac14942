// A small JSON value for the run summary (`--summary`): objects keep their keys in insertion order and
// numbers are printed with fixed precision, so equal runs give byte-identical summaries.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tumble::kit {

class Json {
  public:
    enum class Type { Null, Bool, Number, String, Array, Object };

    Json() = default;
    Json(bool b) : type_(Type::Bool), bool_(b) {}
    Json(int n) : type_(Type::Number), number_(n), integer_(true) {}
    Json(double x) : type_(Type::Number), number_(x) {}
    Json(float x) : type_(Type::Number), number_(static_cast<double>(x)) {}
    Json(const char* s) : type_(Type::String), string_(s) {}
    Json(std::string s) : type_(Type::String), string_(std::move(s)) {}
    Json(std::string_view s) : type_(Type::String), string_(s) {}

    static Json Array() { return Json(Type::Array); }
    static Json Object() { return Json(Type::Object); }

    Type GetType() const { return type_; }

    /// Object: sets a member (replacing one of the same key) and returns this object.
    Json& Set(std::string_view key, Json value);
    /// Array: appends and returns this array.
    Json& Push(Json value);

    /// Serialised, compact except one member per line at the top level.
    std::string Dump() const;

  private:
    explicit Json(Type t) : type_(t) {}
    void DumpTo(std::string& out, int depth) const;

    Type type_ = Type::Null;
    bool bool_ = false;
    double number_ = 0.0;
    bool integer_ = false;
    std::string string_;
    std::vector<Json> items_;
    std::vector<std::pair<std::string, Json>> members_;
};

} // namespace tumble::kit

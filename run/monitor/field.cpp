#include "run/monitor/field.hpp"

#include "common/json.hpp"

#include <charconv>

namespace swarm::monitor {

namespace {

void write(JsonWriter& w, const JsonValue& v)
{
    switch (v.kind) {
    case JsonValue::Kind::null: w.null(); break;
    case JsonValue::Kind::boolean: w.value(v.boolean); break;
    case JsonValue::Kind::integer: w.value(v.integer); break;
    case JsonValue::Kind::number: w.value(v.number); break;
    case JsonValue::Kind::string: w.value(v.string); break;
    case JsonValue::Kind::array:
        w.begin_array();
        for (const auto& item : v.array)
            write(w, item);
        w.end_array();
        break;
    case JsonValue::Kind::object:
        w.begin_object();
        for (const auto& [key, item] : v.object) {
            w.key(key);
            write(w, item);
        }
        w.end_object();
        break;
    }
}

} // namespace

std::optional<std::string> select_field(std::string_view json, std::string_view path)
{
    const JsonValue root = parse_json(json);
    const JsonValue* at = &root;
    while (at != nullptr && !path.empty()) {
        const auto dot = path.find('.');
        const std::string_view name = path.substr(0, dot);
        path = dot == std::string_view::npos ? std::string_view{} : path.substr(dot + 1);
        if (at->kind == JsonValue::Kind::array) {
            std::size_t index = 0;
            const auto [end, error] = std::from_chars(name.data(), name.data() + name.size(), index);
            at = error == std::errc{} && end == name.data() + name.size() && index < at->array.size()
                     ? &at->array[index]
                     : nullptr;
        } else {
            at = at->find(name);
        }
    }
    if (at == nullptr)
        return std::nullopt;
    JsonWriter w;
    write(w, *at);
    return w.str();
}

} // namespace swarm::monitor

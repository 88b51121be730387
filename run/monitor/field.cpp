#include "run/monitor/field.hpp"

#include "common/json.hpp"

#include <charconv>

namespace swarm::monitor {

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
    w.value(*at);
    return w.str();
}

} // namespace swarm::monitor

#include "common/json.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace swarm {
namespace {

class Parser {
public:
    explicit Parser(std::string_view text) : m_text(text) {}

    JsonValue document() {
        JsonValue v = value(0);
        skip_space();
        if (m_pos != m_text.size()) fail("trailing characters after the JSON value");
        return v;
    }

private:
    // Deep nesting only comes from a broken file; stop before the stack does.
    static constexpr int k_max_depth = 64;

    [[noreturn]] void fail(const std::string& reason) const {
        throw JsonError("column " + std::to_string(m_pos + 1) + ": " + reason);
    }
    void skip_space() {
        while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\r' ||
                                         m_text[m_pos] == '\n'))
            ++m_pos;
    }
    char peek() {
        skip_space();
        if (m_pos >= m_text.size()) fail("unexpected end of line");
        return m_text[m_pos];
    }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++m_pos;
    }
    bool literal(std::string_view word) {
        if (m_text.substr(m_pos, word.size()) != word) return false;
        m_pos += word.size();
        return true;
    }

    JsonValue value(int depth) {
        if (depth > k_max_depth) fail("nesting too deep");
        JsonValue v;
        const char c = peek();
        if (c == '{') {
            v.kind = JsonValue::Kind::object;
            ++m_pos;
            if (peek() == '}') { ++m_pos; return v; }
            for (;;) {
                if (peek() != '"') fail("expected a string key");
                std::string k = string();
                expect(':');
                v.object.emplace_back(std::move(k), value(depth + 1));
                if (peek() == ',') { ++m_pos; continue; }
                expect('}');
                return v;
            }
        }
        if (c == '[') {
            v.kind = JsonValue::Kind::array;
            ++m_pos;
            if (peek() == ']') { ++m_pos; return v; }
            for (;;) {
                v.array.push_back(value(depth + 1));
                if (peek() == ',') { ++m_pos; continue; }
                expect(']');
                return v;
            }
        }
        if (c == '"') {
            v.kind = JsonValue::Kind::string;
            v.string = string();
            return v;
        }
        if (literal("true")) { v.kind = JsonValue::Kind::boolean; v.boolean = true; return v; }
        if (literal("false")) { v.kind = JsonValue::Kind::boolean; return v; }
        if (literal("null")) return v;
        if (c == '-' || (c >= '0' && c <= '9')) return number();
        fail(std::string("unexpected character '") + c + "'");
    }

    std::string string() {
        ++m_pos; // opening quote
        std::string out;
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos++];
            if (c == '"') return out;
            if (c != '\\') { out += c; continue; }
            if (m_pos >= m_text.size()) break;
            const char e = m_text[m_pos++];
            switch (e) {
            case '"': case '\\': case '/': out += e; break;
            case 'n': out += '\n'; break;
            case 't': out += '\t'; break;
            case 'r': out += '\r'; break;
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'u':
                // The logs are ASCII; keep \u escapes verbatim rather than decode UTF-16.
                if (m_pos + 4 > m_text.size()) fail("short \\u escape");
                out += "\\u";
                out += m_text.substr(m_pos, 4);
                m_pos += 4;
                break;
            default: fail(std::string("bad escape '\\") + e + "'");
            }
        }
        fail("unterminated string");
    }

    JsonValue number() {
        const std::size_t start = m_pos;
        bool fractional = false;
        if (m_text[m_pos] == '-') ++m_pos;
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos];
            if (c >= '0' && c <= '9') { ++m_pos; continue; }
            if (c == '.' || c == 'e' || c == 'E' || c == '+' || (c == '-' && m_pos > start)) {
                fractional = true;
                ++m_pos;
                continue;
            }
            break;
        }
        const std::string_view digits = m_text.substr(start, m_pos - start);
        JsonValue v;
        const char* first = digits.data();
        const char* last = digits.data() + digits.size();
        if (!fractional) {
            v.kind = JsonValue::Kind::integer;
            const auto [ptr, ec] = std::from_chars(first, last, v.integer);
            if (ec == std::errc() && ptr == last) return v;
        }
        v.kind = JsonValue::Kind::number;
        const auto [ptr, ec] = std::from_chars(first, last, v.number);
        if (ec != std::errc() || ptr != last) {
            m_pos = start;
            fail("bad number '" + std::string(digits) + "'");
        }
        return v;
    }

    std::string_view m_text;
    std::size_t m_pos = 0;
};

} // namespace

const JsonValue* JsonValue::find(std::string_view key) const {
    for (const auto& [k, v] : object)
        if (k == key) return &v;
    return nullptr;
}

JsonValue parse_json(std::string_view text) { return Parser(text).document(); }

void JsonWriter::separate() {
    if (m_after_key) { m_after_key = false; return; }
    if (!m_first.empty()) {
        if (!m_first.back()) m_out += ',';
        m_first.back() = false;
    }
}

JsonWriter& JsonWriter::begin_object() { separate(); m_out += '{'; m_first.push_back(true); return *this; }
JsonWriter& JsonWriter::end_object() { m_out += '}'; m_first.pop_back(); return *this; }
JsonWriter& JsonWriter::begin_array() { separate(); m_out += '['; m_first.push_back(true); return *this; }
JsonWriter& JsonWriter::end_array() { m_out += ']'; m_first.pop_back(); return *this; }

JsonWriter& JsonWriter::key(std::string_view name) {
    value(name);
    m_out += ':';
    m_after_key = true;
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
    separate();
    m_out += '"';
    for (const char c : text) {
        if (c == '"' || c == '\\') { m_out += '\\'; m_out += c; }
        else if (c == '\n') m_out += "\\n";
        else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
            m_out += buf;
        } else m_out += c;
    }
    m_out += '"';
    return *this;
}

JsonWriter& JsonWriter::value(bool flag) { separate(); m_out += flag ? "true" : "false"; return *this; }
JsonWriter& JsonWriter::value(std::int64_t number) { separate(); m_out += std::to_string(number); return *this; }
JsonWriter& JsonWriter::value(std::uint64_t number) { separate(); m_out += std::to_string(number); return *this; }

JsonWriter& JsonWriter::value(double number) {
    if (!std::isfinite(number)) return null();
    separate();
    // Shortest text that reads back as the same double: 12.3 stays 12.3.
    char buf[32];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, number);
    m_out.append(buf, ec == std::errc() ? ptr : buf);
    return *this;
}

JsonWriter& JsonWriter::null() { separate(); m_out += "null"; return *this; }

} // namespace swarm

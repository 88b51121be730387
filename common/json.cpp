#include "common/json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace swarm {
namespace {

class Parser {
public:
    explicit Parser(std::string_view text) : m_text(text) {}

    JsonValue document()
    {
        JsonValue v = value(0);
        skip_space();
        if (m_pos != m_text.size())
            fail("trailing characters after the JSON value");
        return v;
    }

private:
    // Deep nesting only comes from a broken file; stop before the stack does.
    static constexpr int max_depth = 64;

    [[noreturn]] void fail(const std::string& reason) const
    {
        throw JsonError("column " + std::to_string(m_pos + 1) + ": " + reason);
    }
    void skip_space()
    {
        while (m_pos < m_text.size() &&
               (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\r' || m_text[m_pos] == '\n'))
            ++m_pos;
    }
    char peek()
    {
        skip_space();
        if (m_pos >= m_text.size())
            fail("unexpected end of line");
        return m_text[m_pos];
    }
    void expect(char c)
    {
        if (peek() != c)
            fail(std::string("expected '") + c + "'");
        ++m_pos;
    }
    bool literal(std::string_view word)
    {
        if (m_text.substr(m_pos, word.size()) != word)
            return false;
        m_pos += word.size();
        return true;
    }

    JsonValue value(int depth)
    {
        if (depth > max_depth)
            fail("nesting too deep");
        JsonValue v;
        const char c = peek();
        if (c == '{') {
            v.kind = JsonValue::Kind::object;
            ++m_pos;
            if (peek() == '}') {
                ++m_pos;
                return v;
            }
            for (;;) {
                if (peek() != '"')
                    fail("expected a string key");
                std::string k = string();
                expect(':');
                v.object.emplace_back(std::move(k), value(depth + 1));
                if (peek() == ',') {
                    ++m_pos;
                    continue;
                }
                expect('}');
                return v;
            }
        }
        if (c == '[') {
            v.kind = JsonValue::Kind::array;
            ++m_pos;
            if (peek() == ']') {
                ++m_pos;
                return v;
            }
            for (;;) {
                v.array.push_back(value(depth + 1));
                if (peek() == ',') {
                    ++m_pos;
                    continue;
                }
                expect(']');
                return v;
            }
        }
        if (c == '"') {
            v.kind = JsonValue::Kind::string;
            v.string = string();
            return v;
        }
        if (literal("true")) {
            v.kind = JsonValue::Kind::boolean;
            v.boolean = true;
            return v;
        }
        if (literal("false")) {
            v.kind = JsonValue::Kind::boolean;
            return v;
        }
        if (literal("null"))
            return v;
        if (c == '-' || (c >= '0' && c <= '9'))
            return number();
        fail(std::string("unexpected character '") + c + "'");
    }

    std::string string()
    {
        ++m_pos; // opening quote
        std::string out;
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos++];
            if (c == '"')
                return out;
            if (c != '\\') {
                out += c;
                continue;
            }
            if (m_pos >= m_text.size())
                break;
            const char e = m_text[m_pos++];
            switch (e) {
            case '"':
            case '\\':
            case '/': out += e; break;
            case 'n': out += '\n'; break;
            case 't': out += '\t'; break;
            case 'r': out += '\r'; break;
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'u': append_utf8(out, code_point()); break;
            default: fail(std::string("bad escape '\\") + e + "'");
            }
        }
        fail("unterminated string");
    }

    // A \u escape names a UTF-16 unit; a character beyond the BMP takes a surrogate pair of them.
    unsigned hex4()
    {
        if (m_pos + 4 > m_text.size())
            fail("short \\u escape");
        unsigned v = 0;
        const auto [ptr, ec] = std::from_chars(m_text.data() + m_pos, m_text.data() + m_pos + 4, v, 16);
        if (ec != std::errc() || ptr != m_text.data() + m_pos + 4)
            fail("bad \\u escape");
        m_pos += 4;
        return v;
    }
    unsigned code_point()
    {
        const unsigned first = hex4();
        if (first >= 0xDC00 && first <= 0xDFFF)
            fail("unpaired surrogate in \\u escape");
        if (first < 0xD800 || first > 0xDBFF)
            return first;
        if (m_text.substr(m_pos, 2) != "\\u")
            fail("unpaired surrogate in \\u escape");
        m_pos += 2;
        const unsigned second = hex4();
        if (second < 0xDC00 || second > 0xDFFF)
            fail("unpaired surrogate in \\u escape");
        return 0x10000 + ((first - 0xD800) << 10) + (second - 0xDC00);
    }
    static void append_utf8(std::string& out, unsigned cp)
    {
        auto byte = [&](unsigned b) { out += static_cast<char>(b); };
        if (cp < 0x80)
            byte(cp);
        else if (cp < 0x800) {
            byte(0xC0 | (cp >> 6));
            byte(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            byte(0xE0 | (cp >> 12));
            byte(0x80 | ((cp >> 6) & 0x3F));
            byte(0x80 | (cp & 0x3F));
        } else {
            byte(0xF0 | (cp >> 18));
            byte(0x80 | ((cp >> 12) & 0x3F));
            byte(0x80 | ((cp >> 6) & 0x3F));
            byte(0x80 | (cp & 0x3F));
        }
    }

    JsonValue number()
    {
        const std::size_t start = m_pos;
        bool fractional = false;
        if (m_text[m_pos] == '-')
            ++m_pos;
        while (m_pos < m_text.size()) {
            const char c = m_text[m_pos];
            if (c >= '0' && c <= '9') {
                ++m_pos;
                continue;
            }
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
            if (ec == std::errc() && ptr == last) {
                v.number = static_cast<double>(v.integer);
                return v;
            }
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

const JsonValue* JsonValue::find(std::string_view key) const
{
    for (const auto& [k, v] : object)
        if (k == key)
            return &v;
    return nullptr;
}

JsonValue parse_json(std::string_view text) { return Parser(text).document(); }

void JsonWriter::separate()
{
    if (m_after_key) {
        m_after_key = false;
        return;
    }
    if (m_open.empty()) {
        if (!m_out.empty())
            throw std::logic_error("JsonWriter: a second value after the document");
        return;
    }
    if (m_open.back().object)
        throw std::logic_error("JsonWriter: a value in an object needs a key first");
    if (!m_open.back().first)
        m_out += ',';
    m_open.back().first = false;
}

void JsonWriter::close(bool object)
{
    if (m_open.empty() || m_open.back().object != object || m_after_key)
        throw std::logic_error(object ? "JsonWriter: end_object without its begin_object or after a key"
                                      : "JsonWriter: end_array without its begin_array");
    m_out += object ? '}' : ']';
    m_open.pop_back();
}

JsonWriter& JsonWriter::begin_object()
{
    separate();
    m_out += '{';
    m_open.push_back({true, true});
    return *this;
}
JsonWriter& JsonWriter::end_object()
{
    close(true);
    return *this;
}
JsonWriter& JsonWriter::begin_array()
{
    separate();
    m_out += '[';
    m_open.push_back({false, true});
    return *this;
}
JsonWriter& JsonWriter::end_array()
{
    close(false);
    return *this;
}

JsonWriter& JsonWriter::key(std::string_view name)
{
    if (m_open.empty() || !m_open.back().object || m_after_key)
        throw std::logic_error("JsonWriter: key \"" + std::string(name) + "\" outside an object or after a key");
    if (!m_open.back().first)
        m_out += ',';
    m_open.back().first = false;
    append_string(name);
    m_out += ':';
    m_after_key = true;
    return *this;
}

void JsonWriter::append_string(std::string_view text)
{
    m_out += '"';
    for (const char c : text) {
        switch (c) {
        case '"': m_out += "\\\""; break;
        case '\\': m_out += "\\\\"; break;
        case '\n': m_out += "\\n"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
                m_out += buf;
            } else
                m_out += c; // UTF-8 passes through
        }
    }
    m_out += '"';
}

JsonWriter& JsonWriter::value(std::string_view text)
{
    separate();
    append_string(text);
    return *this;
}

JsonWriter& JsonWriter::value(bool flag)
{
    separate();
    m_out += flag ? "true" : "false";
    return *this;
}
JsonWriter& JsonWriter::value(std::int64_t number)
{
    separate();
    m_out += std::to_string(number);
    return *this;
}
JsonWriter& JsonWriter::value(std::uint64_t number)
{
    separate();
    m_out += std::to_string(number);
    return *this;
}

JsonWriter& JsonWriter::value(double number)
{
    if (!std::isfinite(number))
        return null();
    separate();
    char buf[32];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, number);
    m_out.append(buf, ec == std::errc() ? ptr : buf);
    return *this;
}

JsonWriter& JsonWriter::value(double number, int precision)
{
    if (!std::isfinite(number))
        return null();
    separate();
    char buf[64];
    const int n = std::snprintf(buf, sizeof buf, "%.*g", precision, number);
    m_out.append(buf, n > 0 ? std::min(static_cast<std::size_t>(n), sizeof buf - 1) : 0);
    return *this;
}

JsonWriter& JsonWriter::null()
{
    separate();
    m_out += "null";
    return *this;
}

JsonWriter& JsonWriter::value(const JsonValue& v)
{
    switch (v.kind) {
    case JsonValue::Kind::null: return null();
    case JsonValue::Kind::boolean: return value(v.boolean);
    case JsonValue::Kind::integer: return value(v.integer);
    case JsonValue::Kind::number: return value(v.number);
    case JsonValue::Kind::string: return value(std::string_view(v.string));
    case JsonValue::Kind::array:
        begin_array();
        for (const JsonValue& e : v.array)
            value(e);
        return end_array();
    case JsonValue::Kind::object:
        begin_object();
        for (const auto& [k, e] : v.object)
            key(k).value(e);
        return end_object();
    }
    return *this;
}

const std::string& JsonWriter::str() const
{
    if (!m_open.empty() || m_after_key)
        throw std::logic_error("JsonWriter: the document is not complete");
    return m_out;
}

} // namespace swarm

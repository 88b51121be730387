#include "common/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace swarm {
namespace {

// The message of the error parsing `text` throws.
std::string parse_error(std::string_view text)
{
    try {
        (void)parse_json(text);
    } catch (const JsonError& e) {
        return e.what();
    }
    return "no error";
}

TEST(Json, ANestedDocumentWithEveryKindOfValueReadsBackAsWritten)
{
    JsonWriter w;
    w.begin_object();
    w.key("null").null();
    w.key("yes").value(true);
    w.key("no").value(false);
    w.key("int").value(-42);
    w.key("count").value(std::uint64_t{7});
    w.key("id").value(3u);
    w.key("pi").value(3.25);
    w.key("text").value("fire");
    w.key("missing").value(std::optional<int>{});
    w.key("present").value(std::optional<int>{5});
    w.key("list").begin_array().value(1).begin_object().key("deep").begin_array().end_array().end_object().end_array();
    w.key("empty").begin_object().end_object();
    w.key("ids").array(std::vector<std::uint32_t>{4, 5, 6});
    w.end_object();
    EXPECT_EQ(w.str(), "{\"null\":null,\"yes\":true,\"no\":false,\"int\":-42,\"count\":7,\"id\":3,\"pi\":3.25,"
                       "\"text\":\"fire\",\"missing\":null,\"present\":5,\"list\":[1,{\"deep\":[]}],\"empty\":{},"
                       "\"ids\":[4,5,6]}");

    const JsonValue v = parse_json(w.str());
    ASSERT_EQ(v.kind, JsonValue::Kind::object);
    ASSERT_EQ(v.object.size(), 13u);
    EXPECT_EQ(v.object[0].first, "null") << "members keep their order";
    EXPECT_EQ(v.find("null")->kind, JsonValue::Kind::null);
    EXPECT_TRUE(v.find("yes")->boolean);
    EXPECT_EQ(v.find("no")->kind, JsonValue::Kind::boolean);
    EXPECT_FALSE(v.find("no")->boolean);
    EXPECT_EQ(v.find("int")->integer, -42);
    EXPECT_EQ(v.find("count")->integer, 7);
    EXPECT_EQ(v.find("id")->integer, 3);
    EXPECT_EQ(v.find("pi")->kind, JsonValue::Kind::number);
    EXPECT_EQ(v.find("pi")->number, 3.25);
    EXPECT_EQ(v.find("text")->string, "fire");
    EXPECT_EQ(v.find("missing")->kind, JsonValue::Kind::null);
    EXPECT_EQ(v.find("present")->integer, 5);
    const JsonValue& list = *v.find("list");
    ASSERT_EQ(list.array.size(), 2u);
    EXPECT_EQ(list.array[0].integer, 1);
    EXPECT_EQ(list.array[1].find("deep")->kind, JsonValue::Kind::array);
    EXPECT_TRUE(list.array[1].find("deep")->array.empty());
    EXPECT_EQ(v.find("empty")->kind, JsonValue::Kind::object);
    EXPECT_EQ(v.find("ids")->array.at(2).integer, 6);
    EXPECT_EQ(v.find("absent"), nullptr);
}

TEST(Json, StringsWithQuotesBackslashesControlCharactersAndUtf8ReadBackAsWritten)
{
    const std::string nasty = std::string("say \"hi\" \\ back/slash\n\t\r\b\f") + '\x01' + '\x1f' +
                              "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x94\xa5";
    JsonWriter w;
    w.begin_object().key(nasty).value(nasty).end_object();
    EXPECT_EQ(w.str().find('\n'), std::string::npos) << "a line stays one line";
    const JsonValue v = parse_json(w.str());
    ASSERT_EQ(v.object.size(), 1u);
    EXPECT_EQ(v.object[0].first, nasty);
    EXPECT_EQ(v.object[0].second.string, nasty);
}

TEST(Json, UnicodeEscapesBecomeUtf8IncludingSurrogatePairs)
{
    EXPECT_EQ(parse_json(R"("\u0041\u00e9\u20AC\ud83d\udd25\/")").string, "A\xc3\xa9\xe2\x82\xac\xf0\x9f\x94\xa5/");
    EXPECT_NE(parse_error(R"("\ud83d")").find("unpaired surrogate"), std::string::npos);
    EXPECT_NE(parse_error(R"("\udd25")").find("unpaired surrogate"), std::string::npos);
    EXPECT_NE(parse_error(R"("\u12")").find("\\u escape"), std::string::npos);
    EXPECT_NE(parse_error(R"("\u12g4")").find("bad \\u escape"), std::string::npos);
}

TEST(Json, IntegersAtTheInt64LimitsReadBackExactly)
{
    constexpr auto min = std::numeric_limits<std::int64_t>::min();
    constexpr auto max = std::numeric_limits<std::int64_t>::max();
    JsonWriter w;
    w.begin_array().value(min).value(max).value(std::uint64_t{0}).end_array();
    EXPECT_EQ(w.str(), "[-9223372036854775808,9223372036854775807,0]");
    const JsonValue v = parse_json(w.str());
    EXPECT_EQ(v.array[0].kind, JsonValue::Kind::integer);
    EXPECT_EQ(v.array[0].integer, min);
    EXPECT_EQ(v.array[1].integer, max);
    EXPECT_EQ(v.array[2].integer, 0);
}

TEST(Json, AnUnsignedBeyondInt64IsWrittenExactlyAndReadAsANumber)
{
    constexpr auto max = std::numeric_limits<std::uint64_t>::max();
    JsonWriter w;
    w.value(max);
    EXPECT_EQ(w.str(), "18446744073709551615");
    const JsonValue v = parse_json(w.str());
    EXPECT_EQ(v.kind, JsonValue::Kind::number);
    EXPECT_EQ(v.number, static_cast<double>(max));
}

TEST(Json, DoublesReadBackAsTheSameDouble)
{
    for (const double d : {0.1, -2.5, 12.3, 1e300, -1e-300, 5e-324, 123456789.123456789, 1.0 / 3.0}) {
        JsonWriter w;
        w.value(d);
        const JsonValue v = parse_json(w.str());
        EXPECT_EQ(v.number, d) << w.str();
    }
    JsonWriter w;
    w.value(12.3);
    EXPECT_EQ(w.str(), "12.3") << "the shortest text";
}

TEST(Json, AWholeDoubleReadsBackAsAnIntegerWhoseNumberIsSetToo)
{
    JsonWriter w;
    w.value(3.0);
    EXPECT_EQ(w.str(), "3");
    const JsonValue v = parse_json(w.str());
    EXPECT_EQ(v.kind, JsonValue::Kind::integer);
    EXPECT_EQ(v.integer, 3);
    EXPECT_EQ(v.number, 3.0);
}

TEST(Json, ADoubleThatIsNotFiniteIsWrittenAsNull)
{
    JsonWriter w;
    w.begin_array()
        .value(std::numeric_limits<double>::infinity())
        .value(std::nan(""))
        .value(-std::numeric_limits<double>::infinity(), 6)
        .end_array();
    EXPECT_EQ(w.str(), "[null,null,null]");
}

TEST(Json, APrecisionWritesWhatAnOstreamWritesAtThatPrecision)
{
    for (const double d :
         {12.345678, 0.0, -0.0, 0.5, 100.0, 1234567.0, 1e-7, 0.000123456789, 59.99999999, 3e21, -7.25}) {
        std::ostringstream reference;
        reference << d;
        JsonWriter w;
        w.value(d, 6);
        EXPECT_EQ(w.str(), reference.str());
    }
    JsonWriter w;
    w.value(12.345678, 6);
    EXPECT_EQ(w.str(), "12.3457");
}

TEST(Json, ParseErrorsNameTheColumn)
{
    EXPECT_EQ(parse_error("{\"a\":1,}"), "column 8: expected a string key");
    EXPECT_EQ(parse_error("{\"a\" 1}"), "column 6: expected ':'");
    EXPECT_EQ(parse_error("[1,2"), "column 5: unexpected end of line");
    EXPECT_EQ(parse_error("{} x"), "column 4: trailing characters after the JSON value");
    EXPECT_EQ(parse_error("  @"), "column 3: unexpected character '@'");
    EXPECT_EQ(parse_error("[1.2.3e]"), "column 2: bad number '1.2.3e'");
    EXPECT_EQ(parse_error("\"open"), "column 6: unterminated string");
    EXPECT_EQ(parse_error("\"\\x\""), "column 4: bad escape '\\x'");
    EXPECT_EQ(parse_error(std::string(100, '[')), "column 66: nesting too deep");
}

TEST(Json, WritingOutOfOrderIsALogicError)
{
    EXPECT_THROW(JsonWriter().key("a"), std::logic_error) << "a key outside an object";
    EXPECT_THROW(JsonWriter().begin_array().key("a"), std::logic_error) << "a key in an array";
    EXPECT_THROW(JsonWriter().begin_object().value(1), std::logic_error) << "a value without its key";
    EXPECT_THROW(JsonWriter().begin_object().key("a").key("b"), std::logic_error) << "two keys in a row";
    EXPECT_THROW(JsonWriter().begin_object().key("a").end_object(), std::logic_error) << "a key without its value";
    EXPECT_THROW(JsonWriter().begin_object().end_array(), std::logic_error) << "the wrong end";
    EXPECT_THROW(JsonWriter().end_object(), std::logic_error) << "an end without a begin";
    EXPECT_THROW(JsonWriter().value(1).value(2), std::logic_error) << "two documents";
}

TEST(Json, AHalfWrittenDocumentCannotBeTaken)
{
    EXPECT_THROW((void)JsonWriter().begin_object().str(), std::logic_error) << "an open object";
    EXPECT_THROW((void)JsonWriter().begin_array().value(1).str(), std::logic_error) << "an open array";
    JsonWriter w;
    w.begin_object().key("a").value(1).end_object();
    EXPECT_EQ(w.str(), "{\"a\":1}");
    EXPECT_EQ(JsonWriter().str(), "") << "nothing written is no document, and no half of one";
}

} // namespace
} // namespace swarm

// The strict YAML reader's defences (src/io/yaml_reader.cc): UTF-8 checked at load with the key
// named, values echoed short and printable, --set syntax (no empty value, list indices of digits
// only), and overrides that change only the path they name when the file shares nodes through
// YAML aliases.
#include "handy/io/yaml_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "handy/common/angles.h"
#include "handy/io/input_error.h"
#include "handy/io/scenario.h"
#include "testing/cli.h"

namespace handy::io {
namespace {

using handy::testing::TempDir;
using handy::testing::WriteFile;

const std::string kVehicle = std::string(HANDY_SOURCE_DIR) + "/vehicles/rsm.yaml";

TEST(Utf8ErrorOffset, AcceptsUtf8AndFindsTheFirstBadByte) {
  EXPECT_EQ(Utf8ErrorOffset(""), std::string::npos);
  EXPECT_EQ(Utf8ErrorOffset("plain ascii"), std::string::npos);
  EXPECT_EQ(Utf8ErrorOffset("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x90\x9f"), std::string::npos);
  EXPECT_EQ(Utf8ErrorOffset("caf\xe9"), 3u);           // Latin-1 e acute
  EXPECT_EQ(Utf8ErrorOffset("ab\xc3"), 2u);            // truncated sequence
  EXPECT_EQ(Utf8ErrorOffset("a\xc3(x"), 1u);           // bad continuation byte
  EXPECT_EQ(Utf8ErrorOffset("\xc0\x80"), 0u);          // overlong NUL
  EXPECT_EQ(Utf8ErrorOffset("x\xed\xa0\x80"), 1u);     // a UTF-16 surrogate
  EXPECT_EQ(Utf8ErrorOffset("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(Utf8ErrorOffset("ok\x80"), 2u);            // stray continuation byte
  EXPECT_EQ(Utf8ErrorOffset("\xff"), 0u);
}

TEST(ControlCharOffset, FindsTheFirstControlCharacterButATabOrALineFeed) {
  EXPECT_EQ(ControlCharOffset(""), std::string::npos);
  EXPECT_EQ(ControlCharOffset("a\tb\nc caf\xc3\xa9"), std::string::npos);
  EXPECT_EQ(ControlCharOffset("40   \r\r"), 5u);  // a lone carriage return
  EXPECT_EQ(ControlCharOffset(std::string("x\0y", 3)), 1u);
  EXPECT_EQ(ControlCharOffset("ab\x1f"), 2u);
  EXPECT_EQ(ControlCharOffset("\x7f"), 0u);  // DEL
  EXPECT_EQ(ControlCharOffset("\x1b[31m"), 0u);
  EXPECT_EQ(ControlCharOffset(" \x20~"), std::string::npos);  // space and '~' are printable
}

TEST(QuotedText, PrintableShortAndCut) {
  EXPECT_EQ(QuotedText("T1"), "'T1'");
  EXPECT_EQ(QuotedText("caf\xc3\xa9"), "'caf\xc3\xa9'");  // whole UTF-8 characters kept
  EXPECT_EQ(QuotedText("a\xe9\n\x01"), "'a\\xe9\\n\\x01'");
  const std::string cut = QuotedText(std::string(1000, 'x'), 10);
  EXPECT_EQ(cut, "'xxxxxxxxxx' (first 10 of 1000 bytes)");
}

TEST(DescribeNode, NeverEchoesALongOrBinaryScalarWhole) {
  const std::string garbage(5000, '\x01');
  const std::string d = DescribeNode(YAML::Node(garbage));
  EXPECT_LT(d.size(), 200u) << d;
  EXPECT_NE(d.find("of 5000 bytes"), std::string::npos) << d;
  EXPECT_EQ(DescribeNode(YAML::Node("-1")), "-1");  // short plain values unchanged
}

TEST(LoadYamlFile, NamesTheKeyOfTextThatIsNotUtf8) {
  TempDir dir;
  const std::string f = WriteFile(dir.path() / "a.yaml",
                                  "# comment with \xe9 is harmless\nname: ok\n"
                                  "thrusters:\n  - {name: T1}\n  - {name: \"T\xe9\"}\n");
  try {
    LoadYamlFile(f);
    FAIL() << "a Latin-1 byte in a value was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), f);
    EXPECT_EQ(e.key(), "thrusters[1].name");
    EXPECT_NE(e.message().find("UTF-8"), std::string::npos) << e.what();
  }
  const std::string only_comment = WriteFile(dir.path() / "b.yaml", "# caf\xe9\nname: ok\n");
  EXPECT_EQ(LoadYamlFile(only_comment)["name"].as<std::string>(), "ok");
}

TEST(LoadYamlFile, NamesTheKeyOfAControlCharacterAndTakesCrlfLineEnds) {
  TempDir dir;
  // A lone carriage return inside a value, a NUL byte (yaml-cpp reads it and the next byte as
  // 0xA0), an escape: each refused at its key. Then the same inside a key that is itself a list
  // or a map (`[a, b]: 1`, `? {k: v}`): refused at the key's item, `?` in the path (found by
  // sweep_fuzzer; the walk skipped such keys).
  const std::pair<std::string, std::string> bad[] = {
      {std::string("name: ok\nspeed: 40  \r\r  # c\n"), "speed"},
      {std::string("name: ok\nl: [1, e") + '\0' + "_]\n", "l[1]"},
      {std::string("name: ok\nm: {d: \"a\\eb\"}\n"), "m.d"},
      {std::string("name: ok\ng: [[{\"a\x1d\": 1}]: 2]\n"), "g[0].?[0]"},
      {std::string("name: ok\ng:\n  ? [x, \"y\\e\"]\n  : 3\n"), "g.?[1]"},
      {std::string("name: ok\ng: {[x, \"y\xe7\"]: 3}\n"), "g.?[1]"}};
  for (const auto& [text, key] : bad) {
    const std::string f = WriteFile(dir.path() / "c.yaml", text);
    try {
      LoadYamlFile(f);
      ADD_FAILURE() << "accepted: " << QuotedText(text);
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  }
  // CRLF line ends (a file saved on Windows): yaml-cpp drops the CR of each, in plain, quoted
  // and block values alike.
  const std::string crlf = WriteFile(dir.path() / "d.yaml",
                                     "name: ok\r\nspeed: 40\r\nq: \"a\r\n  b\"\r\n"
                                     "block: |\r\n  l1\r\n  l2\r\nl: [x,\r\n y]\r\n");
  const YAML::Node n = LoadYamlFile(crlf);
  EXPECT_EQ(n["speed"].as<double>(), 40.0);
  EXPECT_EQ(n["q"].as<std::string>(), "a b");
  EXPECT_EQ(n["block"].as<std::string>(), "l1\nl2\n");
  EXPECT_EQ(n["l"][1].as<std::string>(), "y");
}

TEST(LoadYamlFile, AFolderIsNotAFile) {
  TempDir dir;
  try {
    LoadYamlFile(dir.path().string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("folder"), std::string::npos) << e.what();
  }
}

// While a YamlFileCache lives, a file is parsed once: a later load returns the first tree even
// when the file changed since, as a copy that the caller may change without changing the next
// load's; a file that fails to load is not kept (it fails again, and loads once fixed); when
// the last cache goes, loads read the file again.
TEST(YamlFileCache, ParsesAFileOnceAndHandsOutCopies) {
  TempDir dir;
  const std::string f = WriteFile(dir.path() / "a.yaml", "x: 1\nlist: [1, 2]\n");
  const std::string bad = (dir.path() / "b.yaml").string();
  {
    const YamlFileCache cache;
    YAML::Node first = LoadYamlFile(f);
    EXPECT_EQ(first["x"].as<int>(), 1);
    first["x"] = 5;  // the caller's copy
    first["list"].push_back(3);
    WriteFile(dir.path() / "a.yaml", "x: 2\n");
    YAML::Node again = LoadYamlFile(f);
    EXPECT_EQ(again["x"].as<int>(), 1);  // the first parse, not the file now nor the change
    EXPECT_EQ(again["list"].size(), 2u);
    again["x"] = 6;  // a copy of the cache's tree too
    {
      const YamlFileCache nested;  // a second one: the same cache
      EXPECT_EQ(LoadYamlFile(f)["x"].as<int>(), 1);
    }
    EXPECT_EQ(LoadYamlFile(f)["x"].as<int>(), 1);  // still cached: one cache left
    EXPECT_THROW(LoadYamlFile(bad), InputError);   // no file
    WriteFile(bad, "y: 3\n");
    EXPECT_EQ(LoadYamlFile(bad)["y"].as<int>(), 3);
  }
  EXPECT_EQ(LoadYamlFile(f)["x"].as<int>(), 2);  // no cache: the file as it is
}

TEST(ParseOverride, RefusesAnEmptyValueAndTextThatIsNotUtf8) {
  EXPECT_EQ(ParseOverride("a.b=~").value, "~");  // an explicit YAML null is still a value
  EXPECT_THROW(ParseOverride("trajectory.speed="), InputError);
  try {
    ParseOverride("name=caf\xe9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--set");
    EXPECT_NE(e.message().find("UTF-8"), std::string::npos);
  }
}

TEST(ApplyOverride, ListIndicesAreDigitsOnly) {
  YAML::Node root = YAML::Load("l: [1, 2, 3]");
  ApplyOverride(root, ParseOverride("l[2]=9"));
  EXPECT_EQ(root["l"][2].as<int>(), 9);
  for (const char* bad : {"l[1x]=5", "l[-1]=5", "l[ 1]=5", "l[99999999999999999999]=5"}) {
    try {
      ApplyOverride(root, ParseOverride(bad));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "--set") << bad;
      EXPECT_NE(e.message().find("index"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(root["l"][1].as<int>(), 2);  // nothing changed
}

TEST(ApplyOverride, RefusesControlCharactersInTheValueAsParsed) {
  // As LoadYamlFile refuses them in a file: raw, or as a double-quoted escape, at any depth;
  // the message names the key and the item. A tab is text, as in a file.
  const std::pair<const char*, const char*> cases[] = {
      {"description=a\x01b", "description"},       // raw
      {"description=\"a\\x01b\"", "description"},  // the escape \x01 in double quotes
      {"description=\"a\\eb\"", "description"},    // \e, the terminal's escape
      {"description=a\rb", "description"},         // a lone carriage return
      {"t={speed: \"0.2\\x1b\"}", "t.speed"},      // in a map value
      {"t.task=[surge, \"\\x02\"]", "t.task[1]"},  // in a list item
  };
  for (const auto& [text, where] : cases) {
    YAML::Node root = YAML::Load("description: x\nt: {speed: 1, task: [surge]}\n");
    try {
      ApplyOverride(root, ParseOverride(text));
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "--set") << text;
      EXPECT_EQ(e.key(), where) << text;
      EXPECT_NE(e.message().find("control character"), std::string::npos) << e.what();
    }
    EXPECT_EQ(root["description"].as<std::string>(), "x") << text;  // nothing changed
  }
  YAML::Node root = YAML::Load("description: x\n");
  ApplyOverride(root, ParseOverride("description=a\tb"));
  EXPECT_EQ(root["description"].as<std::string>(), "a\tb");
  try {  // a key's control character is named escaped, not echoed raw
    ParseOverride("descr\x01iption=a");
    ADD_FAILURE() << "a key with a control character was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "'descr\\x01iption'");
  }
}

TEST(UnsharedTree, AnOverrideChangesOnlyThePathItNames) {
  // yaml-cpp resolves *x to the anchored node itself: without unsharing, setting b.k sets a.k.
  YAML::Node shared = YAML::Load("a: &x {k: 1}\nb: *x\n");
  ApplyOverride(shared, ParseOverride("b.k=2"));
  EXPECT_EQ(shared["a"]["k"].as<int>(), 2) << "yaml-cpp no longer shares aliased nodes";

  YAML::Node root = UnsharedTree(YAML::Load("a: &x {k: 1, s: '5'}\nb: *x\nc: &y 3\nd: *y\n"), "f");
  ApplyOverride(root, ParseOverride("b.k=2"));
  ApplyOverride(root, ParseOverride("d=4"));
  EXPECT_EQ(root["a"]["k"].as<int>(), 1);
  EXPECT_EQ(root["b"]["k"].as<int>(), 2);
  EXPECT_EQ(root["c"].as<int>(), 3);
  EXPECT_EQ(root["d"].as<int>(), 4);
  EXPECT_EQ(root["b"]["s"].Tag(), "!");  // still a quoted string, not the number 5
}

TEST(UnsharedTree, LoadScenarioSetChangesOnlyTheNamedKey) {
  TempDir dir;
  const std::string f =
      WriteFile(dir.path() / "s.yaml", "name: alias\nvehicle: " + kVehicle +
                                           "\ncontroller: {solution: roll}\n"
                                           "trajectory: {heading_deg: &h 10}\n"
                                           "environment: {current: {direction_deg: *h}}\n");
  const Scenario plain = LoadScenario(f);
  EXPECT_EQ(std::get<SeabedScanParams>(plain.trajectory).heading, Rad(10.0));
  EXPECT_EQ(plain.environment.current.direction_deg, 10.0);
  const Scenario s = LoadScenario(f, {"trajectory.heading_deg=30"});
  EXPECT_EQ(std::get<SeabedScanParams>(s.trajectory).heading, Rad(30.0));
  EXPECT_EQ(s.environment.current.direction_deg, 10.0);  // the alias keeps the anchor's value
}

TEST(UnsharedTree, AnAliasBombIsAnErrorNotAnExplosion) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  try {
    UnsharedTree(YAML::Load(text), "bomb.yaml");
    FAIL() << "10^9 nodes were expanded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "bomb.yaml");
    EXPECT_NE(e.message().find("aliases"), std::string::npos) << e.what();
  }
}

TEST(YamlReader, StringValuesMustBeUtf8) {
  auto source = std::make_shared<YamlSource>();
  source->file = "x.yaml";
  YamlReader r(YAML::Load("name: \"ok\"\ndescription: x\n"), source);
  EXPECT_EQ(r.String("name"), "ok");
  YAML::Node bad(YAML::NodeType::Map);
  bad["name"] = std::string("caf\xe9");
  YamlReader rb(bad, source);
  try {
    rb.String("name");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "name");
    EXPECT_NE(e.message().find("UTF-8"), std::string::npos);
  }
}

}  // namespace
}  // namespace handy::io

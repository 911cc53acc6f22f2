// The console's pieces without a server: the request guard, the body's checks, the program
// rewrite, the CSV tailer, the file resolver and the event log.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "console/csv_tail.h"
#include "console/event_hub.h"
#include "console/file_serving.h"
#include "console/request_gate.h"
#include "console/request_guard.h"
#include "console/scenario_catalog.h"

namespace testbed::console {
namespace {

namespace fs = std::filesystem;

TEST(RequestGuard, TokenAndOriginDecideWhoMayMoveTheRobot) {
  const std::string token = make_token();
  EXPECT_EQ(token.size(), 32u);
  EXPECT_NE(token, make_token());
  const std::string host = "127.0.0.1:8080";
  EXPECT_FALSE(refuse_robot_request({token, "", "", host, ""}, token));
  EXPECT_FALSE(refuse_robot_request({"", token, "", host, ""}, token));  // ?token=
  EXPECT_FALSE(
      refuse_robot_request({token, "", "http://127.0.0.1:8080", host, "same-origin"}, token));
  EXPECT_TRUE(refuse_robot_request({"", "", "", host, ""}, token));
  EXPECT_TRUE(refuse_robot_request({token.substr(0, 31) + "x", "", "", host, ""}, token));
  EXPECT_TRUE(refuse_robot_request({token, "", "http://evil.example", host, ""}, token));
  EXPECT_TRUE(refuse_robot_request({token, "", "null", host, ""}, token));
  EXPECT_TRUE(refuse_robot_request({token, "", "", host, "cross-site"}, token));
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(is_loopback_host("localhost"));
  EXPECT_FALSE(is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("192.168.1.10"));
  EXPECT_TRUE(loopback_host_header("127.0.0.1:8080"));
  EXPECT_TRUE(loopback_host_header("localhost:41000"));
  EXPECT_TRUE(loopback_host_header("[::1]:8080"));
  EXPECT_FALSE(loopback_host_header("evil.example:8080"));  // a rebound name
  EXPECT_FALSE(loopback_host_header("127.0.0.1.evil.example"));
  EXPECT_FALSE(loopback_host_header(""));
}

// Issue 27, item 10: the page opened as http://localhost:PORT (or [::1]) is this console's page
// though the request's Host says 127.0.0.1, and the other way round; another port, another
// scheme, a name that only begins like localhost or a rebound Host are still other origins.
TEST(RequestGuard, TheConsolesLoopbackNamesWithItsPortAreItsOrigin) {
  const std::string token = make_token();
  const auto allowed = [&](const std::string& origin, const std::string& host) {
    return !refuse_robot_request({token, "", origin, host, "same-origin"}, token);
  };
  EXPECT_TRUE(allowed("http://localhost:8080", "127.0.0.1:8080"));
  EXPECT_TRUE(allowed("http://localhost:8080", "localhost:8080"));
  EXPECT_TRUE(allowed("http://127.0.0.1:8080", "localhost:8080"));
  EXPECT_TRUE(allowed("http://[::1]:8080", "127.0.0.1:8080"));
  EXPECT_TRUE(allowed("http://localhost:8080", "[::1]:8080"));
  EXPECT_TRUE(allowed("http://robot-pc:8080", "robot-pc:8080"));  // --allow-remote: exact
  EXPECT_FALSE(allowed("http://localhost:8081", "127.0.0.1:8080"));
  EXPECT_FALSE(allowed("http://localhost", "127.0.0.1:8080"));
  EXPECT_FALSE(allowed("https://localhost:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(allowed("http://localhost.evil.example:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(allowed("http://127.0.0.2:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(allowed("http://localhost:8080", "evil.example:8080"));  // a rebound name
  EXPECT_FALSE(allowed("http://localhost:8080", "robot-pc:8080"));
  EXPECT_FALSE(allowed("http://[::1]:8080", "127.0.0.1:80800"));
}

// What the gate waits for before a worker takes a connection (request_gate.h): the whole
// request, so no worker ever waits on a slow client.
TEST(RequestGate, AWorkerGetsAConnectionOnlyOnceItsWholeRequestIsHere) {
  constexpr std::size_t kMaxBody = 65536;
  const std::string get = "GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n\r\n";
  EXPECT_EQ(request_head_end(get), get.size());
  EXPECT_EQ(request_head_end(get.substr(0, get.size() - 2)), std::string::npos);
  EXPECT_EQ(plan_request(get, get.size(), kMaxBody).bytes, get.size());
  // The body of a Content-Length is waited for too (any spelling of the name).
  const std::string post = "POST /api/run HTTP/1.1\r\ncontent-LENGTH:  27\r\n\r\n";
  const RequestPlan plan = plan_request(post, post.size(), kMaxBody);
  EXPECT_EQ(plan.bytes, post.size() + 27);
  EXPECT_EQ(plan.refusal, "");
  EXPECT_EQ(plan.expect_begin, std::string::npos);
  EXPECT_FALSE(plan.add_zero_length);
  // A POST without a length has an empty body: said in the head (httplib would read to EOF).
  const std::string bare = "POST /api/stop HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n\r\n";
  EXPECT_TRUE(plan_request(bare, bare.size(), kMaxBody).add_zero_length);
  EXPECT_EQ(plan_request(bare, bare.size(), kMaxBody).bytes, bare.size());
  // Refused at the gate: a body over the limit, a chunked one, a malformed length.
  const auto refusal = [&](const std::string& header) {
    const std::string head = "POST /api/run HTTP/1.1\r\n" + header + "\r\n\r\n";
    return plan_request(head, head.size(), kMaxBody).refusal;
  };
  EXPECT_EQ(refusal("Content-Length: 65537"), "413 Payload Too Large");
  EXPECT_EQ(refusal("Content-Length: 65536"), "");
  EXPECT_EQ(refusal("Transfer-Encoding: chunked"), "411 Length Required");
  EXPECT_EQ(refusal("Content-Length: 1e3"), "400 Bad Request");
  // Where httplib and the gate would disagree on the request's end (httplib reads the first of
  // two lengths and no length with a space before its colon): refused, or 16 such requests
  // would each hold a worker waiting on a body the gate never gathered.
  EXPECT_EQ(refusal("Content-Length: 65536\r\nContent-Length: 0"), "400 Bad Request");
  EXPECT_EQ(refusal("Content-Length: 5\r\nContent-Length: 5"), "400 Bad Request");
  EXPECT_EQ(refusal("Content-Length : 5"), "400 Bad Request");
  // "Expect: 100-continue": the gate answers it; its line is what it takes out of the head.
  const std::string expect =
      "POST / HTTP/1.1\r\nContent-Length: 100\r\nExpect: 100-continue\r\n\r\n";
  const RequestPlan go_on = plan_request(expect, expect.size(), kMaxBody);
  EXPECT_EQ(go_on.bytes, expect.size() + 100);
  ASSERT_NE(go_on.expect_begin, std::string::npos);
  EXPECT_EQ(expect.substr(go_on.expect_begin, go_on.expect_end - go_on.expect_begin),
            "Expect: 100-continue\r\n");
}

TEST(ProgramOverride, RepeatsAndSensorOrderRewriteTheProgram) {
  const YAML::Node program = YAML::Load(
      "- for_each_sensor:\n"
      "    - repeat: {times: 10, steps: [approach, {press: {until: capture}}, release]}\n");
  const std::string o = program_override(program, 2, std::vector<std::string>{"ome_phone", "jig"});
  ASSERT_EQ(o.rfind("task.fingerprint.program=", 0), 0u);
  const YAML::Node back = YAML::Load(o.substr(o.find('=') + 1));
  const YAML::Node each = back[0]["for_each_sensor"];
  EXPECT_EQ(each["sensors"][0].as<std::string>(), "ome_phone");
  EXPECT_EQ(each["sensors"][1].as<std::string>(), "jig");
  EXPECT_EQ(each["steps"][0]["repeat"]["times"].as<int>(), 2);
  EXPECT_EQ(each["steps"][0]["repeat"]["steps"][1]["press"]["until"].as<std::string>(), "capture");
  // 2 sensors x 2 repeats x 1 press until capture; the file's own program on the 4-sensor
  // bench: 4 x 10.
  EXPECT_EQ(captures_planned(back, 4), 4);
  EXPECT_EQ(captures_planned(program, 4), 40);
  // The original is untouched (the catalog keeps it for the next run).
  EXPECT_EQ(program[0]["for_each_sensor"][0]["repeat"]["times"].as<int>(), 10);
}

TEST(CsvTail, RowsComeWholeAsTheFileGrows) {
  const fs::path file = fs::temp_directory_path() / ("csv_tail_" + std::to_string(getpid()));
  { std::ofstream(file) << "t_s,force_N\n0.5,1.25\n1.0,2"; }
  CsvTail tail(file);
  auto rows = tail.read_rows();
  ASSERT_EQ(rows.size(), 1u);  // the second row has no newline yet
  EXPECT_EQ(tail.column("force_N"), 1);
  EXPECT_DOUBLE_EQ(csv_number(rows[0][1]), 1.25);
  { std::ofstream(file, std::ios::app) << ".5\n1.5,nan\n"; }
  rows = tail.read_rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(csv_number(rows[0][1]), 2.5);
  EXPECT_TRUE(std::isnan(csv_number(rows[1][1])));
  EXPECT_TRUE(tail.read_rows().empty());
  fs::remove(file);
  // A line longer than the bound is skipped, the next one read.
  CsvTail fed("/nonexistent");
  fed.feed("a,b\n");
  auto after = fed.feed(std::string(CsvTail::kMaxLineBytes + 10, 'x') + "\n1,2\n");
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0][1], "2");
}

TEST(FileServing, PathsStayInsideTheirRoot) {
  const fs::path root = fs::temp_directory_path() / ("serve_root_" + std::to_string(getpid()));
  fs::create_directories(root / "run");
  std::ofstream(root / "run" / "report.html") << "<html>";
  std::ofstream(root.parent_path() / ("outside_" + std::to_string(getpid()))) << "secret";
  fs::create_symlink(root.parent_path() / ("outside_" + std::to_string(getpid())),
                     root / "run" / "link");
  EXPECT_TRUE(resolve_inside(root, "run/report.html"));
  EXPECT_FALSE(resolve_inside(root, "run/../../outside_" + std::to_string(getpid())));
  EXPECT_FALSE(resolve_inside(root, "/etc/passwd"));
  EXPECT_FALSE(resolve_inside(root, "run/link"));  // a symlink out of the root
  EXPECT_FALSE(resolve_inside(root, "run"));       // a folder is not a file
  EXPECT_EQ(content_type("a/b.png"), "image/png");
  fs::remove_all(root);
  fs::remove(root.parent_path() / ("outside_" + std::to_string(getpid())));
}

TEST(EventHub, ListenersGetWhatIsNewAndLearnWhenTheyFellBehind) {
  EventHub hub(3);
  const auto seq0 = hub.last_seq();
  for (int i = 0; i < 5; ++i) hub.publish("samples", std::to_string(i));
  bool lost = false;
  auto events = hub.wait_after(seq0, std::chrono::milliseconds(0), 10, &lost);
  EXPECT_TRUE(lost);  // 5 published, 3 kept
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].data, "2");
  events = hub.wait_after(hub.last_seq(), std::chrono::milliseconds(10), 10, &lost);
  EXPECT_FALSE(lost);
  EXPECT_TRUE(events.empty());
  EXPECT_EQ(sse_message({7, "state", "{\"a\":1}"}), "id: 7\nevent: state\ndata: {\"a\":1}\n\n");
}

}  // namespace
}  // namespace testbed::console

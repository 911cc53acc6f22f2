// Robot Web Services 1.0: digest authentication against RFC 2617's worked example (section
// 3.5), the Authorization headers cpp-httplib writes (unquoted qop, nc and algorithm), the
// requests of the calls as ABB documents them, and reply bodies in RWS 1.0's JSON shape.
#include <gtest/gtest.h>

#include "protocols/rws/digest.h"
#include "protocols/rws/rws_codec.h"

namespace testbed::protocols::rws {
namespace {

// RFC 2617, 3.5: GET /dir/index.html as Mufasa, password "Circle Of Life".
constexpr char kRfcHeader[] =
    "Digest username=\"Mufasa\", realm=\"testrealm@host.com\", "
    "nonce=\"dcd98b7102dd2f0e8b11d0f600bfb0c093\", uri=\"/dir/index.html\", qop=auth, "
    "nc=00000001, cnonce=\"0a4f113b\", response=\"6629fae49393a05397450978507c4ef1\", "
    "opaque=\"5ccc069c403ebaf9f0171e9517f40e41\"";

TEST(Digest, Md5OfTheEmptyStringAndOfAbc) {
  EXPECT_EQ(md5_hex(""), "d41d8cd98f00b204e9800998ecf8427e");
  EXPECT_EQ(md5_hex("abc"), "900150983cd24fb0d6963f7d28e17f72");
}

TEST(Digest, TheRfc2617WorkedExample) {
  EXPECT_EQ(
      digest_response("Mufasa", "testrealm@host.com", "Circle Of Life", "GET", "/dir/index.html",
                      "dcd98b7102dd2f0e8b11d0f600bfb0c093", "00000001", "0a4f113b", "auth"),
      "6629fae49393a05397450978507c4ef1");
  const auto c = parse_authorization(kRfcHeader);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->username, "Mufasa");
  EXPECT_EQ(c->qop, "auth");
  EXPECT_EQ(c->nc, "00000001");
  EXPECT_EQ(c->opaque, "5ccc069c403ebaf9f0171e9517f40e41");
  const auto nonce_known = [](const std::string& n) {
    return n == "dcd98b7102dd2f0e8b11d0f600bfb0c093";
  };
  const auto password = [](const std::string& user) -> std::optional<std::string> {
    if (user == "Mufasa") return "Circle Of Life";
    return std::nullopt;
  };
  EXPECT_EQ(verify_digest(kRfcHeader, "GET", "/dir/index.html", "testrealm@host.com", nonce_known,
                          password),
            DigestVerdict::ok);
  // The same header against a wrong password, another request, another realm, a nonce the
  // server never issued.
  const auto wrong = [](const std::string&) -> std::optional<std::string> { return "Circle"; };
  EXPECT_EQ(
      verify_digest(kRfcHeader, "GET", "/dir/index.html", "testrealm@host.com", nonce_known, wrong),
      DigestVerdict::bad_credentials);
  EXPECT_EQ(verify_digest(kRfcHeader, "POST", "/dir/index.html", "testrealm@host.com", nonce_known,
                          password),
            DigestVerdict::bad_credentials);
  EXPECT_EQ(verify_digest(kRfcHeader, "GET", "/dir/other.html", "testrealm@host.com", nonce_known,
                          password),
            DigestVerdict::wrong_uri);
  EXPECT_EQ(verify_digest(kRfcHeader, "GET", "/dir/index.html", kRealm, nonce_known, password),
            DigestVerdict::wrong_realm);
  EXPECT_EQ(verify_digest(
                kRfcHeader, "GET", "/dir/index.html", "testrealm@host.com",
                [](const std::string&) { return false; }, password),
            DigestVerdict::unknown_nonce);
}

TEST(Digest, HeadersRoundTripAndMalformedOnesAreRefused) {
  const auto c = parse_authorization(kRfcHeader);
  ASSERT_TRUE(c);
  const auto again = parse_authorization(authorization_header(*c));
  ASSERT_TRUE(again);
  EXPECT_EQ(again->response, c->response);
  EXPECT_EQ(again->uri, c->uri);
  const DigestChallenge challenge{kRealm, "abc123", "op", "auth", "MD5"};
  const std::string h = www_authenticate_header(challenge);
  EXPECT_EQ(h,
            "Digest realm=\"validusers@robapi.abb\", qop=\"auth\", nonce=\"abc123\", "
            "opaque=\"op\", algorithm=MD5");
  const auto back = parse_www_authenticate(h);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->nonce, "abc123");
  // Escaped quotes inside a quoted string.
  const auto q =
      parse_authorization(R"(Digest username="a\"b", realm="r", nonce="n", uri="/", response="x")");
  ASSERT_TRUE(q);
  EXPECT_EQ(q->username, "a\"b");
  for (const char* bad : {
           "",
           "Basic dXNlcjpwYXNz",
           "Digest",
           "Digest username=\"Mufasa\"",
           "Digest username=\"a, realm=\"r\", nonce=\"n\", uri=\"/\", response=\"x\"",
           "Digest username=\"a\", username=\"b\", realm=\"r\", nonce=\"n\", uri=\"/\", "
           "response=\"x\"",
           "Digest username=\"a\", realm=\"r\", nonce=\"n\", uri=\"/\", response=\"x\", qop=auth",
           "Digest =x",
           "Digest username=, realm=r",
       }) {
    EXPECT_FALSE(parse_authorization(bad)) << bad;
  }
  EXPECT_FALSE(parse_authorization(std::string("Digest username=\"") + std::string(3000, 'a') +
                                   "\", realm=\"r\", nonce=\"n\", uri=\"/\", response=\"x\""));
}

TEST(RwsRequests, TheCallsAsAbbDocumentsThem) {
  Request r = set_motors(true);
  EXPECT_EQ(r.method, "POST");
  EXPECT_EQ(r.target, "/rw/panel/ctrlstate?action=setctrlstate");
  EXPECT_EQ(r.body, "ctrl-state=motoron");
  r = start_rapid();
  EXPECT_EQ(r.target, "/rw/rapid/execution?action=start");
  EXPECT_EQ(r.body,
            "regain=continue&execmode=continue&cycle=forever&condition=none&stopatbp=disabled&"
            "alltaskbytsp=false");
  EXPECT_EQ(stop_rapid().target, "/rw/rapid/execution?action=stop");
  EXPECT_EQ(reset_program_pointer().target, "/rw/rapid/execution?action=resetpp");
  r = set_rapid_variable("T_ROB1", "TestbedEGM", "egm_sample_ms", "4");
  EXPECT_EQ(r.target, "/rw/rapid/symbol/data/RAPID/T_ROB1/TestbedEGM/egm_sample_ms?action=set");
  EXPECT_EQ(r.body, "value=4");
  EXPECT_EQ(get_rapid_variable("T_ROB1", "TestbedEGM", "egm_sample_ms").target,
            "/rw/rapid/symbol/data/RAPID/T_ROB1/TestbedEGM/egm_sample_ms?json=1");
  EXPECT_EQ(get_controller_state().target, "/rw/panel/ctrlstate?json=1");
  EXPECT_EQ(get_execution_state().target, "/rw/rapid/execution?json=1");
  EXPECT_EQ(get_controller_state().method, "GET");
}

TEST(RwsReplies, ParsesRws10JsonReplies) {
  EXPECT_EQ(parse_controller_state(
                R"({"_links":{"base":{"href":"http://localhost/rw/panel/"}},"_embedded":{"_state":)"
                R"([{"_type":"pnl-ctrlstate","_title":"ctrlstate","ctrlstate":"motoron"}]}})"),
            ControllerState::motoron);
  EXPECT_EQ(parse_execution_state(
                R"({"_embedded":{"_state":[{"_type":"rap-execution","_title":"execution",)"
                R"("ctrlexecstate":"stopped","cycle":"forever"}]}})"),
            ExecutionState::stopped);
  EXPECT_EQ(parse_operation_mode(R"({"_embedded":{"_state":[{"opmode":"MANR"}]}})"),
            OperationMode::manual_reduced);
  // RWS 2.0's shape.
  EXPECT_EQ(parse_controller_state(R"({"state":[{"ctrlstate":"guardstop"}]})"),
            ControllerState::guardstop);
  EXPECT_EQ(parse_rapid_variable(rapid_variable_reply("T_ROB1", "TestbedEGM", "x", "[1,2,3]")),
            "[1,2,3]");
  // What the virtual controller writes, the client reads.
  for (ControllerState s : {ControllerState::motoroff, ControllerState::emergencystop}) {
    EXPECT_EQ(parse_controller_state(controller_state_reply(s)), s);
  }
  EXPECT_EQ(parse_execution_state(execution_state_reply(ExecutionState::running)),
            ExecutionState::running);
  EXPECT_EQ(parse_error_message(error_reply(-1073445865, "Operation not allowed")),
            "Operation not allowed");
  EXPECT_EQ(parse_error_message("<html>no</html>"), "");
}

// Every state as an RWS 1.0 controller sends it, the bodies written out by hand from ABB's
// Robot Web Services reference (GET /rw/panel/ctrlstate, /rw/panel/opmode, /rw/rapid/execution
// with ?json=1), not from controller_state_reply.
TEST(RwsReplies, EveryStateAsTheReferenceWritesIt) {
  const auto ctrlstate_body = [](const std::string& word) {
    return R"({"_links":{"base":{"href":"http://127.0.0.1/rw/panel/"}},"_embedded":{"_state":[)"
           R"({"_type":"pnl-ctrlstate","_title":"ctrlstate","ctrlstate":")" +
           word + R"("}]}})";
  };
  const std::pair<const char*, ControllerState> ctrl[] = {
      {"init", ControllerState::init},
      {"motoron", ControllerState::motoron},
      {"motoroff", ControllerState::motoroff},
      {"guardstop", ControllerState::guardstop},
      {"emergencystop", ControllerState::emergencystop},
      {"emergencystopreset", ControllerState::emergencystopreset},
      {"sysfail", ControllerState::sysfail}};
  for (const auto& [word, state] : ctrl) {
    EXPECT_EQ(parse_controller_state(ctrlstate_body(word)), state) << word;
    EXPECT_STREQ(to_string(state), word);
    // What the virtual controller writes carries the same word in the same place.
    const std::string field = std::string("\"ctrlstate\":\"") + word + "\"";
    EXPECT_NE(controller_state_reply(state).find(field), std::string::npos) << word;
  }
  const std::pair<const char*, OperationMode> opmodes[] = {
      {"INIT", OperationMode::init},
      {"AUTO_CH", OperationMode::auto_change_request},
      {"MANR", OperationMode::manual_reduced},
      {"MANF", OperationMode::manual_full},
      {"AUTO", OperationMode::automatic}};
  for (const auto& [word, mode] : opmodes) {
    const std::string body =
        R"({"_links":{"base":{"href":"http://127.0.0.1/rw/panel/"}},"_embedded":{"_state":[)"
        R"({"_type":"pnl-opmode","_title":"opmode","opmode":")" +
        std::string(word) + R"("}]}})";
    EXPECT_EQ(parse_operation_mode(body), mode) << word;
  }
  for (const auto& [word, state] : {std::pair{"running", ExecutionState::running},
                                    std::pair{"stopped", ExecutionState::stopped}}) {
    const std::string body =
        R"({"_links":{"base":{"href":"http://127.0.0.1/rw/rapid/"}},"_embedded":{"_state":[)"
        R"({"_type":"rap-execution","_title":"execution","ctrlexecstate":")" +
        std::string(word) + R"(","cycle":"forever"}]}})";
    EXPECT_EQ(parse_execution_state(body), state) << word;
  }
}

TEST(RwsReplies, RefusesMalformedAndUnboundedReplies) {
  const auto refused = [](const std::string& body, const std::string& words) {
    try {
      parse_controller_state(body);
      ADD_FAILURE() << "accepted: " << body.substr(0, 80);
    } catch (const RwsError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("<html><body>XHTML</body></html>", "not JSON");
  refused("{}", "no state");
  refused(R"({"_embedded":{"_state":[]}})", "no state");
  refused(R"({"_embedded":{"_state":[{"ctrlstate":7}]}})", "no 'ctrlstate'");
  refused(R"({"_embedded":{"_state":[{"ctrlstate":"flying"}]}})", "unknown state 'flying'");
  refused(std::string(70000, ' '), "more than the");
  refused(std::string(100, '[') + std::string(100, ']'), "deeper than");
}

TEST(RwsForms, EncodeDecodeAndRefuse) {
  EXPECT_EQ(form_encode({{"value", "[1, 2]"}, {"a b", "c&d"}}), "value=%5B1%2C+2%5D&a+b=c%26d");
  const Form f = parse_form("value=%5B1%2C+2%5D&a+b=c%26d&empty=");
  EXPECT_EQ(form_value(f, "value"), "[1, 2]");
  EXPECT_EQ(form_value(f, "a b"), "c&d");
  EXPECT_EQ(form_value(f, "empty"), "");
  EXPECT_FALSE(form_value(f, "none"));
  EXPECT_THROW(parse_form("a=1&a=2"), RwsError);
  EXPECT_THROW(parse_form("a=%zz"), RwsError);
  EXPECT_THROW(parse_form("a=%4"), RwsError);
  EXPECT_THROW(parse_form("=1"), RwsError);
  EXPECT_THROW(parse_form(std::string(5000, 'a')), RwsError);
  EXPECT_EQ(split_target("/rw/panel/ctrlstate?json=1").second, "json=1");
}

}  // namespace
}  // namespace testbed::protocols::rws

#pragma once
// HTTP Digest authentication (RFC 2617: MD5, qop=auth), the scheme ABB's Robot Web Services 1.0
// use (realm "validusers@robapi.abb", default user "Default User" / "robotics"). The client side
// is cpp-httplib's (set_digest_auth); this is what the other end needs: the challenge a server
// sends, the Authorization header it gets back, and the check of the response in it. Header
// parsing is bounded (kMaxHeaderBytes, a fixed set of parameters) for headers off the network.
#include <optional>
#include <string>
#include <string_view>

namespace testbed::protocols::rws {

constexpr std::size_t kMaxHeaderBytes = 2048;

// WWW-Authenticate: Digest realm="...", qop="auth", nonce="...", opaque="...", algorithm=MD5
struct DigestChallenge {
  std::string realm;
  std::string nonce;
  std::string opaque;
  std::string qop = "auth";
  std::string algorithm = "MD5";
};
std::string www_authenticate_header(const DigestChallenge& c);
// A challenge a client got (what a client parses); nullopt when it is not a Digest challenge.
std::optional<DigestChallenge> parse_www_authenticate(std::string_view header);

// Authorization: Digest username="...", realm=..., nonce=..., uri=..., qop=auth, nc=..., ...
struct DigestCredentials {
  std::string username, realm, nonce, uri, response, qop, nc, cnonce, opaque, algorithm;
};
// nullopt when the header is not a well-formed Digest header (unknown scheme, unbalanced quotes,
// too long, a parameter given twice, the required ones missing).
std::optional<DigestCredentials> parse_authorization(std::string_view header);
std::string authorization_header(const DigestCredentials& c);

// Lower-case hex MD5 of the bytes (OpenSSL EVP).
std::string md5_hex(std::string_view data);

// The request-digest of RFC 2617 section 3.2.2.1: with qop (auth),
// MD5(MD5(user:realm:password):nonce:nc:cnonce:qop:MD5(method:uri)); without qop (RFC 2069),
// MD5(MD5(user:realm:password):nonce:MD5(method:uri)).
std::string digest_response(std::string_view username, std::string_view realm,
                            std::string_view password, std::string_view method,
                            std::string_view uri, std::string_view nonce, std::string_view nc,
                            std::string_view cnonce, std::string_view qop);

enum class DigestVerdict {
  ok,
  malformed,       // no usable Digest header
  wrong_realm,     // for another realm
  unknown_nonce,   // a nonce this server never issued (or one it retired)
  wrong_uri,       // the digest was made for another request target
  bad_credentials  // user unknown or the response does not match the password
};
const char* to_string(DigestVerdict v);

// The server's check of one request: `header` its Authorization header, `method` and `target`
// the request line's; `nonce_known` says whether the server issued the nonce; `password_of`
// gives the password of a user (nullopt: no such user).
template <class NonceKnown, class PasswordOf>
DigestVerdict verify_digest(std::string_view header, std::string_view method,
                            std::string_view target, std::string_view realm,
                            NonceKnown&& nonce_known, PasswordOf&& password_of);

// --- implementation of the template
DigestVerdict verify_digest_with(const DigestCredentials& c, std::string_view method,
                                 std::string_view target, std::string_view realm, bool nonce_known,
                                 const std::optional<std::string>& password);

template <class NonceKnown, class PasswordOf>
DigestVerdict verify_digest(std::string_view header, std::string_view method,
                            std::string_view target, std::string_view realm,
                            NonceKnown&& nonce_known, PasswordOf&& password_of) {
  const std::optional<DigestCredentials> c = parse_authorization(header);
  if (!c) return DigestVerdict::malformed;
  return verify_digest_with(*c, method, target, realm, nonce_known(c->nonce),
                            password_of(c->username));
}

}  // namespace testbed::protocols::rws

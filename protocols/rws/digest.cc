#include "protocols/rws/digest.h"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <cctype>
#include <map>
#include <memory>

namespace testbed::protocols::rws {

namespace {

constexpr std::size_t kMaxParameters = 16;

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

bool is_token_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u <= 32 || u >= 127) return false;
  return std::string_view("()<>@,;:\\\"/[]?={}").find(c) == std::string_view::npos;
}

// `Digest a=b, c="d"`: the parameters by lower-case name; nullopt when malformed.
std::optional<std::map<std::string, std::string>> parse_digest_parameters(std::string_view h) {
  if (h.size() > kMaxHeaderBytes) return std::nullopt;
  std::size_t i = 0;
  while (i < h.size() && is_space(h[i])) ++i;
  constexpr std::string_view scheme = "Digest";
  if (h.size() < i + scheme.size() + 1 || !iequals(h.substr(i, scheme.size()), scheme) ||
      !is_space(h[i + scheme.size()])) {
    return std::nullopt;
  }
  i += scheme.size();
  std::map<std::string, std::string> params;
  for (;;) {
    while (i < h.size() && (is_space(h[i]) || h[i] == ',')) ++i;
    if (i >= h.size()) break;
    std::string name;
    while (i < h.size() && is_token_char(h[i])) {
      name.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(h[i]))));
      ++i;
    }
    while (i < h.size() && is_space(h[i])) ++i;
    if (name.empty() || i >= h.size() || h[i] != '=') return std::nullopt;
    ++i;
    while (i < h.size() && is_space(h[i])) ++i;
    std::string value;
    if (i < h.size() && h[i] == '"') {
      ++i;
      bool closed = false;
      while (i < h.size()) {
        const char c = h[i++];
        if (c == '"') {
          closed = true;
          break;
        }
        if (c == '\\') {
          if (i >= h.size()) return std::nullopt;
          value.push_back(h[i++]);
        } else {
          value.push_back(c);
        }
      }
      if (!closed) return std::nullopt;
    } else {
      while (i < h.size() && is_token_char(h[i])) value.push_back(h[i++]);
      if (value.empty()) return std::nullopt;
    }
    while (i < h.size() && is_space(h[i])) ++i;
    if (i < h.size() && h[i] != ',') return std::nullopt;
    if (params.size() >= kMaxParameters || params.count(name)) return std::nullopt;
    params.emplace(std::move(name), std::move(value));
  }
  return params;
}

std::string get(const std::map<std::string, std::string>& p, const char* name) {
  const auto it = p.find(name);
  return it == p.end() ? std::string() : it->second;
}

// A quoted-string (RFC 2616 2.2) with '"' and '\' escaped.
std::string quoted_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

}  // namespace

std::string www_authenticate_header(const DigestChallenge& c) {
  std::string h = fmt::format("Digest realm={}, qop={}, nonce={}", quoted_string(c.realm),
                              quoted_string(c.qop), quoted_string(c.nonce));
  if (!c.opaque.empty()) h += ", opaque=" + quoted_string(c.opaque);
  if (!c.algorithm.empty()) h += ", algorithm=" + c.algorithm;
  return h;
}

std::optional<DigestChallenge> parse_www_authenticate(std::string_view header) {
  const auto p = parse_digest_parameters(header);
  if (!p || !p->count("realm") || !p->count("nonce")) return std::nullopt;
  DigestChallenge c;
  c.realm = get(*p, "realm");
  c.nonce = get(*p, "nonce");
  c.opaque = get(*p, "opaque");
  c.qop = get(*p, "qop");
  c.algorithm = get(*p, "algorithm");
  return c;
}

std::optional<DigestCredentials> parse_authorization(std::string_view header) {
  const auto p = parse_digest_parameters(header);
  if (!p) return std::nullopt;
  for (const char* required : {"username", "realm", "nonce", "uri", "response"}) {
    if (!p->count(required)) return std::nullopt;
  }
  DigestCredentials c;
  c.username = get(*p, "username");
  c.realm = get(*p, "realm");
  c.nonce = get(*p, "nonce");
  c.uri = get(*p, "uri");
  c.response = get(*p, "response");
  c.qop = get(*p, "qop");
  c.nc = get(*p, "nc");
  c.cnonce = get(*p, "cnonce");
  c.opaque = get(*p, "opaque");
  c.algorithm = get(*p, "algorithm");
  // With qop, nc and cnonce are required (RFC 2617 3.2.2).
  if (!c.qop.empty() && (c.nc.empty() || c.cnonce.empty())) return std::nullopt;
  return c;
}

std::string authorization_header(const DigestCredentials& c) {
  std::string h =
      fmt::format("Digest username={}, realm={}, nonce={}, uri={}", quoted_string(c.username),
                  quoted_string(c.realm), quoted_string(c.nonce), quoted_string(c.uri));
  if (!c.algorithm.empty()) h += ", algorithm=" + c.algorithm;
  if (!c.qop.empty())
    h += fmt::format(", qop={}, nc={}, cnonce={}", c.qop, c.nc, quoted_string(c.cnonce));
  h += ", response=" + quoted_string(c.response);
  if (!c.opaque.empty()) h += ", opaque=" + quoted_string(c.opaque);
  return h;
}

std::string md5_hex(std::string_view data) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_md5(), nullptr) != 1 ||
      EVP_DigestUpdate(ctx.get(), data.data(), data.size()) != 1 ||
      EVP_DigestFinal_ex(ctx.get(), digest, &length) != 1) {
    throw std::runtime_error("MD5 (OpenSSL EVP) failed");
  }
  std::string hex;
  hex.reserve(2 * length);
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

std::string digest_response(std::string_view username, std::string_view realm,
                            std::string_view password, std::string_view method,
                            std::string_view uri, std::string_view nonce, std::string_view nc,
                            std::string_view cnonce, std::string_view qop) {
  const std::string ha1 = md5_hex(fmt::format("{}:{}:{}", username, realm, password));
  const std::string ha2 = md5_hex(fmt::format("{}:{}", method, uri));
  if (qop.empty()) return md5_hex(fmt::format("{}:{}:{}", ha1, nonce, ha2));
  return md5_hex(fmt::format("{}:{}:{}:{}:{}:{}", ha1, nonce, nc, cnonce, qop, ha2));
}

const char* to_string(DigestVerdict v) {
  switch (v) {
    case DigestVerdict::ok:
      return "ok";
    case DigestVerdict::malformed:
      return "no usable Digest Authorization header";
    case DigestVerdict::wrong_realm:
      return "credentials for another realm";
    case DigestVerdict::unknown_nonce:
      return "a nonce this server did not issue (or a stale one)";
    case DigestVerdict::wrong_uri:
      return "the digest was made for another request";
    case DigestVerdict::bad_credentials:
      return "wrong user name or password";
  }
  return "?";
}

DigestVerdict verify_digest_with(const DigestCredentials& c, std::string_view method,
                                 std::string_view target, std::string_view realm, bool nonce_known,
                                 const std::optional<std::string>& password) {
  if (c.realm != realm) return DigestVerdict::wrong_realm;
  if (!nonce_known) return DigestVerdict::unknown_nonce;
  if (c.uri != target) return DigestVerdict::wrong_uri;
  if (!c.algorithm.empty() && !iequals(c.algorithm, "MD5")) return DigestVerdict::malformed;
  if (!c.qop.empty() && c.qop != "auth") return DigestVerdict::malformed;
  if (!password) return DigestVerdict::bad_credentials;
  const std::string expected =
      digest_response(c.username, realm, *password, method, c.uri, c.nonce, c.nc, c.cnonce, c.qop);
  // Compared in full whatever the first difference (no early exit on the first wrong byte).
  unsigned char diff = expected.size() == c.response.size() ? 0 : 1;
  for (std::size_t i = 0; i < expected.size() && i < c.response.size(); ++i) {
    diff |= static_cast<unsigned char>(expected[i] ^
                                       std::tolower(static_cast<unsigned char>(c.response[i])));
  }
  return diff == 0 ? DigestVerdict::ok : DigestVerdict::bad_credentials;
}

}  // namespace testbed::protocols::rws

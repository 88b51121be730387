#include "node/chain_files/key_file.hpp"

#include "common/whole_file.hpp"

#include "common/line_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace swarm::chain_files {
namespace {

// A PKCS#8 Ed25519 PEM is 119 bytes; anything much larger is the wrong file.
constexpr std::size_t max_key_file_size = 64 * 1024;

[[noreturn]] void fail(const std::string& path, const std::string& reason) { throw KeyFileError(path + ": " + reason); }

std::string errno_text(int err) { return std::generic_category().message(err); }

} // namespace

void write_key_file(const std::string& path, const chain::KeyPair& key)
{
    const auto pem = key.to_pem();
    if (!pem)
        fail(path, "cannot encode the key: " + std::string(chain::to_string(pem.error())));
    // Mode 0600 from its creation on: the private key is never readable by others.
    try {
        write_whole_file(path, *pem, "key", S_IRUSR | S_IWUSR);
    } catch (const FileError& e) {
        throw KeyFileError(e.what());
    }
}

chain::KeyPair read_key_file(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        fail(path, "cannot open: is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, "cannot open: " + errno_text(errno));
    std::string text(max_key_file_size + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad())
        fail(path, "cannot read");
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_key_file_size)
        fail(path, "not a key file: larger than " + std::to_string(max_key_file_size) + " bytes");
    auto key = chain::KeyPair::from_pem(text);
    if (!key) {
        switch (key.error()) {
        case chain::KeyError::invalid_pem:
            fail(path, "not an unencrypted PKCS#8 PEM private key (\"-----BEGIN PRIVATE KEY-----\")");
        case chain::KeyError::not_ed25519: fail(path, "the private key is not an Ed25519 key");
        case chain::KeyError::openssl_failure: fail(path, "OpenSSL could not load the key");
        }
        fail(path, "cannot load the key");
    }
    return std::move(key).value();
}

} // namespace swarm::chain_files

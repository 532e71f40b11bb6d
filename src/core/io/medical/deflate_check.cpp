#include "core/io/medical/deflate_check.h"

#include <zlib.h>

#include <fstream>
#include <vector>

namespace voxscope::core::medical {

namespace {

constexpr std::size_t kChunkBytes = 256 << 10;
constexpr int kZlibOrGzip = 15 + 32;  // inflateInit2's window bits: detect either header

class Inflater {
public:
    Inflater() : m_ok(inflateInit2(&m_stream, kZlibOrGzip) == Z_OK) {}
    ~Inflater() { inflateEnd(&m_stream); }
    Inflater(const Inflater&) = delete;
    Inflater& operator=(const Inflater&) = delete;
    bool ok() const { return m_ok; }
    z_stream& stream() { return m_stream; }

private:
    z_stream m_stream{};
    bool m_ok;
};

}  // namespace

void checkDeflateStream(const std::filesystem::path& file, std::uint64_t offset,
                        std::uint64_t expectedBytes, const InputErrorSource& err) {
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(offset));
    Inflater inflater;
    std::vector<unsigned char> input(kChunkBytes), output(kChunkBytes);
    z_stream& z = inflater.stream();
    std::uint64_t produced = 0;
    int status = inflater.ok() ? Z_OK : Z_MEM_ERROR;
    while (status == Z_OK && produced < expectedBytes) {
        if (z.avail_in == 0) {
            in.read(reinterpret_cast<char*>(input.data()), std::streamsize(input.size()));
            if (in.gcount() == 0) {
                break;  // the file ended inside the stream
            }
            z.next_in = input.data();
            z.avail_in = unsigned(in.gcount());
        }
        z.next_out = output.data();
        z.avail_out = unsigned(output.size());
        status = inflate(&z, Z_NO_FLUSH);
        produced += output.size() - z.avail_out;
    }
    if (status != Z_OK && status != Z_STREAM_END) {
        err.fail("voxel data", "a valid compressed stream",
                 "a corrupt one after " + std::to_string(produced) + " bytes (" +
                     (z.msg ? z.msg : "zlib error " + std::to_string(status)) + ")");
    }
    if (produced < expectedBytes) {
        err.fail("voxel data", std::to_string(expectedBytes) + " bytes once expanded",
                 std::to_string(produced) + " (the compressed stream ends early)");
    }
}

}  // namespace voxscope::core::medical

#include "runner/frame_codec.h"

#include <cstring>
#include <type_traits>

namespace shadecheck::runner::wire {

namespace {

class Writer {
 public:
  Writer() { out_.assign(kHeaderBytes, '\0'); }  // the header, filled in by message()
  template <typename T>
  void raw(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void reserve(std::size_t bytes) { out_.reserve(out_.size() + bytes); }
  void i32(int value) { raw(static_cast<std::int32_t>(value)); }
  void u64(std::size_t value) { raw(static_cast<std::uint64_t>(value)); }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  // Float arrays are the bulk of a frame (400x400 RGBA is 2.5 MB): one append, not per float.
  void floats(const std::vector<float>& values) {
    u64(values.size());
    out_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
  }
  void doubles(const std::vector<double>& values) {
    u64(values.size());
    out_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  }
  std::string message(MessageKind kind) && {
    out_[0] = static_cast<char>(kind);
    const std::uint64_t length = out_.size() - kHeaderBytes;
    std::memcpy(out_.data() + 1, &length, sizeof(length));
    return std::move(out_);
  }

 private:
  std::string out_;
};

// Every read checks the bytes left first and latches failure, so decoding garbage yields
// nullopt, never an overrun or a huge allocation from a bogus length.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  T raw() {
    T value{};
    if (!take(sizeof(T))) return value;
    std::memcpy(&value, in_.data() + pos_ - sizeof(T), sizeof(T));
    return value;
  }
  int i32() { return static_cast<int>(raw<std::int32_t>()); }
  std::size_t size() {
    const std::uint64_t n = raw<std::uint64_t>();
    if (n > in_.size() - pos_) ok_ = false;  // no count can exceed the bytes that remain
    return ok_ ? static_cast<std::size_t>(n) : 0;
  }
  std::string str() {
    const std::size_t n = size();
    if (!take(n)) return {};
    return std::string(in_.substr(pos_ - n, n));
  }
  std::vector<float> floats() {
    const std::size_t n = size();
    if (n > (in_.size() - pos_) / sizeof(float) || !take(n * sizeof(float))) {
      ok_ = false;
      return {};
    }
    std::vector<float> values(n);
    // An empty vector's data() may be null, and memcpy's pointers must not be, even for 0 bytes
    // (UBSan: "null pointer passed as argument 1"; an empty list is what a frame without
    // vertex outputs or timed frames sends).
    if (n > 0) std::memcpy(values.data(), in_.data() + pos_ - n * sizeof(float), n * sizeof(float));
    return values;
  }
  std::vector<double> doubles() {
    const std::size_t n = size();
    if (n > (in_.size() - pos_) / sizeof(double) || !take(n * sizeof(double))) {
      ok_ = false;
      return {};
    }
    std::vector<double> values(n);
    // An empty vector's data() may be null, and memcpy's pointers must not be, even for 0 bytes
    // (UBSan: "null pointer passed as argument 1"; an empty list is what a frame without
    // vertex outputs or timed frames sends).
    if (n > 0)
      std::memcpy(values.data(), in_.data() + pos_ - n * sizeof(double), n * sizeof(double));
    return values;
  }
  template <typename E>
  E enumerator(int last) {
    const int v = i32();
    if (v < 0 || v > last) ok_ = false;
    return static_cast<E>(v);
  }
  bool ok() const { return ok_; }
  bool done() const { return ok_ && pos_ == in_.size(); }  // everything read, nothing left over

 private:
  bool take(std::size_t n) {
    if (!ok_ || n > in_.size() - pos_) return ok_ = false;
    pos_ += n;
    return true;
  }
  std::string_view in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

void put(Writer& w, const PrecisionFormat& f) {
  w.i32(f.range_min);
  w.i32(f.range_max);
  w.i32(f.precision);
  w.raw(static_cast<std::uint8_t>(f.queried));
}
void get(Reader& r, PrecisionFormat& f) {
  f.range_min = r.i32();
  f.range_max = r.i32();
  f.precision = r.i32();
  f.queried = r.raw<std::uint8_t>() != 0;
}

void put(Writer& w, const StagePrecision& s) {
  for (const PrecisionFormat* f : {&s.low_float, &s.medium_float, &s.high_float}) put(w, *f);
  for (int bits : {s.lowp_mantissa_bits, s.mediump_mantissa_bits, s.highp_mantissa_bits})
    w.i32(bits);
}
void get(Reader& r, StagePrecision& s) {
  for (PrecisionFormat* f : {&s.low_float, &s.medium_float, &s.high_float}) get(r, *f);
  for (int* bits : {&s.lowp_mantissa_bits, &s.mediump_mantissa_bits, &s.highp_mantissa_bits})
    *bits = r.i32();
}

void put(Writer& w, const Diagnostics& diagnostics) {
  w.u64(diagnostics.items().size());
  for (const Diagnostic& d : diagnostics.items()) {
    w.i32(static_cast<int>(d.severity));
    w.str(d.file);
    w.i32(d.line);
    w.i32(d.column);
    w.str(d.rule);
    w.str(d.message);
  }
}
void get(Reader& r, Diagnostics& diagnostics) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n && r.ok(); ++i) {  // stop at the first bad field: n may be garbage
    Diagnostic d;
    d.severity = r.enumerator<Severity>(static_cast<int>(Severity::Error));
    d.file = r.str();
    d.line = r.i32();
    d.column = r.i32();
    d.rule = r.str();
    d.message = r.str();
    diagnostics.add(std::move(d));
  }
}

}  // namespace

std::string encode_info(const BackendInfo& info, const Diagnostics& diagnostics) {
  Writer w;
  w.i32(static_cast<int>(info.kind));
  for (const std::string* s :
       {&info.renderer, &info.version, &info.vendor, &info.shading_language_version})
    w.str(*s);
  w.i32(info.subpixel_bits);
  w.i32(info.max_renderbuffer_size);
  w.raw(static_cast<std::uint8_t>(info.compiles_es300));
  w.str(info.es300_support);
  w.i32(info.glsl_es_version);
  put(w, info.vertex);
  put(w, info.fragment);
  put(w, diagnostics);
  return std::move(w).message(MessageKind::Info);
}

std::string encode_result(const Diagnostics& diagnostics, const std::optional<FrameResult>& frame) {
  Writer w;
  put(w, diagnostics);
  w.raw(static_cast<std::uint8_t>(frame.has_value()));
  if (frame) {
    std::size_t bytes =
        frame->rgba.size() * sizeof(float) + 2 * frame->frame_times_ms.size() * sizeof(double) + 64;
    for (const CapturedVarying& v : frame->varyings)
      bytes += v.name.size() + v.values.size() * sizeof(float) + 32;
    w.reserve(bytes);
    w.i32(frame->width);
    w.i32(frame->height);
    w.floats(frame->rgba);
    w.u64(frame->varyings.size());
    for (const CapturedVarying& v : frame->varyings) {
      w.str(v.name);
      w.i32(v.components);
      w.floats(v.values);
    }
    w.raw(frame->first_frame_ms);
    w.raw(frame->frame_ms);
    w.doubles(frame->frame_times_ms);
    w.doubles(frame->frame_cpu_times_ms);
  }
  return std::move(w).message(MessageKind::Result);
}

Take take_message(std::string_view stream, std::size_t& at, Message& message, std::string& error) {
  if (stream.size() - at < kHeaderBytes) return Take::Incomplete;
  const auto kind = static_cast<std::uint8_t>(stream[at]);
  if (kind < 1 || kind > 3) {
    error = "unknown message kind " + std::to_string(kind);
    return Take::Garbled;
  }
  std::uint64_t length = 0;
  std::memcpy(&length, stream.data() + at + 1, sizeof(length));
  if (length > stream.size() - at - kHeaderBytes) return Take::Incomplete;
  message = {static_cast<MessageKind>(kind),
             stream.substr(at + kHeaderBytes, static_cast<std::size_t>(length))};
  at += kHeaderBytes + static_cast<std::size_t>(length);
  return Take::Message;
}

std::optional<std::vector<Message>> split_messages(std::string_view stream, std::string& error) {
  std::vector<Message> messages;
  std::size_t at = 0;
  Message message;
  while (at < stream.size()) {
    const Take taken = take_message(stream, at, message, error);
    if (taken == Take::Garbled) return std::nullopt;
    if (taken == Take::Incomplete) {
      error = "the stream ends inside a message (" + std::to_string(stream.size() - at) +
              " bytes left over)";
      return std::nullopt;
    }
    messages.push_back(message);
  }
  return messages;
}

std::optional<InfoPayload> decode_info(std::string_view payload) {
  Reader r(payload);
  InfoPayload out;
  BackendInfo& info = out.info;
  info.kind = r.enumerator<BackendKind>(static_cast<int>(BackendKind::Egl));
  for (std::string* s :
       {&info.renderer, &info.version, &info.vendor, &info.shading_language_version})
    *s = r.str();
  info.subpixel_bits = r.i32();
  info.max_renderbuffer_size = r.i32();
  info.compiles_es300 = r.raw<std::uint8_t>() != 0;
  info.es300_support = r.str();
  info.glsl_es_version = r.i32();
  get(r, info.vertex);
  get(r, info.fragment);
  get(r, out.diagnostics);
  if (!r.done()) return std::nullopt;
  return out;
}

std::optional<ResultPayload> decode_result(std::string_view payload) {
  Reader r(payload);
  ResultPayload out;
  get(r, out.diagnostics);
  if (r.raw<std::uint8_t>() != 0) {
    FrameResult& frame = out.frame.emplace();
    frame.width = r.i32();
    frame.height = r.i32();
    frame.rgba = r.floats();
    const std::size_t n = r.size();
    for (std::size_t i = 0; i < n && r.ok(); ++i) {
      CapturedVarying v;
      v.name = r.str();
      v.components = r.i32();
      v.values = r.floats();
      frame.varyings.push_back(std::move(v));
    }
    frame.first_frame_ms = r.raw<double>();
    frame.frame_ms = r.raw<double>();
    frame.frame_times_ms = r.doubles();
    frame.frame_cpu_times_ms = r.doubles();
  }
  if (!r.done()) return std::nullopt;
  return out;
}

}  // namespace shadecheck::runner::wire

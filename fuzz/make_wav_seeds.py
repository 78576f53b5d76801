#!/usr/bin/env python3
"""Writes the WAV fuzzer's seed corpus (fuzz/corpus/wav): tiny files that parse_wav accepts
(16 kHz mono 16-bit PCM, plain and WAVE_FORMAT_EXTENSIBLE, with an odd-sized chunk and its pad
byte before the samples, with no samples) and ones it refuses (truncated, stereo, 8-bit, an odd
data size, data before fmt, a short header). Each is under 200 bytes, so mutations stay fast.
Run from the repository root: python3 fuzz/make_wav_seeds.py
"""
import pathlib
import struct

OUT = pathlib.Path(__file__).resolve().parent / "corpus" / "wav"
SAMPLES = [0, 1, -1, 1000, -1000, 32767, -32768, 42]
PCM_GUID = bytes([0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10, 0x00,
                  0x80, 0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71])


def chunk(tag, body):
    """A RIFF chunk: id, size, body and the pad byte of an odd size."""
    return tag + struct.pack("<I", len(body)) + body + (b"\0" if len(body) % 2 else b"")


def fmt(channels=1, rate=16000, bits=16, extensible=False):
    align = channels * bits // 8
    body = struct.pack("<HHIIHH", 0xFFFE if extensible else 1, channels, rate, rate * align,
                       align, bits)
    if extensible:
        body += struct.pack("<HHI", 22, bits, 0x4) + PCM_GUID  # cbSize, valid bits, mask
    return chunk(b"fmt ", body)


def data(samples=SAMPLES):
    return chunk(b"data", struct.pack(f"<{len(samples)}h", *samples))


def riff(*chunks):
    body = b"WAVE" + b"".join(chunks)
    return b"RIFF" + struct.pack("<I", len(body)) + body


SEEDS = {
    "tiny.wav": riff(fmt(), data()),
    "no_samples.wav": riff(fmt(), data([])),
    "odd_list_chunk.wav": riff(fmt(), chunk(b"LIST", b"INFOx"), data()),
    "extensible.wav": riff(fmt(extensible=True), data()),
    "trailing_chunk.wav": riff(fmt(), data(), chunk(b"id3 ", b"abc")),
    "truncated.wav": riff(fmt(), data())[:50],
    "stereo.wav": riff(fmt(channels=2), data()),
    "eight_bit.wav": riff(fmt(bits=8), data()),
    "odd_data.wav": riff(fmt(), chunk(b"data", b"\1\2\3")),
    "data_first.wav": riff(data(), fmt()),
    "short_header.wav": b"RIFF\x04\0\0\0WAV",
}

OUT.mkdir(parents=True, exist_ok=True)
for name, content in SEEDS.items():
    (OUT / name).write_bytes(content)

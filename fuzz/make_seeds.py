#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into OUT/<target>/: small valid inputs of every format the
readers accept (so the fuzzer starts inside the formats, not at their magic numbers), the heads of the real
frames in test/data, and the regression inputs in fuzz/regressions/<target>/."""
import glob
import os
import shutil
import struct
import sys
import zlib


def write(directory, name, data):
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, name), 'wb') as f:
        f.write(data)


def floor_depths_mm(width, height):
    # A floor seen from 1 m at 40 deg: nearer at the bottom rows; a few no-return pixels.
    values = []
    for row in range(height):
        for col in range(width):
            values.append(0 if (row * width + col) % 11 == 0 else 1200 + 40 * (height - 1 - row) + col)
    return values


def pcd_seeds(out, root):
    width, height = 4, 3
    points = [(0.1 * c - 0.15, 0.1 * r, 1.0 + 0.05 * r) for r in range(height) for c in range(width)]
    header = ('VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT %d\n'
              'VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\n' % (width, height, width * height))
    ascii_body = ''.join('%g %g %g\n' % p for p in points) + 'nan nan nan\n'
    write(out, 'ascii.pcd', (header + 'DATA ascii\n' + ''.join('%g %g %g\n' % p for p in points)).encode())
    write(out, 'ascii_nan.pcd', (header + 'DATA ascii\n' + ascii_body).encode())
    binary = b''.join(struct.pack('<fff', *p) for p in points)
    write(out, 'binary.pcd', (header + 'DATA binary\n').encode() + binary)
    # binary_compressed: fields one after the other (x..., y..., z...), LZF with literal runs only.
    soa = b''.join(struct.pack('<%df' % len(points), *[p[axis] for p in points]) for axis in range(3))
    lzf = b''.join(bytes([len(soa[i:i + 32]) - 1]) + soa[i:i + 32] for i in range(0, len(soa), 32))
    write(out, 'binary_compressed.pcd',
          (header + 'DATA binary_compressed\n').encode() + struct.pack('<II', len(lzf), len(soa)) + lzf)
    rgba_header = header.replace('FIELDS x y z', 'FIELDS x y z rgba').replace('SIZE 4 4 4', 'SIZE 4 4 4 4') \
        .replace('TYPE F F F', 'TYPE F F F U').replace('COUNT 1 1 1', 'COUNT 1 1 1 1')
    write(out, 'binary_rgba.pcd', (rgba_header + 'DATA binary\n').encode() +
          b''.join(struct.pack('<fffI', *p, 0xff808080) for p in points))
    for path in sorted(glob.glob(os.path.join(root, 'test/data/real/*.pcd'))):
        with open(path, 'rb') as f:
            write(out, 'head_' + os.path.basename(path), f.read(2048))


def png16(width, height, values):
    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff)
    rows = b''.join(b'\0' + b''.join(struct.pack('>H', values[r * width + c]) for c in range(width))
                    for r in range(height))
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 16, 0, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b''))


def tiff16(width, height, values, big_endian=False):
    e = '>' if big_endian else '<'
    pixels = b''.join(struct.pack(e + 'H', v) for v in values)
    entries = [(256, 3, 1, width), (257, 3, 1, height), (258, 3, 1, 16), (259, 3, 1, 1), (262, 3, 1, 1),
               (273, 4, 1, 0), (277, 3, 1, 1), (278, 3, 1, height), (279, 4, 1, len(pixels))]
    ifd_offset = 8
    data_offset = ifd_offset + 2 + 12 * len(entries) + 4
    ifd = struct.pack(e + 'H', len(entries))
    for tag, kind, count, value in entries:
        if tag == 273:
            value = data_offset
        packed = struct.pack(e + 'H', value) + b'\0\0' if kind == 3 else struct.pack(e + 'I', value)
        ifd += struct.pack(e + 'HHI', tag, kind, count) + packed
    ifd += struct.pack(e + 'I', 0)
    return (b'MM' if big_endian else b'II') + struct.pack(e + 'HI', 42, ifd_offset) + ifd + pixels


def depth_image_seeds(out, root):
    write(out, 'floor.png', png16(8, 6, floor_depths_mm(8, 6)))
    write(out, 'floor_le.tif', tiff16(8, 6, floor_depths_mm(8, 6)))
    write(out, 'floor_be.tif', tiff16(8, 6, floor_depths_mm(8, 6), big_endian=True))
    write(out, 'one_pixel.png', png16(1, 1, [1000]))


def calibration_seeds(out):
    plane = '[0, -0.766044443118978, -0.642787609686539, 1.0]'
    yaml = ('# floor_features calibration\nversion: 1\nok: true\nplane: %s\npitch_rad: 0.698\nroll_rad: 0\n'
            'height_m: 1.0\nrms_m: 0.002\ninlier_fraction: 0.8\nfloor_points: 50000\nroi_points: 60000\n'
            'frames: 10\nangle_estimate_rad: 0.7\nheight_estimate_m: 1.0\nstamp_s: 1700000000\n' % plane)
    write(out, 'calibration.yaml', yaml.encode())
    write(out, 'version2.yaml', yaml.replace('version: 1', 'version: 2').encode())
    write(out, 'refused.yaml', (yaml.replace('ok: true', 'ok: false') + 'reason: too few floor points\n').encode())
    write(out, 'calibration.json',
          ('{"plane": %s, "pitch_deg": 40.0, "roll_deg": 0.0, "height_m": 1.0, "rms_mm": 2.0, '
           '"inlier_fraction": 0.8, "version": 1}' % plane).encode())


def message_seeds(out):
    # FuzzedDataProvider takes the control values from the end and the pixels from the front: a floor's
    # worth of depths followed by control bytes that pick plausible sizes most of the time.
    values = floor_depths_mm(16, 12)
    write(out, 'floor16', b''.join(struct.pack('<H', v) for v in values) + bytes(range(64)))
    write(out, 'floor32', b''.join(struct.pack('<f', v / 1000.0) for v in values) + bytes(range(255, 191, -1)))
    write(out, 'zeros', bytes(512))


def main():
    out, root = sys.argv[1], sys.argv[2]
    pcd_seeds(os.path.join(out, 'pcd_reader'), root)
    depth_image_seeds(os.path.join(out, 'depth_image_reader'), root)
    calibration_seeds(os.path.join(out, 'calibration_reader'))
    message_seeds(os.path.join(out, 'depth_message'))
    message_seeds(os.path.join(out, 'cloud_message'))
    for directory in glob.glob(os.path.join(root, 'fuzz/regressions/*')):
        target = os.path.basename(directory)
        for path in glob.glob(os.path.join(directory, '*')):
            write(os.path.join(out, target), 'regression_' + os.path.basename(path), open(path, 'rb').read())


if __name__ == '__main__':
    main()

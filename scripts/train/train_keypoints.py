#!/usr/bin/python3
"""Trains the furniture keypoint detector on a rendered keypoint dataset and exports it for perception/.

The network is CenterNet's multi-pose head (Zhou et al. 2019, "Objects as Points", Sec. 4.1) on a small CNN, sized to
train on two CPU cores: per class a centre heatmap, per keypoint of every class a heatmap, and each keypoint's offset
from its instance's centre. perception/learned_keypoint_detector.h decodes it; its header states the output layout and
the model card this script writes beside the ONNX file (classes, input size, stride, and how the weights were made).

Data: the folders `testbed run scenarios/keypoint_dataset/furniture_train.yaml` writes (annotations/keypoints_coco.json
and images/). COCO coordinates are continuous with (0, 0) the top-left corner of the top-left pixel; a heatmap cell j
of stride s covers input pixels [j s, (j + 1) s), so its centre is at (j + 0.5) s.

Usage: /usr/bin/python3 scripts/train/train_keypoints.py --data DIR --out DIR/furniture_keypoints [--epochs N] [--seed S]
Writes OUT.onnx, OUT.json (the model card) and OUT.train_log.txt. Deterministic for a seed on one machine (torch's CPU
kernels may differ across machines in the last bits).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F
from PIL import Image

STRIDE = 4


def log(handle, text):
    print(text, flush=True)
    handle.write(text + "\n")
    handle.flush()


def load_dataset(folders, width, height, max_images):
    """Images downscaled to the network's input (area averaging, as cv::INTER_AREA) and their annotations."""
    categories = None
    images, labels = [], []
    for folder in folders:
        path = os.path.join(folder, "annotations", "keypoints_coco.json")
        with open(path) as f:
            coco = json.load(f)
        cats = [(c["name"], c["keypoints"]) for c in sorted(coco["categories"], key=lambda c: c["id"])]
        if categories is None:
            categories = cats
        elif cats != categories:
            sys.exit(f"{path}: categories: not those of {folders[0]} (train on one class set)")
        by_image = {}
        for a in coco["annotations"]:
            by_image.setdefault(a["image_id"], []).append(a)
        for im in coco["images"]:
            if max_images and len(images) >= max_images:
                break
            w, h = im["width"], im["height"]
            if w % width or h % height or w // width != h // height:
                sys.exit(f"{path}: images[{im['id']}]: {w}x{h} is not a whole multiple of the input {width}x{height}")
            k = w // width
            rgb = np.asarray(Image.open(os.path.join(folder, im["file_name"])).convert("RGB"), dtype=np.float32)
            small = rgb.reshape(height, k, width, k, 3).mean(axis=(1, 3)) if k > 1 else rgb
            images.append(np.round(small).astype(np.uint8))
            labels.append((1.0 / k, by_image.get(im["id"], [])))
    if not images:
        sys.exit(f"{folders[0]}: annotations/keypoints_coco.json: no images")
    return categories, images, labels


def make_targets(categories, labels, out_w, out_h):
    """Per image: centre heatmaps (C), keypoint heatmaps (K), offsets (2K) and their mask (K), at output cells."""
    C = len(categories)
    base, b = [], 0
    for _, kps in categories:
        base.append(b)
        b += len(kps)
    K = b
    ys, xs = np.mgrid[0:out_h, 0:out_w].astype(np.float32)
    heat = np.zeros((len(labels), C + K, out_h, out_w), np.float32)
    offs = np.zeros((len(labels), 2 * K, out_h, out_w), np.float32)
    mask = np.zeros((len(labels), K, out_h, out_w), np.float32)

    def splat(plane, cx, cy, sigma):
        g = np.exp(-((xs - cx) ** 2 + (ys - cy) ** 2) / (2 * sigma * sigma))
        np.maximum(plane, g, out=plane)
        ix, iy = int(round(cx)), int(round(cy))
        if 0 <= ix < out_w and 0 <= iy < out_h:
            plane[iy, ix] = 1.0  # the focal loss's positive

    for i, (scale, anns) in enumerate(labels):
        for a in anns:
            c = a["category_id"] - 1
            kp = np.asarray(a["keypoints"], np.float32).reshape(-1, 3)
            # continuous input-pixel coordinates -> output cell coordinates (cell centres at integers)
            cell = kp[:, :2] * scale / STRIDE - 0.5
            labelled = kp[:, 2] > 0
            visible = kp[:, 2] == 2
            for k in np.nonzero(visible)[0]:
                splat(heat[i, C + base[c] + k], cell[k, 0], cell[k, 1], 0.8)
            detectable = a.get("detectable", visible.sum() >= 3)
            if not detectable or labelled.sum() < 3:
                continue
            lo, hi = cell[labelled].min(axis=0), cell[labelled].max(axis=0)
            centre = (lo + hi) / 2
            size = max(1.0, float(min(hi - lo)))
            splat(heat[i, c], centre[0], centre[1], max(0.8, 0.15 * size))
            ix, iy = int(round(centre[0])), int(round(centre[1]))
            for dy in (-1, 0, 1):
                for dx in (-1, 0, 1):
                    x, y = ix + dx, iy + dy
                    if not (0 <= x < out_w and 0 <= y < out_h):
                        continue
                    for k in np.nonzero(labelled)[0]:
                        ch = base[c] + k
                        offs[i, 2 * ch, y, x] = cell[k, 0] - x
                        offs[i, 2 * ch + 1, y, x] = cell[k, 1] - y
                        mask[i, ch, y, x] = 1.0
    return C, K, heat, offs, mask


def block(cin, cout, stride=1):
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class KeypointNet(nn.Module):
    """Stride-4 maps from a stride-16 encoder with two skip connections; raw logits and offsets."""

    def __init__(self, heat_channels, offset_channels):
        super().__init__()
        self.heat_channels = heat_channels
        self.s2 = nn.Sequential(block(3, 16, 2), block(16, 16))
        self.s4 = nn.Sequential(block(16, 32, 2), block(32, 32))
        self.s8 = nn.Sequential(block(32, 64, 2), block(64, 64))
        self.s16 = nn.Sequential(block(64, 96, 2), block(96, 96), block(96, 96))
        self.up8 = nn.Conv2d(96, 64, 1)
        self.fuse8 = block(64, 64)
        self.up4 = nn.Conv2d(64, 32, 1)
        self.fuse4 = block(32, 48)
        self.head = nn.Sequential(block(48, 48), nn.Conv2d(48, heat_channels + offset_channels, 1))
        nn.init.constant_(self.head[-1].bias[:heat_channels], -2.19)  # CenterNet: start at p = 0.1
        nn.init.zeros_(self.head[-1].bias[heat_channels:])

    def forward(self, x):
        x4 = self.s4(self.s2(x))
        x8 = self.s8(x4)
        x16 = self.s16(x8)
        y8 = self.fuse8(x8 + F.interpolate(self.up8(x16), scale_factor=2, mode="nearest"))
        y4 = self.fuse4(x4 + F.interpolate(self.up4(y8), scale_factor=2, mode="nearest"))
        return self.head(y4)


class Exported(nn.Module):
    """What perception/ runs: the heatmaps as probabilities, the offsets as they are."""

    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, x):
        y = self.net(x)
        n = self.net.heat_channels
        return torch.cat([torch.sigmoid(y[:, :n]), y[:, n:]], dim=1)


def focal_loss(logits, target):
    """CenterNet's penalty-reduced focal loss (alpha 2, beta 4), normalised by the positives."""
    p = torch.sigmoid(logits).clamp(1e-4, 1 - 1e-4)
    pos = target.eq(1).float()
    neg = 1.0 - pos
    pos_loss = torch.log(p) * (1 - p) ** 2 * pos
    neg_loss = torch.log(1 - p) * p ** 2 * (1 - target) ** 4 * neg
    n = pos.sum().clamp(min=1.0)
    return -(pos_loss.sum() + neg_loss.sum()) / n


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", action="append", required=True, help="a rendered keypoint dataset folder (repeatable)")
    ap.add_argument("--out", required=True, help="output path without extension: OUT.onnx, OUT.json, OUT.train_log.txt")
    ap.add_argument("--epochs", type=int, default=24)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--offset-weight", type=float, default=1.0, help="weight of the offsets' L1 loss (cells)")
    ap.add_argument("--input-width", type=int, default=320)
    ap.add_argument("--input-height", type=int, default=240)
    ap.add_argument("--max-images", type=int, default=0, help="use at most this many images (0: all)")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    if args.input_width % (4 * STRIDE) or args.input_height % (4 * STRIDE):
        sys.exit(f"--input-width/--input-height: must be multiples of {4 * STRIDE} (the encoder's stride)")
    if args.epochs < 1:
        sys.exit("--epochs: must be >= 1")

    torch.manual_seed(args.seed)
    np.random.seed(args.seed)
    torch.set_num_threads(args.threads)
    out_dir = os.path.dirname(os.path.abspath(args.out))
    os.makedirs(out_dir, exist_ok=True)
    log_path = args.out + ".train_log.txt"
    with open(log_path + ".partial", "w") as logf:
        command = " ".join(["/usr/bin/python3"] + sys.argv)
        log(logf, f"command: {command}")
        start = time.time()
        categories, images, labels = load_dataset(args.data, args.input_width, args.input_height, args.max_images)
        out_w, out_h = args.input_width // STRIDE, args.input_height // STRIDE
        C, K, heat, offs, mask = make_targets(categories, labels, out_w, out_h)
        log(logf, f"data: {len(images)} images from {', '.join(args.data)}; classes "
                  f"{', '.join(f'{n} ({len(k)} keypoints)' for n, k in categories)}; loaded in {time.time() - start:.1f} s")
        x_all = torch.from_numpy(np.stack(images)).permute(0, 3, 1, 2).contiguous()  # uint8 NCHW
        heat_t, offs_t, mask_t = torch.from_numpy(heat), torch.from_numpy(offs), torch.from_numpy(mask)

        net = KeypointNet(C + K, 2 * K)
        params = sum(p.numel() for p in net.parameters())
        log(logf, f"network: {params} parameters, input {args.input_width}x{args.input_height}, "
                  f"output {C + 3 * K}x{out_h}x{out_w}")
        opt = torch.optim.Adam(net.parameters(), lr=args.lr)
        steps_per_epoch = math.ceil(len(images) / args.batch)
        sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=args.lr, total_steps=args.epochs * steps_per_epoch,
                                                    pct_start=0.15)
        gen = torch.Generator().manual_seed(args.seed)
        for epoch in range(1, args.epochs + 1):
            net.train()
            t0 = time.time()
            order = torch.randperm(len(images), generator=gen)
            sums = np.zeros(3)
            for s in range(steps_per_epoch):
                idx = order[s * args.batch:(s + 1) * args.batch]
                x = x_all[idx].float() / 255.0
                # photometric jitter per image: gain and offset, as exposure and white balance vary
                gain = 0.75 + 0.5 * torch.rand(len(idx), 3, 1, 1, generator=gen)
                bias = 0.08 * (torch.rand(len(idx), 1, 1, 1, generator=gen) - 0.5)
                x = (x * gain + bias).clamp(0, 1)
                y = net(x)
                h_loss = focal_loss(y[:, :C], heat_t[idx, :C])
                k_loss = focal_loss(y[:, C:C + K], heat_t[idx, C:])
                m = mask_t[idx].repeat_interleave(2, dim=1)
                o_loss = (torch.abs(y[:, C + K:] - offs_t[idx]) * m).sum() / m.sum().clamp(min=1.0)
                loss = h_loss + k_loss + args.offset_weight * o_loss
                opt.zero_grad()
                loss.backward()
                opt.step()
                sched.step()
                sums += [h_loss.item(), k_loss.item(), o_loss.item()]
            sums /= steps_per_epoch
            dt = time.time() - t0
            log(logf, f"epoch {epoch}/{args.epochs}: centre {sums[0]:.4f} keypoint {sums[1]:.4f} offset {sums[2]:.3f} "
                      f"cells; {len(images) / dt:.1f} images/s")

        net.eval()
        onnx_path = args.out + ".onnx"
        dummy = torch.zeros(1, 3, args.input_height, args.input_width)
        torch.onnx.export(Exported(net), dummy, onnx_path + ".partial", input_names=["image"], output_names=["maps"],
                          opset_version=11)
        try:
            revision = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                                      cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip() or "unknown"
        except OSError:
            revision = "unknown"
        data_info = []
        for folder in args.data:
            with open(os.path.join(folder, "annotations", "keypoints_coco.json")) as f:
                info = json.load(f).get("info", {})
            summary = os.path.join(folder, "summary.json")
            seeds = json.load(open(summary)).get("seeds", []) if os.path.exists(summary) else []
            data_info.append({"folder": folder, "scenario": info.get("description"), "revision": info.get("version"),
                              "images": f"{min(seeds)}..{max(seeds)}" if seeds else None})
        card = {
            "format": "testbed-keypoint-centernet-1",
            "onnx": os.path.basename(onnx_path),
            "input": {"width": args.input_width, "height": args.input_height, "channels": "RGB", "scale": "1/255"},
            "stride": STRIDE,
            "classes": [{"name": n, "keypoints": k} for n, k in categories],
            "training": {"command": command, "script_revision": revision, "seed": args.seed, "epochs": args.epochs,
                         "offset_weight": args.offset_weight, "batch": args.batch, "lr": args.lr,
                         "images": len(images), "data": data_info, "parameters": params,
                         "final_losses": {"centre": sums[0], "keypoint": sums[1], "offset_cells": sums[2]},
                         "wall_s": round(time.time() - start, 1), "log": os.path.basename(log_path)},
        }
        with open(args.out + ".json.partial", "w") as f:
            json.dump(card, f, indent=1)
        log(logf, f"wrote {onnx_path} and {args.out}.json in {time.time() - start:.0f} s")
    for suffix in (".onnx", ".json", ".train_log.txt"):
        os.replace(args.out + suffix + ".partial", args.out + suffix)


if __name__ == "__main__":
    main()

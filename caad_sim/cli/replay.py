"""`caad-sim replay`: the Rerun recordings of a results folder, in the viewer, as pictures or video."""

from __future__ import annotations


def cmd_replay(args) -> int:
    from caad_sim.core.errors import SpecError
    from caad_sim.viz import replay

    paths = replay.find_recordings(args.result_dir, args.route, args.rep)
    if args.screenshot or args.video:
        if args.screenshot and args.video:
            raise SpecError(args.result_dir, "--screenshot/--video", "one of the two per call")
        paths = [p for p in paths if p.name != replay.SUMMARY_RRD]
        if args.route is not None and len(paths) > 1:
            raise SpecError(args.result_dir, "--rep", f"one repetition of route {args.route} "
                            f"({len(paths)} recordings match: --rep 0 to {len(paths) - 1})")
        path = paths[0] if args.route is not None else replay.pick_route_recording(paths)
        if args.video:
            return replay.video(path, args.video, every=args.every, fps=args.fps, size=args.size or "640x640",
                                progress=not args.quiet)
        return replay.screenshot(path, args.screenshot, step=args.step, size=args.size or "1280x720",
                                 renderer=args.renderer)
    return replay.open_viewer(paths, web=args.web)


def add(sub) -> None:
    rp = sub.add_parser("replay", help="open the Rerun recordings of a results folder",
                        description="Open the recordings written by `caad-sim run ... --rerun` in the Rerun viewer: "
                                    "the run's scores (summary.rrd) first, then every route run's; native, in the "
                                    "browser (--web, bound to 127.0.0.1), one route's frame as a PNG (--screenshot) or its video (--video).")
    rp.add_argument("result_dir", metavar="RESULT_DIR", help="a results folder")
    rp.add_argument("--route", metavar="ID", help="only this route id (default: every recording in the folder)")
    rp.add_argument("--rep", type=int, metavar="K", help="only this repetition of --route (default: all of them)")
    rp.add_argument("--web", action="store_true", help="serve the web viewer on http://127.0.0.1:9090 instead")
    rp.add_argument("--screenshot", metavar="FILE.png",
                    help="render one frame headless to FILE.png and exit; without --route, of the first route "
                         "run with an infraction")
    rp.add_argument("--step", type=int, help="the step --screenshot renders (default: the first infraction, else the last)")
    rp.add_argument("--renderer", choices=("auto", "rerun", "topdown"), default="auto",
                    help="--screenshot through the Rerun viewer (needs a Vulkan driver) or the matplotlib top-down "
                         "frame; auto: the viewer where it can render, else top-down")
    rp.add_argument("--video", metavar="FILE.mp4",
                    help="write the route run as an H.264 video from the top-down renderer and exit; without "
                         "--route, of the first route run with an infraction")
    rp.add_argument("--every", type=int, default=1, metavar="N", help="--video: every N-th step (default 1)")
    rp.add_argument("--fps", type=int, default=10, help="--video: frames per second (default 10: real time at --every 1)")
    rp.add_argument("--size", metavar="WxH", help="picture size in pixels (default 1280x720 for --screenshot, "
                                                   "640x640 for --video)")
    rp.add_argument("--quiet", action="store_true", help="no progress bar")
    rp.set_defaults(func=cmd_replay)


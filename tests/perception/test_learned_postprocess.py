"""Instance post-processing: fragments cut apart by an occluder are joined, neighbours stay apart, a mislabelled
patch of a larger face goes back to it; the top face ignores pixels above it; the class size prior."""

import numpy as np

from bt_disasm.perception.detection import detection_from_mask
from bt_disasm.perception.learned.infer import instances_from_output

CELL, MODULE = 6, 5  # class-map values (1 + class index)


def _scene(h=60, w=80, floor=0.01):
    return np.zeros((h, w), np.uint8), np.zeros((h, w), bool), np.full((h, w), floor, np.float32), np.zeros((h, w), bool)


def test_fragments_split_by_an_arm_are_one_object():
    cls, bnd, z, robot = _scene()
    cls[10:50, 10:70] = MODULE
    z[10:50, 10:70] = 0.05
    robot[:, 35:45] = True  # an arm across the module, nearer the camera
    cls[robot] = 0
    z[robot] = 0.4
    assert len(instances_from_output(cls, bnd)) == 2  # without heights: two fragments
    inst = instances_from_output(cls, bnd, height=z, occluder=robot)
    assert len(inst) == 1 and inst[0].mask.sum() == 40 * 50


def test_neighbours_stay_apart():
    # two stacks at one height with the floor visible between them, an arm over both
    cls, bnd, z, robot = _scene()
    cls[5:25, 10:70] = CELL
    cls[30:55, 10:70] = CELL
    z[cls > 0] = 0.05
    robot[:, 35:45] = True
    cls[robot] = 0
    z[robot] = 0.4
    inst = instances_from_output(cls, bnd, height=z, occluder=robot)
    assert len(inst) == 2  # each stack joined across the arm, the stacks kept apart
    assert all(i.mask[:27].any() != i.mask[28:].any() for i in inst)
    # two touching cells split by the learned boundary, an arm across both: still two objects on each side
    cls, bnd, z, robot = _scene()
    cls[10:50, 10:70] = CELL
    z[10:50, 10:70] = 0.05
    bnd[28:32, 10:70] = True
    robot[:, 35:45] = True
    cls[robot] = 0
    z[robot] = 0.4
    inst = instances_from_output(cls, bnd, height=z, occluder=robot)
    assert len(inst) == 2
    assert all(i.mask[:30].any() != i.mask[31:].any() for i in inst)  # none spans the contact


def test_mislabelled_patch_goes_back_to_its_face():
    cls, bnd, z, _ = _scene()
    cls[10:50, 10:70] = MODULE
    z[10:50, 10:70] = 0.05
    cls[20:26, 20:30] = 3  # a "cable" patch on the module face, at the module's height
    inst = instances_from_output(cls, bnd, height=z)
    assert len(inst) == 1 and inst[0].class_index == MODULE - 1 and inst[0].mask.sum() == 40 * 60
    z[20:26, 20:30] = 0.058  # a real cable lies on the module: a height step
    inst = instances_from_output(cls, bnd, height=z)
    assert sorted(i.class_index for i in inst) == [2, MODULE - 1]


def test_a_patch_enclosed_by_a_face_goes_back_to_it_whatever_else_the_face_took_in():
    # a cell being lifted off the one below, taken in with the visible part of that one: the region's median is
    # the lifted cell's; a "plate" patch of the lower cell, enclosed by it at its height, is part of it
    cls, bnd, z, _ = _scene()
    cls[10:50, 10:70] = CELL
    z[10:50, 10:70] = 0.02  # the lower cell
    z[10:50, 10:55] = 0.2  # most of the region: the lifted cell, nearer the camera
    cls[30:36, 58:64] = 4  # the "plate", enclosed by the lower cell's face at its own height
    inst = instances_from_output(cls, bnd, height=z)
    assert len(inst) == 1 and inst[0].class_index == CELL - 1
    # a real plate on the lower cell (a height step) stays an object
    z[30:36, 58:64] = 0.025
    inst = instances_from_output(cls, bnd, height=z)
    assert sorted(i.class_index for i in inst) == [3, CELL - 1]
    # ... also when the cell's mask took in the plate's edges (2 px at the plate's height all round it)
    z[28:38, 56:66] = 0.025
    inst = instances_from_output(cls, bnd, height=z)
    assert sorted(i.class_index for i in inst) == [3, CELL - 1]
    # a patch only touching the face at its height along one side (a plate on the floor beside it) stays apart
    cls, bnd, z, _ = _scene()
    cls[10:50, 10:70] = CELL
    z[10:50, 10:70] = 0.2
    z[10:50, 60:70] = 0.02
    cls[50:56, 62:68] = 4
    z[50:56, 62:68] = 0.02
    inst = instances_from_output(cls, bnd, height=z)
    assert sorted(i.class_index for i in inst) == [3, CELL - 1]


def test_one_face_of_two_classes_of_like_size_is_one_object_seen_in_part():
    # generated:214: a strip of a leaf cell at the image's border, more of it labelled "plate" than "leaf cell"
    cls, bnd, z, _ = _scene()
    cls[30:50, 10:70] = CELL
    cls[36:50, 25:70] = 4  # the "plate": larger than what is left of the cell, on the same face
    z[30:50, 10:70] = 0.04
    inst = instances_from_output(cls, bnd, height=z)
    assert len(inst) == 1 and inst[0].class_index == 3 and inst[0].ambiguous
    assert inst[0].mask.sum() == 20 * 60
    # a plate on that cell (a height step) stays apart, and neither is in doubt
    z[36:50, 25:70] = 0.045
    inst = instances_from_output(cls, bnd, height=z)
    assert sorted(i.class_index for i in inst) == [3, CELL - 1] and not any(i.ambiguous for i in inst)


def test_top_face_ignores_pixels_above_it():
    K = np.array([[200.0, 0, 40], [0, 200.0, 30], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # looking straight down from 1 m
    T[2, 3] = 1.0
    depth = np.full((60, 80), 0.95, np.float32)  # the face at z = 0.05
    mask = np.zeros((60, 80), bool)
    mask[20:40, 20:50] = True
    clean = detection_from_mask(mask, depth, K, T, "battery_module", 1.0, "r")
    mask[20:30, 50] = True
    depth[20:30, 50] = 0.7  # a few pixels on the edge of something carried over it, 25 cm higher
    det = detection_from_mask(mask, depth, K, T, "battery_module", 1.0, "r")
    assert det is not None and abs(det.top_z - 0.05) < 1e-3
    assert np.allclose(det.footprint[:4], clean.footprint[:4], atol=1e-3)


def test_size_prior_drops_narrow_faces():
    from bt_disasm.perception.learned import LearnedPerception
    from bt_disasm.perception.learned.infer import Instance
    from bt_disasm.sim.camera import CameraImage

    perc = LearnedPerception(threads=1, min_top_width={"battery_top": 0.15}, min_top_z={})
    K = np.array([[200.0, 0, 160], [0, 200.0, 120], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[2, 3] = 1.0
    depth = np.full((240, 320), 0.88, np.float32)
    seg = np.full((240, 320), -1, np.int32)
    img = CameraImage(np.zeros((240, 320, 3), np.uint8), depth, seg, seg, K, T, "r", 0.0)
    strip = np.zeros((240, 320), bool)
    strip[50:150, 100:104] = True  # ~2 cm wide: a rim, not a cover
    wide = np.zeros((240, 320), bool)
    wide[20:220, 40:280] = True
    assert perc.detection(Instance(0, strip, 0.9), img, None) is None
    assert perc.detection(Instance(0, wide, 0.9), img, None) is not None
    assert perc.detection(Instance(1, strip, 0.9), img, None) is not None  # screws may be that narrow
    # one face joined from two classes' regions of like size: which object it is, the image does not say
    assert not perc.detection(Instance(0, wide, 0.9), img, None).partial
    assert perc.detection(Instance(0, wide, 0.9, ambiguous=True), img, None).partial


def test_height_prior_drops_faces_below_any_object_of_the_class():
    """A patch of the bare tray floor taken for a leaf cell lies lower than any leaf cell's top."""
    from bt_disasm.perception.learned import LearnedPerception
    from bt_disasm.perception.learned.infer import Instance
    from bt_disasm.sim.camera import CameraImage

    perc = LearnedPerception(threads=1, min_top_width={}, min_top_z={"leaf_cell": 0.015})
    K = np.array([[200.0, 0, 160], [0, 200.0, 120], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[2, 3] = 1.0
    seg = np.full((240, 320), -1, np.int32)
    patch = np.zeros((240, 320), bool)
    patch[100:130, 100:140] = True
    for top, kept in ((0.010, False), (0.0198, True)):  # the tray floor; the bottom cell of a stack
        depth = np.full((240, 320), 1.0 - top, np.float32)
        img = CameraImage(np.zeros((240, 320, 3), np.uint8), depth, seg, seg, K, T, "r", 0.0)
        assert (perc.detection(Instance(5, patch, 0.9), img, None) is not None) == kept, top
        assert perc.detection(Instance(3, patch, 0.9), img, None) is not None  # no limit given for plates


def test_a_mask_that_took_in_the_edges_of_screws_on_it_keeps_its_own_top_face():
    """A cable's predicted mask may take in the edges of the screws on it (1.2 cm higher): the 98th percentile of
    its heights then lies on those edges, too thin a strip for a face; the second try finds the cable's top."""
    from bt_disasm.perception.learned import LearnedPerception
    from bt_disasm.perception.learned.infer import Instance
    from bt_disasm.sim.camera import CameraImage

    perc = LearnedPerception(threads=1, min_top_width={}, min_top_z={})
    K = np.array([[600.0, 0, 160], [0, 600.0, 120], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # looking straight down from 1 m: a pixel is about 1.6 mm at the cable
    T[2, 3] = 1.0
    depth = np.full((240, 320), 1.0 - 0.01, np.float32)  # the tray floor
    seg = np.full((240, 320), -1, np.int32)
    cable = np.zeros((240, 320), bool)
    cable[110:126, 100:200] = True  # 2.6 cm x 16 cm
    depth[cable] = 1.0 - 0.058
    mask = cable.copy()
    for u in (120, 170):  # the edges of two screw heads, 1.2 cm above the cable, in the mask: 3 % of its pixels
        depth[116:120, u : u + 6] = 1.0 - 0.070
    img = CameraImage(np.zeros((240, 320, 3), np.uint8), depth, seg, seg, K, T, "r", 0.0)
    assert detection_from_mask(mask, depth, K, T, "cable", 0.9, "r") is None  # the first try alone loses the cable
    det = perc.detection(Instance(2, mask, 0.9), img, None)
    assert det is not None and abs(det.top_z - 0.058) < 2e-3
    assert abs(max(det.footprint[2:4]) - 0.16) < 0.01 and abs(min(det.footprint[2:4]) - 0.026) < 0.004


def test_round_heads_joined_by_a_thin_neck_are_split():
    """Three screws on a short cable lie a pixel or two apart; a neck one or two pixels wide does not join them
    (screws only: a leaf cell's mask with a notch stays one)."""
    cls, bnd, z, _ = _scene()
    yy, xx = np.mgrid[:60, :80]
    for cx in (20, 31, 42):  # heads of 9 px, 2 px apart ...
        cls[(yy - 30) ** 2 + (xx - cx) ** 2 <= 4.5**2] = 2
    cls[29:31, 20:43] = 2  # ... joined by a 2-px neck the net took for screw
    inst = instances_from_output(cls, bnd)
    assert [i.class_index for i in inst] == [1, 1, 1]
    assert sum(int(i.mask.sum()) for i in inst) == int((cls == 2).sum())  # every pixel given back to a head
    cls[cls == 2] = CELL
    assert len(instances_from_output(cls, bnd)) == 1
    single, _, _, _ = _scene()
    single[(yy - 30) ** 2 + (xx - 30) ** 2 <= 4.5**2] = 2
    assert len(instances_from_output(single, bnd)) == 1


PLATE = 4


def _noisy(z, seed=0):
    return (z + np.random.default_rng(seed).normal(0.0, 0.0005, z.shape)).astype(np.float32)  # depth noise


def _module_pair():
    """Two module tops 5 cm high with a gap between them (not touching in the image), and the far module's side
    face, seen over the near one's edge, labelled "module" too: it meets the near top's edge for 18 rows."""
    cls, bnd, z, _ = _scene(60, 90)
    cls[10:40, 5:35] = MODULE
    z[10:40, 5:35] = 0.05
    cls[10:40, 50:80] = MODULE
    z[10:40, 50:80] = 0.05
    cls[22:40, 35:50] = MODULE
    z[22:40, 35:50] = 0.02 + 0.002 * np.arange(15)  # the side face rises 2 mm a pixel to the far top
    return cls, bnd, z


def test_two_modules_whose_side_faces_meet_are_two_objects():
    cls, bnd, z = _module_pair()
    z = _noisy(z)
    assert len(instances_from_output(cls, bnd)) == 1  # one region, no boundary marked: one instance without heights
    inst = instances_from_output(cls, bnd, height=z)
    assert len(inst) == 2 and all(i.class_index == MODULE - 1 for i in inst)
    near, far = sorted(inst, key=lambda i: np.nonzero(i.mask)[1].mean())
    assert near.mask[10:40, 5:35].all() and not near.mask[:, 50:].any()
    assert far.mask[10:40, 50:80].all() and not far.mask[:, :35].any()
    # the same shapes as one face with a low ramp beside it (no valley: it rises from the face's own height)
    z2 = z.copy()
    z2[10:40, 50:80] = 0.07
    z2[22:40, 35:50] = 0.05 + 0.0014 * np.arange(15)
    assert len(instances_from_output(cls, bnd, height=z2)) == 1


def test_a_plate_and_the_floor_round_it_stay_one_object():
    """The net's plate mask takes in a few pixels of the floor round the plate (5 mm lower): a flat strip beyond the
    plate's steep edge, joined to the plate by a step, not a valley."""
    for spill in (1, 2, 4):
        cls, bnd, z, _ = _scene()
        cls[20 - spill : 40 + spill, 20 - spill : 60 + spill] = PLATE
        z[20:40, 20:60] = 0.015
        inst = instances_from_output(cls, bnd, height=_noisy(z, spill))
        assert len(inst) == 1 and inst[0].mask.sum() == (20 + 2 * spill) * (40 + 2 * spill), spill


def test_one_object_with_a_step_on_it_stays_one():
    """A plate on a leaf cell taken for cell (a step of its thickness up), and a cell tilted so its whole face is
    steep: one object each."""
    cls, bnd, z, _ = _scene()
    cls[10:50, 10:70] = CELL
    z[10:50, 10:70] = 0.03
    z[15:35, 15:45] = 0.035  # the plate on it, 5 mm thick, labelled "cell"
    inst = instances_from_output(cls, bnd, height=_noisy(z))
    assert len(inst) == 1 and inst[0].mask.sum() == 40 * 60
    z[10:50, 10:70] = 0.03 + 0.002 * np.arange(60)  # tilted: 4 mm over 2 px everywhere, no flat face at all
    inst = instances_from_output(cls, bnd, height=_noisy(z))
    assert len(inst) == 1 and inst[0].mask.sum() == 40 * 60

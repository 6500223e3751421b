"""The removal log (bt_disasm/removals.py): one record per object, whichever step of a tree starts it."""

from bt_disasm.removals import RemovalLog


def test_a_claim_starts_the_record_and_the_approach_and_grasp_go_on_with_it():
    log = RemovalLog()
    log.started("ur10_1", 7, "screw", 1.0)  # ReserveZone
    log.approached("ur10_1", 7, "screw", 2.0)  # PlanMove to the pregrasp
    log.approached("ur10_1", 7, "screw", 3.0)  # VacuumGrasp
    log.grasped("ur10_1", "Screw_1", 3.5)
    log.dropped("ur10_1", 5.0, (0.1, 0.2), 0.01)
    [rec] = log.records
    assert (rec.t_start, rec.t_grasp, rec.t_drop, rec.name) == (1.0, 3.5, 5.0, "Screw_1")


def test_without_a_claim_the_approach_starts_each_removal():
    # a tree without ReserveZone: every object used to be reported removed by nobody, makespan 0 s
    log = RemovalLog()
    for i, (t0, name) in enumerate(((1.0, "Cell_1"), (6.0, "Cell_2"))):
        log.approached("ur10_2", i, "leaf_cell", t0)
        log.approached("ur10_2", i, "leaf_cell", t0 + 1.0)  # the grasp goes on with it
        log.grasped("ur10_2", name, t0 + 1.5)
        log.dropped("ur10_2", t0 + 3.0)
    assert [(r.robot, r.name, r.t_start, r.t_drop) for r in log.records] == [("ur10_2", "Cell_1", 1.0, 4.0), ("ur10_2", "Cell_2", 6.0, 9.0)]
    assert set(log.by_name()) == {"Cell_1", "Cell_2"}

; Office delivery: a mobile robot with one gripper carries packages between rooms and
; recharges at a charging station. The arm needs a charged battery; driving does not.
(define (domain delivery)
  (:requirements :strips :typing :negative-preconditions)
  (:types room package)
  (:predicates
    (robot-at ?r - room)
    (pkg-at ?p - package ?r - room)
    (carrying ?p - package)
    (hand-free)
    (charged)
    (connected ?from - room ?to - room)
    (charging-station ?r - room))

  (:action drive
    :parameters (?from - room ?to - room)
    :precondition (and (robot-at ?from) (connected ?from ?to))
    :effect (and (robot-at ?to) (not (robot-at ?from))))

  (:action pick-up
    :parameters (?p - package ?r - room)
    :precondition (and (robot-at ?r) (pkg-at ?p ?r) (hand-free) (charged))
    :effect (and (carrying ?p) (not (pkg-at ?p ?r)) (not (hand-free))))

  (:action drop
    :parameters (?p - package ?r - room)
    :precondition (and (robot-at ?r) (carrying ?p) (charged))
    :effect (and (pkg-at ?p ?r) (hand-free) (not (carrying ?p))))

  (:action recharge
    :parameters (?r - room)
    :precondition (and (robot-at ?r) (charging-station ?r) (not (charged)))
    :effect (charged)))

; Two packages from the mail room to two offices; the corridor links every room.
(define (problem delivery-two-packages)
  (:domain delivery)
  (:objects mailroom office-a office-b charger - room
            letter parcel - package)
  (:init (robot-at charger) (hand-free) (charged)
         (pkg-at letter mailroom) (pkg-at parcel mailroom)
         (charging-station charger)
         (connected mailroom office-a) (connected office-a mailroom)
         (connected mailroom office-b) (connected office-b mailroom)
         (connected office-a office-b) (connected office-b office-a)
         (connected charger mailroom) (connected mailroom charger)
         (connected charger office-a) (connected office-a charger))
  (:goal (and (pkg-at letter office-a) (pkg-at parcel office-b))))

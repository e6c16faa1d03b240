; The Sussman anomaly: C sits on A; the goal is the tower A on B on C.
; Achieving the two goal atoms one after the other, in either order, undoes the first.
(define (problem sussman)
  (:domain blocksworld)
  (:objects a b c - block)
  (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty))
  (:goal (and (on a b) (on b c))))

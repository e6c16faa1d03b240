; Four blocks: reverse the tower D-C-B-A (A on top) into A-B-C-D (D on top).
(define (problem four-blocks)
  (:domain blocksworld)
  (:objects a b c d - block)
  (:init (on a b) (on b c) (on c d) (ontable d) (clear a) (handempty))
  (:goal (and (on d c) (on c b) (on b a))))

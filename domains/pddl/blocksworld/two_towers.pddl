; Five blocks in two towers, rearranged into one tower.
(define (problem two-towers)
  (:domain blocksworld)
  (:objects a b c d e - block)
  (:init (on b a) (ontable a) (clear b)
         (on e d) (on d c) (ontable c) (clear e)
         (handempty))
  (:goal (and (on a b) (on b c) (on c d) (on d e))))

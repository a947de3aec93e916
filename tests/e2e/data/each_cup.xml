<!-- two_cups.xml with one skill whose tree is built when it starts: one pick_and_place per object. -->
<task name="each_cup">
  <skill type="pick_and_place_each" Objects="skiros:Product-9 skiros:Product-16" Targets="skiros:TableSpot-7 skiros:TableSpot-6" Gripper="rparts:GripperEffector-5"/>
</task>

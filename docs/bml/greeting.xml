<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="greeting">
  <speech id="s1"><text>Hello <sync id="name"/> Boris, nice to see you again.</text></speech>
  <gesture id="g1" lexeme="WAVE" stroke="s1:name"/>
  <gaze id="z1" target="boris" influence="HEAD" start="0" end="s1:end"/>
  <head id="h1" lexeme="NOD" repetition="2" start="g1:relax"/>
</bml>

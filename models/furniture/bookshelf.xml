<!-- Bookshelf (clutter, no keypoints): a tall occluder.
     Object frame: origin on the floor at the footprint centre, x toward the open front, y left, z up.
     Footprint 0.35 m (x) x 1.00 m (y), height 1.90 m; five shelves with books. -->
<mujoco model="bookshelf">
  <asset>
    <material name="bookshelf_wood" rgba="0.93 0.91 0.86 1" specular="0.2" shininess="0.3"/>
    <material name="bookshelf_back" rgba="0.80 0.78 0.73 1" specular="0.1"/>
    <material name="bookshelf_book_0" rgba="0.60 0.10 0.10 1" specular="0.2"/>
    <material name="bookshelf_book_1" rgba="0.10 0.30 0.55 1" specular="0.2"/>
    <material name="bookshelf_book_2" rgba="0.85 0.70 0.20 1" specular="0.2"/>
    <material name="bookshelf_book_3" rgba="0.15 0.45 0.20 1" specular="0.2"/>
    <material name="bookshelf_book_4" rgba="0.30 0.20 0.35 1" specular="0.2"/>
  </asset>
  <worldbody>
    <body name="bookshelf" pos="0 0 0">
      <!-- carcass: sides, top, plinth, back panel; open front toward +x -->
      <geom name="side_l" type="box" size="0.175 0.009 0.9485" pos="0 0.491 0.9515" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="side_r" type="box" size="0.175 0.009 0.9485" pos="0 -0.491 0.9515" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="top" type="box" size="0.175 0.482 0.009" pos="0 0 1.891" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="plinth" type="box" size="0.17 0.482 0.0385" pos="0.005 0 0.0415" material="bookshelf_wood" contype="2" conaffinity="2" density="150"/>
      <geom name="back" type="box" size="0.005 0.482 0.9395" pos="-0.17 0 0.9425" material="bookshelf_back" contype="2" conaffinity="2" density="650"/>
      <geom name="shelf_0" type="box" size="0.17 0.482 0.009" pos="0.005 0 0.089" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="shelf_1" type="box" size="0.17 0.482 0.009" pos="0.005 0 0.449" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="shelf_2" type="box" size="0.17 0.482 0.009" pos="0.005 0 0.809" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="shelf_3" type="box" size="0.17 0.482 0.009" pos="0.005 0 1.169" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="shelf_4" type="box" size="0.17 0.482 0.009" pos="0.005 0 1.529" material="bookshelf_wood" contype="2" conaffinity="2" density="650"/>
      <!-- books -->
      <geom name="book_0" type="box" size="0.0929 0.0123 0.1291" pos="0.0671 -0.4465 0.2271" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_1" type="box" size="0.0924 0.0136 0.1231" pos="0.0676 -0.3279 0.2211" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_2" type="box" size="0.0925 0.0195 0.125" pos="0.0675 -0.2938 0.223" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_3" type="box" size="0.1243 0.0246 0.0928" pos="0.0357 -0.2487 0.1908" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_4" type="box" size="0.1124 0.0181 0.1243" pos="0.0476 -0.2049 0.2223" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_5" type="box" size="0.1049 0.0187 0.1283" pos="0.0551 -0.1671 0.2263" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_6" type="box" size="0.1099 0.0185 0.1271" pos="0.0501 -0.1289 0.2251" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_7" type="box" size="0.1045 0.017 0.1454" pos="0.0555 -0.0925 0.2434" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_8" type="box" size="0.113 0.0205 0.1046" pos="0.047 -0.054 0.2026" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_9" type="box" size="0.125 0.0215 0.1244" pos="0.035 0.1976 0.2224" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_10" type="box" size="0.1082 0.0189 0.1248" pos="0.0518 0.239 0.2228" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_11" type="box" size="0.0924 0.0171 0.1298" pos="0.0676 0.276 0.2278" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_12" type="box" size="0.1014 0.0249 0.1393" pos="0.0586 0.319 0.2373" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_13" type="box" size="0.0999 0.0215 0.0978" pos="0.0601 0.4223 0.1958" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_14" type="box" size="0.112 0.0112 0.117" pos="0.048 0.4561 0.215" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_15" type="box" size="0.096 0.0233 0.1475" pos="0.064 -0.4338 0.6055" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_16" type="box" size="0.1232 0.0199 0.0907" pos="0.0368 -0.3897 0.5487" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_17" type="box" size="0.1048 0.0101 0.1151" pos="0.0552 -0.3587 0.5731" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_18" type="box" size="0.1147 0.0204 0.1209" pos="0.0453 -0.3273 0.5789" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_19" type="box" size="0.1281 0.0168 0.1423" pos="0.0319 -0.2891 0.6003" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_20" type="box" size="0.0941 0.0159 0.1139" pos="0.0659 -0.2554 0.5719" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_21" type="box" size="0.1115 0.0115 0.124" pos="0.0485 -0.1169 0.582" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_22" type="box" size="0.1146 0.0104 0.1425" pos="0.0454 -0.0939 0.6005" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_23" type="box" size="0.1025 0.0247 0.1188" pos="0.0575 0.0409 0.5768" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_24" type="box" size="0.1177 0.0211 0.1187" pos="0.0423 0.0877 0.5767" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_25" type="box" size="0.0959 0.0243 0.1217" pos="0.0641 0.1341 0.5797" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_26" type="box" size="0.1042 0.0178 0.1445" pos="0.0558 0.3116 0.6025" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_27" type="box" size="0.0989 0.0217 0.1098" pos="0.0611 0.3521 0.5678" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_28" type="box" size="0.1196 0.0221 0.1391" pos="0.0404 0.3969 0.5971" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_29" type="box" size="0.1296 0.0174 0.1339" pos="0.0304 0.4374 0.5919" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_30" type="box" size="0.1282 0.0241 0.1493" pos="0.0318 -0.4286 0.9673" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_31" type="box" size="0.1035 0.0115 0.1182" pos="0.0565 -0.392 0.9362" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_32" type="box" size="0.1161 0.0226 0.1188" pos="0.0439 -0.3569 0.9368" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_33" type="box" size="0.1055 0.0225 0.0972" pos="0.0545 -0.3107 0.9152" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_34" type="box" size="0.1216 0.0172 0.1007" pos="0.0384 -0.27 0.9187" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_35" type="box" size="0.0934 0.0169 0.1346" pos="0.0666 -0.2349 0.9526" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_36" type="box" size="0.1086 0.0104 0.1254" pos="0.0514 -0.2066 0.9434" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_37" type="box" size="0.1163 0.0224 0.1488" pos="0.0437 -0.1728 0.9668" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_38" type="box" size="0.122 0.0182 0.0913" pos="0.038 -0.1311 0.9093" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_39" type="box" size="0.1074 0.0179 0.146" pos="0.0526 -0.094 0.964" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_40" type="box" size="0.11 0.0104 0.1028" pos="0.05 -0.0647 0.9208" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_41" type="box" size="0.0952 0.0139 0.1151" pos="0.0648 -0.0394 0.9331" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_42" type="box" size="0.1226 0.0235 0.1297" pos="0.0374 -0.001 0.9477" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_43" type="box" size="0.1104 0.012 0.0991" pos="0.0496 0.0354 0.9171" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_44" type="box" size="0.096 0.0191 0.1366" pos="0.064 0.0675 0.9546" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_45" type="box" size="0.103 0.0209 0.1234" pos="0.057 0.1085 0.9414" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_46" type="box" size="0.1289 0.011 0.1095" pos="0.0311 0.3499 0.9275" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_47" type="box" size="0.1113 0.0204 0.1171" pos="0.0487 0.3822 0.9351" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_48" type="box" size="0.1277 0.0205 0.1426" pos="0.0323 0.4241 0.9606" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_49" type="box" size="0.1168 0.0159 0.109" pos="0.0432 -0.4383 1.287" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_50" type="box" size="0.1259 0.02 0.137" pos="0.0341 -0.4014 1.315" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_51" type="box" size="0.1287 0.0121 0.143" pos="0.0313 -0.3682 1.321" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_52" type="box" size="0.1296 0.016 0.1192" pos="0.0304 -0.339 1.2972" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_53" type="box" size="0.1062 0.0206 0.1496" pos="0.0538 -0.3015 1.3276" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_54" type="box" size="0.0908 0.0148 0.1333" pos="0.0692 -0.2651 1.3113" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_55" type="box" size="0.1107 0.0205 0.1131" pos="0.0493 -0.2288 1.2911" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_56" type="box" size="0.0991 0.0117 0.1451" pos="0.0609 -0.1955 1.3231" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_57" type="box" size="0.1212 0.014 0.0924" pos="0.0388 -0.1689 1.2704" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_58" type="box" size="0.117 0.0223 0.141" pos="0.043 -0.1316 1.319" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_59" type="box" size="0.1128 0.0122 0.1452" pos="0.0472 -0.096 1.3232" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_60" type="box" size="0.0973 0.0142 0.138" pos="0.0627 -0.0686 1.316" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_61" type="box" size="0.1082 0.011 0.1418" pos="0.0518 0.0932 1.3198" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_62" type="box" size="0.1005 0.0241 0.1482" pos="0.0595 0.2502 1.3262" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_63" type="box" size="0.0982 0.0194 0.1219" pos="0.0618 0.2947 1.2999" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_64" type="box" size="0.1106 0.0176 0.1487" pos="0.0494 0.3846 1.3267" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_65" type="box" size="0.1073 0.0116 0.1391" pos="0.0527 0.4147 1.3171" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_66" type="box" size="0.1192 0.013 0.1429" pos="0.0408 -0.4505 1.6809" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_67" type="box" size="0.0906 0.0247 0.1402" pos="0.0694 -0.4118 1.6782" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_68" type="box" size="0.1166 0.0165 0.0933" pos="0.0434 -0.3696 1.6313" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_69" type="box" size="0.0997 0.0201 0.1069" pos="0.0603 -0.3321 1.6449" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_70" type="box" size="0.0901 0.0128 0.1061" pos="0.0699 -0.2983 1.6441" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_71" type="box" size="0.0998 0.0246 0.1228" pos="0.0602 -0.2599 1.6608" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
      <geom name="book_72" type="box" size="0.1058 0.0122 0.1252" pos="0.0542 -0.0126 1.6632" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_73" type="box" size="0.1241 0.0113 0.1475" pos="0.0359 0.0119 1.6855" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_74" type="box" size="0.1294 0.0158 0.1096" pos="0.0306 0.04 1.6476" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_75" type="box" size="0.1234 0.0196 0.0926" pos="0.0366 0.0765 1.6306" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_76" type="box" size="0.0956 0.021 0.1387" pos="0.0644 0.1181 1.6767" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_77" type="box" size="0.0906 0.0185 0.1388" pos="0.0694 0.1586 1.6768" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_78" type="box" size="0.1155 0.0113 0.0925" pos="0.0445 0.1894 1.6305" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_79" type="box" size="0.1151 0.0225 0.1235" pos="0.0449 0.2243 1.6615" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_80" type="box" size="0.1219 0.0173 0.0902" pos="0.0381 0.2651 1.6282" material="bookshelf_book_4" contype="2" conaffinity="2" density="450"/>
      <geom name="book_81" type="box" size="0.111 0.0235 0.0955" pos="0.049 0.3069 1.6335" material="bookshelf_book_3" contype="2" conaffinity="2" density="450"/>
      <geom name="book_82" type="box" size="0.1006 0.0138 0.0945" pos="0.0594 0.3452 1.6325" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_83" type="box" size="0.1084 0.0135 0.129" pos="0.0516 0.3734 1.667" material="bookshelf_book_0" contype="2" conaffinity="2" density="450"/>
      <geom name="book_84" type="box" size="0.1207 0.0172 0.131" pos="0.0393 0.4051 1.669" material="bookshelf_book_1" contype="2" conaffinity="2" density="450"/>
      <geom name="book_85" type="box" size="0.1002 0.0112 0.0988" pos="0.0598 0.4344 1.6368" material="bookshelf_book_2" contype="2" conaffinity="2" density="450"/>
    </body>
  </worldbody>
</mujoco>

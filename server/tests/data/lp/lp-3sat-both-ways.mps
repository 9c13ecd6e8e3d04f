* dragfleet differential-drag LP (free MPS), SI units
* objective constant (add to the MPS optimum): 4.71238898038469e0
NAME lp-3sat-both-ways
OBJSENSE
    MIN
ROWS
 N COST
 E dth_2_1
 E dda_2_1
 E dth_2_2
 E dda_2_2
 E dth_2_3
 E dda_2_3
 E dth_2_4
 E dda_2_4
 E dth_2_5
 E dda_2_5
 E dth_2_6
 E dda_2_6
 E dth_2_7
 E dda_2_7
 E dth_2_8
 E dda_2_8
 E dth_2_9
 E dda_2_9
 E dth_2_10
 E dda_2_10
 E dth_2_11
 E dda_2_11
 E dth_2_12
 E dda_2_12
 E dth_2_13
 E dda_2_13
 E dth_2_14
 E dda_2_14
 E dth_2_15
 E dda_2_15
 E dth_2_16
 E dda_2_16
 E dth_2_17
 E dda_2_17
 E dth_2_18
 E dda_2_18
 E dth_2_19
 E dda_2_19
 E dth_2_20
 E dda_2_20
 E dth_2_21
 E dda_2_21
 E dth_2_22
 E dda_2_22
 E dth_2_23
 E dda_2_23
 E dth_2_24
 E dda_2_24
 E dth_2_25
 E dda_2_25
 E dth_2_26
 E dda_2_26
 E dth_2_27
 E dda_2_27
 E dth_2_28
 E dda_2_28
 E dth_2_29
 E dda_2_29
 E dth_2_30
 E dda_2_30
 E dth_2_31
 E dda_2_31
 E dth_2_32
 E dda_2_32
 E dth_2_33
 E dda_2_33
 E dth_2_34
 E dda_2_34
 E dth_2_35
 E dda_2_35
 E dth_2_36
 E dda_2_36
 E dth_2_37
 E dda_2_37
 E dth_2_38
 E dda_2_38
 E dth_2_39
 E dda_2_39
 E dth_2_40
 E dda_2_40
 E dth_2_41
 E dda_2_41
 E dth_2_42
 E dda_2_42
 E dth_2_43
 E dda_2_43
 E dth_2_44
 E dda_2_44
 E dth_2_45
 E dda_2_45
 E dth_2_46
 E dda_2_46
 E dth_2_47
 E dda_2_47
 E dth_2_48
 E dda_2_48
 E dth_2_49
 E dda_2_49
 E dth_2_50
 E dda_2_50
 E dth_2_51
 E dda_2_51
 E dth_2_52
 E dda_2_52
 E dth_2_53
 E dda_2_53
 E dth_2_54
 E dda_2_54
 E dth_2_55
 E dda_2_55
 E dth_2_56
 E dda_2_56
 E dth_2_57
 E dda_2_57
 E dth_2_58
 E dda_2_58
 E dth_2_59
 E dda_2_59
 E dth_2_60
 E dda_2_60
 E dth_2_61
 E dda_2_61
 E dth_2_62
 E dda_2_62
 E dth_2_63
 E dda_2_63
 E dth_2_64
 E dda_2_64
 E dth_2_65
 E dda_2_65
 E dth_2_66
 E dda_2_66
 E dth_2_67
 E dda_2_67
 E dth_2_68
 E dda_2_68
 E dth_2_69
 E dda_2_69
 E dth_2_70
 E dda_2_70
 E dth_2_71
 E dda_2_71
 E dth_2_72
 E dda_2_72
 E dth_2_73
 E dda_2_73
 E dth_2_74
 E dda_2_74
 E dth_2_75
 E dda_2_75
 E dth_2_76
 E dda_2_76
 E dth_2_77
 E dda_2_77
 E dth_2_78
 E dda_2_78
 E dth_2_79
 E dda_2_79
 E dth_2_80
 E dda_2_80
 E dth_2_81
 E dda_2_81
 E dth_2_82
 E dda_2_82
 E dth_2_83
 E dda_2_83
 E dth_2_84
 E dda_2_84
 E dth_2_85
 E dda_2_85
 E dth_2_86
 E dda_2_86
 E dth_2_87
 E dda_2_87
 E dth_2_88
 E dda_2_88
 E dth_2_89
 E dda_2_89
 E dth_2_90
 E dda_2_90
 E dth_2_91
 E dda_2_91
 E dth_2_92
 E dda_2_92
 E dth_2_93
 E dda_2_93
 E dth_2_94
 E dda_2_94
 E dth_2_95
 E dda_2_95
 E dth_2_96
 E dda_2_96
 E dth_2_97
 E dda_2_97
 E dth_2_98
 E dda_2_98
 E dth_2_99
 E dda_2_99
 E dth_2_100
 E dda_2_100
 E dth_2_101
 E dda_2_101
 E dth_2_102
 E dda_2_102
 E dth_2_103
 E dda_2_103
 E dth_2_104
 E dda_2_104
 E dth_2_105
 E dda_2_105
 E dth_2_106
 E dda_2_106
 E dth_2_107
 E dda_2_107
 E dth_2_108
 E dda_2_108
 E dth_2_109
 E dda_2_109
 E dth_2_110
 E dda_2_110
 E dth_2_111
 E dda_2_111
 E dth_2_112
 E dda_2_112
 E dth_2_113
 E dda_2_113
 E dth_2_114
 E dda_2_114
 E dth_2_115
 E dda_2_115
 E dth_2_116
 E dda_2_116
 E dth_2_117
 E dda_2_117
 E dth_2_118
 E dda_2_118
 E dth_2_119
 E dda_2_119
 E dth_2_120
 E dda_2_120
 E dth_2_121
 E dda_2_121
 E dth_2_122
 E dda_2_122
 E dth_2_123
 E dda_2_123
 E dth_2_124
 E dda_2_124
 E dth_2_125
 E dda_2_125
 E dth_2_126
 E dda_2_126
 E dth_2_127
 E dda_2_127
 E dth_2_128
 E dda_2_128
 E dth_2_129
 E dda_2_129
 E dth_2_130
 E dda_2_130
 E dth_2_131
 E dda_2_131
 E dth_2_132
 E dda_2_132
 E dth_2_133
 E dda_2_133
 E dth_2_134
 E dda_2_134
 E dth_2_135
 E dda_2_135
 E dth_2_136
 E dda_2_136
 E dth_2_137
 E dda_2_137
 E dth_2_138
 E dda_2_138
 E dth_2_139
 E dda_2_139
 E dth_2_140
 E dda_2_140
 E dth_2_141
 E dda_2_141
 E dth_2_142
 E dda_2_142
 E dth_2_143
 E dda_2_143
 E dth_2_144
 E dda_2_144
 E dth_2_145
 E dda_2_145
 E dth_2_146
 E dda_2_146
 E dth_2_147
 E dda_2_147
 E dth_2_148
 E dda_2_148
 E dth_2_149
 E dda_2_149
 E dth_2_150
 E dda_2_150
 E dth_2_151
 E dda_2_151
 E dth_2_152
 E dda_2_152
 E dth_2_153
 E dda_2_153
 E dth_2_154
 E dda_2_154
 E dth_2_155
 E dda_2_155
 E dth_2_156
 E dda_2_156
 E dth_2_157
 E dda_2_157
 E dth_2_158
 E dda_2_158
 E dth_2_159
 E dda_2_159
 E dth_2_160
 E dda_2_160
 E dth_2_161
 E dda_2_161
 E dth_2_162
 E dda_2_162
 E dth_2_163
 E dda_2_163
 E dth_2_164
 E dda_2_164
 E dth_2_165
 E dda_2_165
 E dth_2_166
 E dda_2_166
 E dth_2_167
 E dda_2_167
 E dth_2_168
 E dda_2_168
 E dth_2_169
 E dda_2_169
 E dth_2_170
 E dda_2_170
 E dth_2_171
 E dda_2_171
 E dth_2_172
 E dda_2_172
 E dth_2_173
 E dda_2_173
 E dth_2_174
 E dda_2_174
 E dth_2_175
 E dda_2_175
 E dth_2_176
 E dda_2_176
 E dth_2_177
 E dda_2_177
 E dth_2_178
 E dda_2_178
 E dth_2_179
 E dda_2_179
 E dth_2_180
 E dda_2_180
 E dth_2_181
 E dda_2_181
 E dth_2_182
 E dda_2_182
 E dth_2_183
 E dda_2_183
 E dth_2_184
 E dda_2_184
 E dth_2_185
 E dda_2_185
 E dth_2_186
 E dda_2_186
 E dth_2_187
 E dda_2_187
 E dth_2_188
 E dda_2_188
 E dth_2_189
 E dda_2_189
 E dth_2_190
 E dda_2_190
 E dth_2_191
 E dda_2_191
 E dth_2_192
 E dda_2_192
 E dth_2_193
 E dda_2_193
 E dth_2_194
 E dda_2_194
 E dth_2_195
 E dda_2_195
 E dth_2_196
 E dda_2_196
 E dth_2_197
 E dda_2_197
 E dth_2_198
 E dda_2_198
 E dth_2_199
 E dda_2_199
 E dth_2_200
 E dda_2_200
 E dth_2_201
 E dda_2_201
 E dth_2_202
 E dda_2_202
 E dth_2_203
 E dda_2_203
 E dth_2_204
 E dda_2_204
 E dth_2_205
 E dda_2_205
 E dth_2_206
 E dda_2_206
 E dth_2_207
 E dda_2_207
 E dth_2_208
 E dda_2_208
 E dth_2_209
 E dda_2_209
 E dth_2_210
 E dda_2_210
 E dth_2_211
 E dda_2_211
 E dth_2_212
 E dda_2_212
 E dth_2_213
 E dda_2_213
 E dth_2_214
 E dda_2_214
 E dth_2_215
 E dda_2_215
 E dth_2_216
 E dda_2_216
 E dth_2_217
 E dda_2_217
 E dth_2_218
 E dda_2_218
 E dth_2_219
 E dda_2_219
 E dth_2_220
 E dda_2_220
 E dth_2_221
 E dda_2_221
 E dth_2_222
 E dda_2_222
 E dth_2_223
 E dda_2_223
 E dth_2_224
 E dda_2_224
 E dth_2_225
 E dda_2_225
 E dth_2_226
 E dda_2_226
 E dth_2_227
 E dda_2_227
 E dth_2_228
 E dda_2_228
 E dth_2_229
 E dda_2_229
 E dth_2_230
 E dda_2_230
 E dth_2_231
 E dda_2_231
 E dth_2_232
 E dda_2_232
 E dth_2_233
 E dda_2_233
 E dth_2_234
 E dda_2_234
 E dth_2_235
 E dda_2_235
 E dth_2_236
 E dda_2_236
 E dth_2_237
 E dda_2_237
 E dth_2_238
 E dda_2_238
 E dth_2_239
 E dda_2_239
 E dth_2_240
 E dda_2_240
 E dth_2_241
 E dda_2_241
 E dth_2_242
 E dda_2_242
 E dth_2_243
 E dda_2_243
 E dth_2_244
 E dda_2_244
 E dth_2_245
 E dda_2_245
 E dth_2_246
 E dda_2_246
 E dth_2_247
 E dda_2_247
 E dth_2_248
 E dda_2_248
 E dth_2_249
 E dda_2_249
 E dth_2_250
 E dda_2_250
 E dth_2_251
 E dda_2_251
 E dth_2_252
 E dda_2_252
 E dth_2_253
 E dda_2_253
 E dth_2_254
 E dda_2_254
 E dth_2_255
 E dda_2_255
 E dth_2_256
 E dda_2_256
 E dth_2_257
 E dda_2_257
 E dth_2_258
 E dda_2_258
 E dth_2_259
 E dda_2_259
 E dth_2_260
 E dda_2_260
 E dth_2_261
 E dda_2_261
 E dth_2_262
 E dda_2_262
 E dth_2_263
 E dda_2_263
 E dth_2_264
 E dda_2_264
 E dth_2_265
 E dda_2_265
 E dth_2_266
 E dda_2_266
 E dth_2_267
 E dda_2_267
 E dth_2_268
 E dda_2_268
 E dth_2_269
 E dda_2_269
 E dth_2_270
 E dda_2_270
 E dth_2_271
 E dda_2_271
 E dth_2_272
 E dda_2_272
 E dth_2_273
 E dda_2_273
 E dth_2_274
 E dda_2_274
 E dth_2_275
 E dda_2_275
 E dth_2_276
 E dda_2_276
 E dth_2_277
 E dda_2_277
 E dth_2_278
 E dda_2_278
 E dth_2_279
 E dda_2_279
 E dth_2_280
 E dda_2_280
 E dth_2_281
 E dda_2_281
 E dth_2_282
 E dda_2_282
 E dth_2_283
 E dda_2_283
 E dth_2_284
 E dda_2_284
 E dth_2_285
 E dda_2_285
 E dth_2_286
 E dda_2_286
 E dth_2_287
 E dda_2_287
 E dth_2_288
 E dda_2_288
 E dth_2_289
 E dda_2_289
 E dth_2_290
 E dda_2_290
 E dth_2_291
 E dda_2_291
 E dth_2_292
 E dda_2_292
 E dth_2_293
 E dda_2_293
 E dth_2_294
 E dda_2_294
 E dth_2_295
 E dda_2_295
 E dth_2_296
 E dda_2_296
 E dth_2_297
 E dda_2_297
 E dth_2_298
 E dda_2_298
 E dth_2_299
 E dda_2_299
 E dth_2_300
 E dda_2_300
 E dth_2_301
 E dda_2_301
 E dth_2_302
 E dda_2_302
 E dth_2_303
 E dda_2_303
 E dth_2_304
 E dda_2_304
 E dth_2_305
 E dda_2_305
 E dth_2_306
 E dda_2_306
 E dth_2_307
 E dda_2_307
 E dth_2_308
 E dda_2_308
 E dth_2_309
 E dda_2_309
 E dth_2_310
 E dda_2_310
 E dth_2_311
 E dda_2_311
 E dth_2_312
 E dda_2_312
 E dth_2_313
 E dda_2_313
 E dth_2_314
 E dda_2_314
 E dth_2_315
 E dda_2_315
 E dth_2_316
 E dda_2_316
 E dth_2_317
 E dda_2_317
 E dth_2_318
 E dda_2_318
 E dth_2_319
 E dda_2_319
 E dth_2_320
 E dda_2_320
 E dth_2_321
 E dda_2_321
 E dth_2_322
 E dda_2_322
 E dth_2_323
 E dda_2_323
 E dth_2_324
 E dda_2_324
 E dth_2_325
 E dda_2_325
 E dth_2_326
 E dda_2_326
 E dth_2_327
 E dda_2_327
 E dth_2_328
 E dda_2_328
 E dth_2_329
 E dda_2_329
 E dth_2_330
 E dda_2_330
 E dth_2_331
 E dda_2_331
 E dth_2_332
 E dda_2_332
 E dth_2_333
 E dda_2_333
 E dth_2_334
 E dda_2_334
 E dth_2_335
 E dda_2_335
 E dth_2_336
 E dda_2_336
 E dth_2_337
 E dda_2_337
 E dth_2_338
 E dda_2_338
 E dth_2_339
 E dda_2_339
 E dth_2_340
 E dda_2_340
 E dth_2_341
 E dda_2_341
 E dth_2_342
 E dda_2_342
 E dth_2_343
 E dda_2_343
 E dth_2_344
 E dda_2_344
 E dth_2_345
 E dda_2_345
 E dth_2_346
 E dda_2_346
 E dth_2_347
 E dda_2_347
 E dth_2_348
 E dda_2_348
 E dth_2_349
 E dda_2_349
 E dth_2_350
 E dda_2_350
 E dth_2_351
 E dda_2_351
 E dth_2_352
 E dda_2_352
 E dth_2_353
 E dda_2_353
 E dth_2_354
 E dda_2_354
 E dth_2_355
 E dda_2_355
 E dth_2_356
 E dda_2_356
 E dth_2_357
 E dda_2_357
 E dth_2_358
 E dda_2_358
 E dth_2_359
 E dda_2_359
 E dth_2_360
 E dda_2_360
 E dth_2_361
 E dda_2_361
 E dth_2_362
 E dda_2_362
 E dth_2_363
 E dda_2_363
 E dth_2_364
 E dda_2_364
 E dth_2_365
 E dda_2_365
 E dth_2_366
 E dda_2_366
 E dth_2_367
 E dda_2_367
 E dth_2_368
 E dda_2_368
 E dth_2_369
 E dda_2_369
 E dth_2_370
 E dda_2_370
 E dth_2_371
 E dda_2_371
 E dth_2_372
 E dda_2_372
 E dth_2_373
 E dda_2_373
 E dth_2_374
 E dda_2_374
 E dth_2_375
 E dda_2_375
 E dth_2_376
 E dda_2_376
 E dth_2_377
 E dda_2_377
 E dth_2_378
 E dda_2_378
 E dth_2_379
 E dda_2_379
 E dth_2_380
 E dda_2_380
 E dth_2_381
 E dda_2_381
 E dth_2_382
 E dda_2_382
 E dth_2_383
 E dda_2_383
 E dth_2_384
 E dda_2_384
 E dth_2_385
 E dda_2_385
 E dth_2_386
 E dda_2_386
 E dth_2_387
 E dda_2_387
 E dth_2_388
 E dda_2_388
 E dth_2_389
 E dda_2_389
 E dth_2_390
 E dda_2_390
 E dth_2_391
 E dda_2_391
 E dth_2_392
 E dda_2_392
 E dth_2_393
 E dda_2_393
 E dth_2_394
 E dda_2_394
 E dth_2_395
 E dda_2_395
 E dth_2_396
 E dda_2_396
 E dth_2_397
 E dda_2_397
 E dth_2_398
 E dda_2_398
 E dth_2_399
 E dda_2_399
 E dth_2_400
 E dda_2_400
 E dth_2_401
 E dda_2_401
 E dth_2_402
 E dda_2_402
 E dth_2_403
 E dda_2_403
 E dth_2_404
 E dda_2_404
 E dth_2_405
 E dda_2_405
 E dth_2_406
 E dda_2_406
 E dth_2_407
 E dda_2_407
 E dth_2_408
 E dda_2_408
 E dth_2_409
 E dda_2_409
 E dth_2_410
 E dda_2_410
 E dth_2_411
 E dda_2_411
 E dth_2_412
 E dda_2_412
 E dth_2_413
 E dda_2_413
 E dth_2_414
 E dda_2_414
 E dth_2_415
 E dda_2_415
 E dth_2_416
 E dda_2_416
 E dth_2_417
 E dda_2_417
 E dth_2_418
 E dda_2_418
 E dth_2_419
 E dda_2_419
 E dth_2_420
 E dda_2_420
 E dth_2_421
 E dda_2_421
 E dth_2_422
 E dda_2_422
 E dth_2_423
 E dda_2_423
 E dth_2_424
 E dda_2_424
 E dth_2_425
 E dda_2_425
 E dth_2_426
 E dda_2_426
 E dth_2_427
 E dda_2_427
 E dth_2_428
 E dda_2_428
 E dth_2_429
 E dda_2_429
 E dth_2_430
 E dda_2_430
 E dth_2_431
 E dda_2_431
 E dth_2_432
 E dda_2_432
 E dth_2_433
 E dda_2_433
 E dth_2_434
 E dda_2_434
 E dth_2_435
 E dda_2_435
 E dth_2_436
 E dda_2_436
 E dth_2_437
 E dda_2_437
 E dth_2_438
 E dda_2_438
 E dth_2_439
 E dda_2_439
 E dth_2_440
 E dda_2_440
 E dth_2_441
 E dda_2_441
 E dth_2_442
 E dda_2_442
 E dth_2_443
 E dda_2_443
 E dth_2_444
 E dda_2_444
 E dth_2_445
 E dda_2_445
 E dth_2_446
 E dda_2_446
 E dth_2_447
 E dda_2_447
 E dth_2_448
 E dda_2_448
 E dth_2_449
 E dda_2_449
 E dth_2_450
 E dda_2_450
 E dth_2_451
 E dda_2_451
 E dth_2_452
 E dda_2_452
 E dth_2_453
 E dda_2_453
 E dth_2_454
 E dda_2_454
 E dth_2_455
 E dda_2_455
 E dth_2_456
 E dda_2_456
 E dth_2_457
 E dda_2_457
 E dth_2_458
 E dda_2_458
 E dth_2_459
 E dda_2_459
 E dth_2_460
 E dda_2_460
 E dth_2_461
 E dda_2_461
 E dth_2_462
 E dda_2_462
 E dth_2_463
 E dda_2_463
 E dth_2_464
 E dda_2_464
 E dth_2_465
 E dda_2_465
 E dth_2_466
 E dda_2_466
 E dth_2_467
 E dda_2_467
 E dth_2_468
 E dda_2_468
 E dth_2_469
 E dda_2_469
 E dth_2_470
 E dda_2_470
 E dth_2_471
 E dda_2_471
 E dth_2_472
 E dda_2_472
 E dth_2_473
 E dda_2_473
 E dth_2_474
 E dda_2_474
 E dth_2_475
 E dda_2_475
 E dth_2_476
 E dda_2_476
 E dth_2_477
 E dda_2_477
 E dth_2_478
 E dda_2_478
 E dth_2_479
 E dda_2_479
 E dth_2_480
 E dda_2_480
 E dth_2_481
 E dda_2_481
 E dth_2_482
 E dda_2_482
 E dth_2_483
 E dda_2_483
 E dth_2_484
 E dda_2_484
 E dth_2_485
 E dda_2_485
 E dth_2_486
 E dda_2_486
 E dth_2_487
 E dda_2_487
 E dth_2_488
 E dda_2_488
 E dth_2_489
 E dda_2_489
 E dth_2_490
 E dda_2_490
 E dth_2_491
 E dda_2_491
 E dth_2_492
 E dda_2_492
 E dth_2_493
 E dda_2_493
 E dth_2_494
 E dda_2_494
 E dth_2_495
 E dda_2_495
 E dth_2_496
 E dda_2_496
 E dth_2_497
 E dda_2_497
 E dth_2_498
 E dda_2_498
 E dth_2_499
 E dda_2_499
 E dth_2_500
 E dda_2_500
 E dth_2_501
 E dda_2_501
 E dth_2_502
 E dda_2_502
 E dth_2_503
 E dda_2_503
 E dth_2_504
 E dda_2_504
 E dth_2_505
 E dda_2_505
 E dth_2_506
 E dda_2_506
 E dth_2_507
 E dda_2_507
 E dth_2_508
 E dda_2_508
 E dth_2_509
 E dda_2_509
 E dth_2_510
 E dda_2_510
 E dth_2_511
 E dda_2_511
 E dth_2_512
 E dda_2_512
 E dth_2_513
 E dda_2_513
 E dth_2_514
 E dda_2_514
 E dth_2_515
 E dda_2_515
 E dth_2_516
 E dda_2_516
 E dth_2_517
 E dda_2_517
 E dth_2_518
 E dda_2_518
 E dth_2_519
 E dda_2_519
 E dth_2_520
 E dda_2_520
 E dth_2_521
 E dda_2_521
 E dth_2_522
 E dda_2_522
 E dth_2_523
 E dda_2_523
 E dth_2_524
 E dda_2_524
 E dth_2_525
 E dda_2_525
 E dth_2_526
 E dda_2_526
 E dth_2_527
 E dda_2_527
 E dth_2_528
 E dda_2_528
 E dth_2_529
 E dda_2_529
 E dth_2_530
 E dda_2_530
 E dth_2_531
 E dda_2_531
 E dth_2_532
 E dda_2_532
 E dth_2_533
 E dda_2_533
 E dth_2_534
 E dda_2_534
 E dth_2_535
 E dda_2_535
 E dth_2_536
 E dda_2_536
 E dth_2_537
 E dda_2_537
 E dth_2_538
 E dda_2_538
 E dth_2_539
 E dda_2_539
 E dth_2_540
 E dda_2_540
 E dth_2_541
 E dda_2_541
 E dth_2_542
 E dda_2_542
 E dth_2_543
 E dda_2_543
 E dth_2_544
 E dda_2_544
 E dth_2_545
 E dda_2_545
 E dth_2_546
 E dda_2_546
 E dth_2_547
 E dda_2_547
 E dth_2_548
 E dda_2_548
 E dth_2_549
 E dda_2_549
 E dth_2_550
 E dda_2_550
 E dth_2_551
 E dda_2_551
 E dth_2_552
 E dda_2_552
 E dth_2_553
 E dda_2_553
 E dth_2_554
 E dda_2_554
 E dth_2_555
 E dda_2_555
 E dth_2_556
 E dda_2_556
 E dth_2_557
 E dda_2_557
 E dth_2_558
 E dda_2_558
 E dth_2_559
 E dda_2_559
 E dth_2_560
 E dda_2_560
 E dth_2_561
 E dda_2_561
 E dth_2_562
 E dda_2_562
 E dth_2_563
 E dda_2_563
 E dth_2_564
 E dda_2_564
 E dth_2_565
 E dda_2_565
 E dth_2_566
 E dda_2_566
 E dth_2_567
 E dda_2_567
 E dth_2_568
 E dda_2_568
 E dth_2_569
 E dda_2_569
 E dth_2_570
 E dda_2_570
 E dth_2_571
 E dda_2_571
 E dth_2_572
 E dda_2_572
 E dth_2_573
 E dda_2_573
 E dth_2_574
 E dda_2_574
 E dth_2_575
 E dda_2_575
 E dth_2_576
 E dda_2_576
 E dth_2_577
 E dda_2_577
 E dth_2_578
 E dda_2_578
 E dth_2_579
 E dda_2_579
 E dth_2_580
 E dda_2_580
 E dth_2_581
 E dda_2_581
 E dth_2_582
 E dda_2_582
 E dth_2_583
 E dda_2_583
 E dth_2_584
 E dda_2_584
 E dth_2_585
 E dda_2_585
 E dth_2_586
 E dda_2_586
 E dth_2_587
 E dda_2_587
 E dth_2_588
 E dda_2_588
 E dth_2_589
 E dda_2_589
 E dth_2_590
 E dda_2_590
 E dth_2_591
 E dda_2_591
 E dth_2_592
 E dda_2_592
 E dth_2_593
 E dda_2_593
 E dth_2_594
 E dda_2_594
 E dth_2_595
 E dda_2_595
 E dth_2_596
 E dda_2_596
 E dth_2_597
 E dda_2_597
 E dth_2_598
 E dda_2_598
 E dth_2_599
 E dda_2_599
 E dth_2_600
 E dda_2_600
 E dth_2_601
 E dda_2_601
 E dth_2_602
 E dda_2_602
 E dth_2_603
 E dda_2_603
 E dth_2_604
 E dda_2_604
 E dth_2_605
 E dda_2_605
 E dth_2_606
 E dda_2_606
 E dth_2_607
 E dda_2_607
 E dth_2_608
 E dda_2_608
 E dth_2_609
 E dda_2_609
 E dth_2_610
 E dda_2_610
 E dth_2_611
 E dda_2_611
 E dth_2_612
 E dda_2_612
 E dth_2_613
 E dda_2_613
 E dth_2_614
 E dda_2_614
 E dth_2_615
 E dda_2_615
 E dth_2_616
 E dda_2_616
 E dth_2_617
 E dda_2_617
 E dth_2_618
 E dda_2_618
 E dth_2_619
 E dda_2_619
 E dth_2_620
 E dda_2_620
 E dth_2_621
 E dda_2_621
 E dth_2_622
 E dda_2_622
 E dth_2_623
 E dda_2_623
 E dth_2_624
 E dda_2_624
 E dth_2_625
 E dda_2_625
 E dth_2_626
 E dda_2_626
 E dth_2_627
 E dda_2_627
 E dth_2_628
 E dda_2_628
 E dth_2_629
 E dda_2_629
 E dth_2_630
 E dda_2_630
 E dth_2_631
 E dda_2_631
 E dth_2_632
 E dda_2_632
 E dth_2_633
 E dda_2_633
 E dth_2_634
 E dda_2_634
 E dth_2_635
 E dda_2_635
 E dth_2_636
 E dda_2_636
 E dth_2_637
 E dda_2_637
 E dth_2_638
 E dda_2_638
 E dth_2_639
 E dda_2_639
 E dth_2_640
 E dda_2_640
 E dth_2_641
 E dda_2_641
 E dth_2_642
 E dda_2_642
 E dth_2_643
 E dda_2_643
 E dth_2_644
 E dda_2_644
 E dth_2_645
 E dda_2_645
 E dth_2_646
 E dda_2_646
 E dth_2_647
 E dda_2_647
 E dth_2_648
 E dda_2_648
 E dth_2_649
 E dda_2_649
 E dth_2_650
 E dda_2_650
 E dth_2_651
 E dda_2_651
 E dth_2_652
 E dda_2_652
 E dth_2_653
 E dda_2_653
 E dth_2_654
 E dda_2_654
 E dth_2_655
 E dda_2_655
 E dth_2_656
 E dda_2_656
 E dth_2_657
 E dda_2_657
 E dth_2_658
 E dda_2_658
 E dth_2_659
 E dda_2_659
 E dth_2_660
 E dda_2_660
 E dth_2_661
 E dda_2_661
 E dth_2_662
 E dda_2_662
 E dth_2_663
 E dda_2_663
 E dth_2_664
 E dda_2_664
 E dth_2_665
 E dda_2_665
 E dth_2_666
 E dda_2_666
 E dth_2_667
 E dda_2_667
 E dth_2_668
 E dda_2_668
 E dth_2_669
 E dda_2_669
 E dth_2_670
 E dda_2_670
 E dth_2_671
 E dda_2_671
 E dth_2_672
 E dda_2_672
 E dth_2_673
 E dda_2_673
 E dth_2_674
 E dda_2_674
 E dth_2_675
 E dda_2_675
 E dth_2_676
 E dda_2_676
 E dth_2_677
 E dda_2_677
 E dth_2_678
 E dda_2_678
 E dth_2_679
 E dda_2_679
 E dth_2_680
 E dda_2_680
 E dth_2_681
 E dda_2_681
 E dth_2_682
 E dda_2_682
 E dth_2_683
 E dda_2_683
 E dth_2_684
 E dda_2_684
 E dth_2_685
 E dda_2_685
 E dth_2_686
 E dda_2_686
 E dth_2_687
 E dda_2_687
 E dth_2_688
 E dda_2_688
 E dth_2_689
 E dda_2_689
 E dth_2_690
 E dda_2_690
 E dth_2_691
 E dda_2_691
 E dth_2_692
 E dda_2_692
 E dth_2_693
 E dda_2_693
 E dth_2_694
 E dda_2_694
 E dth_2_695
 E dda_2_695
 E dth_2_696
 E dda_2_696
 E dth_2_697
 E dda_2_697
 E dth_2_698
 E dda_2_698
 E dth_2_699
 E dda_2_699
 E dth_3_1
 E dda_3_1
 E dth_3_2
 E dda_3_2
 E dth_3_3
 E dda_3_3
 E dth_3_4
 E dda_3_4
 E dth_3_5
 E dda_3_5
 E dth_3_6
 E dda_3_6
 E dth_3_7
 E dda_3_7
 E dth_3_8
 E dda_3_8
 E dth_3_9
 E dda_3_9
 E dth_3_10
 E dda_3_10
 E dth_3_11
 E dda_3_11
 E dth_3_12
 E dda_3_12
 E dth_3_13
 E dda_3_13
 E dth_3_14
 E dda_3_14
 E dth_3_15
 E dda_3_15
 E dth_3_16
 E dda_3_16
 E dth_3_17
 E dda_3_17
 E dth_3_18
 E dda_3_18
 E dth_3_19
 E dda_3_19
 E dth_3_20
 E dda_3_20
 E dth_3_21
 E dda_3_21
 E dth_3_22
 E dda_3_22
 E dth_3_23
 E dda_3_23
 E dth_3_24
 E dda_3_24
 E dth_3_25
 E dda_3_25
 E dth_3_26
 E dda_3_26
 E dth_3_27
 E dda_3_27
 E dth_3_28
 E dda_3_28
 E dth_3_29
 E dda_3_29
 E dth_3_30
 E dda_3_30
 E dth_3_31
 E dda_3_31
 E dth_3_32
 E dda_3_32
 E dth_3_33
 E dda_3_33
 E dth_3_34
 E dda_3_34
 E dth_3_35
 E dda_3_35
 E dth_3_36
 E dda_3_36
 E dth_3_37
 E dda_3_37
 E dth_3_38
 E dda_3_38
 E dth_3_39
 E dda_3_39
 E dth_3_40
 E dda_3_40
 E dth_3_41
 E dda_3_41
 E dth_3_42
 E dda_3_42
 E dth_3_43
 E dda_3_43
 E dth_3_44
 E dda_3_44
 E dth_3_45
 E dda_3_45
 E dth_3_46
 E dda_3_46
 E dth_3_47
 E dda_3_47
 E dth_3_48
 E dda_3_48
 E dth_3_49
 E dda_3_49
 E dth_3_50
 E dda_3_50
 E dth_3_51
 E dda_3_51
 E dth_3_52
 E dda_3_52
 E dth_3_53
 E dda_3_53
 E dth_3_54
 E dda_3_54
 E dth_3_55
 E dda_3_55
 E dth_3_56
 E dda_3_56
 E dth_3_57
 E dda_3_57
 E dth_3_58
 E dda_3_58
 E dth_3_59
 E dda_3_59
 E dth_3_60
 E dda_3_60
 E dth_3_61
 E dda_3_61
 E dth_3_62
 E dda_3_62
 E dth_3_63
 E dda_3_63
 E dth_3_64
 E dda_3_64
 E dth_3_65
 E dda_3_65
 E dth_3_66
 E dda_3_66
 E dth_3_67
 E dda_3_67
 E dth_3_68
 E dda_3_68
 E dth_3_69
 E dda_3_69
 E dth_3_70
 E dda_3_70
 E dth_3_71
 E dda_3_71
 E dth_3_72
 E dda_3_72
 E dth_3_73
 E dda_3_73
 E dth_3_74
 E dda_3_74
 E dth_3_75
 E dda_3_75
 E dth_3_76
 E dda_3_76
 E dth_3_77
 E dda_3_77
 E dth_3_78
 E dda_3_78
 E dth_3_79
 E dda_3_79
 E dth_3_80
 E dda_3_80
 E dth_3_81
 E dda_3_81
 E dth_3_82
 E dda_3_82
 E dth_3_83
 E dda_3_83
 E dth_3_84
 E dda_3_84
 E dth_3_85
 E dda_3_85
 E dth_3_86
 E dda_3_86
 E dth_3_87
 E dda_3_87
 E dth_3_88
 E dda_3_88
 E dth_3_89
 E dda_3_89
 E dth_3_90
 E dda_3_90
 E dth_3_91
 E dda_3_91
 E dth_3_92
 E dda_3_92
 E dth_3_93
 E dda_3_93
 E dth_3_94
 E dda_3_94
 E dth_3_95
 E dda_3_95
 E dth_3_96
 E dda_3_96
 E dth_3_97
 E dda_3_97
 E dth_3_98
 E dda_3_98
 E dth_3_99
 E dda_3_99
 E dth_3_100
 E dda_3_100
 E dth_3_101
 E dda_3_101
 E dth_3_102
 E dda_3_102
 E dth_3_103
 E dda_3_103
 E dth_3_104
 E dda_3_104
 E dth_3_105
 E dda_3_105
 E dth_3_106
 E dda_3_106
 E dth_3_107
 E dda_3_107
 E dth_3_108
 E dda_3_108
 E dth_3_109
 E dda_3_109
 E dth_3_110
 E dda_3_110
 E dth_3_111
 E dda_3_111
 E dth_3_112
 E dda_3_112
 E dth_3_113
 E dda_3_113
 E dth_3_114
 E dda_3_114
 E dth_3_115
 E dda_3_115
 E dth_3_116
 E dda_3_116
 E dth_3_117
 E dda_3_117
 E dth_3_118
 E dda_3_118
 E dth_3_119
 E dda_3_119
 E dth_3_120
 E dda_3_120
 E dth_3_121
 E dda_3_121
 E dth_3_122
 E dda_3_122
 E dth_3_123
 E dda_3_123
 E dth_3_124
 E dda_3_124
 E dth_3_125
 E dda_3_125
 E dth_3_126
 E dda_3_126
 E dth_3_127
 E dda_3_127
 E dth_3_128
 E dda_3_128
 E dth_3_129
 E dda_3_129
 E dth_3_130
 E dda_3_130
 E dth_3_131
 E dda_3_131
 E dth_3_132
 E dda_3_132
 E dth_3_133
 E dda_3_133
 E dth_3_134
 E dda_3_134
 E dth_3_135
 E dda_3_135
 E dth_3_136
 E dda_3_136
 E dth_3_137
 E dda_3_137
 E dth_3_138
 E dda_3_138
 E dth_3_139
 E dda_3_139
 E dth_3_140
 E dda_3_140
 E dth_3_141
 E dda_3_141
 E dth_3_142
 E dda_3_142
 E dth_3_143
 E dda_3_143
 E dth_3_144
 E dda_3_144
 E dth_3_145
 E dda_3_145
 E dth_3_146
 E dda_3_146
 E dth_3_147
 E dda_3_147
 E dth_3_148
 E dda_3_148
 E dth_3_149
 E dda_3_149
 E dth_3_150
 E dda_3_150
 E dth_3_151
 E dda_3_151
 E dth_3_152
 E dda_3_152
 E dth_3_153
 E dda_3_153
 E dth_3_154
 E dda_3_154
 E dth_3_155
 E dda_3_155
 E dth_3_156
 E dda_3_156
 E dth_3_157
 E dda_3_157
 E dth_3_158
 E dda_3_158
 E dth_3_159
 E dda_3_159
 E dth_3_160
 E dda_3_160
 E dth_3_161
 E dda_3_161
 E dth_3_162
 E dda_3_162
 E dth_3_163
 E dda_3_163
 E dth_3_164
 E dda_3_164
 E dth_3_165
 E dda_3_165
 E dth_3_166
 E dda_3_166
 E dth_3_167
 E dda_3_167
 E dth_3_168
 E dda_3_168
 E dth_3_169
 E dda_3_169
 E dth_3_170
 E dda_3_170
 E dth_3_171
 E dda_3_171
 E dth_3_172
 E dda_3_172
 E dth_3_173
 E dda_3_173
 E dth_3_174
 E dda_3_174
 E dth_3_175
 E dda_3_175
 E dth_3_176
 E dda_3_176
 E dth_3_177
 E dda_3_177
 E dth_3_178
 E dda_3_178
 E dth_3_179
 E dda_3_179
 E dth_3_180
 E dda_3_180
 E dth_3_181
 E dda_3_181
 E dth_3_182
 E dda_3_182
 E dth_3_183
 E dda_3_183
 E dth_3_184
 E dda_3_184
 E dth_3_185
 E dda_3_185
 E dth_3_186
 E dda_3_186
 E dth_3_187
 E dda_3_187
 E dth_3_188
 E dda_3_188
 E dth_3_189
 E dda_3_189
 E dth_3_190
 E dda_3_190
 E dth_3_191
 E dda_3_191
 E dth_3_192
 E dda_3_192
 E dth_3_193
 E dda_3_193
 E dth_3_194
 E dda_3_194
 E dth_3_195
 E dda_3_195
 E dth_3_196
 E dda_3_196
 E dth_3_197
 E dda_3_197
 E dth_3_198
 E dda_3_198
 E dth_3_199
 E dda_3_199
 E dth_3_200
 E dda_3_200
 E dth_3_201
 E dda_3_201
 E dth_3_202
 E dda_3_202
 E dth_3_203
 E dda_3_203
 E dth_3_204
 E dda_3_204
 E dth_3_205
 E dda_3_205
 E dth_3_206
 E dda_3_206
 E dth_3_207
 E dda_3_207
 E dth_3_208
 E dda_3_208
 E dth_3_209
 E dda_3_209
 E dth_3_210
 E dda_3_210
 E dth_3_211
 E dda_3_211
 E dth_3_212
 E dda_3_212
 E dth_3_213
 E dda_3_213
 E dth_3_214
 E dda_3_214
 E dth_3_215
 E dda_3_215
 E dth_3_216
 E dda_3_216
 E dth_3_217
 E dda_3_217
 E dth_3_218
 E dda_3_218
 E dth_3_219
 E dda_3_219
 E dth_3_220
 E dda_3_220
 E dth_3_221
 E dda_3_221
 E dth_3_222
 E dda_3_222
 E dth_3_223
 E dda_3_223
 E dth_3_224
 E dda_3_224
 E dth_3_225
 E dda_3_225
 E dth_3_226
 E dda_3_226
 E dth_3_227
 E dda_3_227
 E dth_3_228
 E dda_3_228
 E dth_3_229
 E dda_3_229
 E dth_3_230
 E dda_3_230
 E dth_3_231
 E dda_3_231
 E dth_3_232
 E dda_3_232
 E dth_3_233
 E dda_3_233
 E dth_3_234
 E dda_3_234
 E dth_3_235
 E dda_3_235
 E dth_3_236
 E dda_3_236
 E dth_3_237
 E dda_3_237
 E dth_3_238
 E dda_3_238
 E dth_3_239
 E dda_3_239
 E dth_3_240
 E dda_3_240
 E dth_3_241
 E dda_3_241
 E dth_3_242
 E dda_3_242
 E dth_3_243
 E dda_3_243
 E dth_3_244
 E dda_3_244
 E dth_3_245
 E dda_3_245
 E dth_3_246
 E dda_3_246
 E dth_3_247
 E dda_3_247
 E dth_3_248
 E dda_3_248
 E dth_3_249
 E dda_3_249
 E dth_3_250
 E dda_3_250
 E dth_3_251
 E dda_3_251
 E dth_3_252
 E dda_3_252
 E dth_3_253
 E dda_3_253
 E dth_3_254
 E dda_3_254
 E dth_3_255
 E dda_3_255
 E dth_3_256
 E dda_3_256
 E dth_3_257
 E dda_3_257
 E dth_3_258
 E dda_3_258
 E dth_3_259
 E dda_3_259
 E dth_3_260
 E dda_3_260
 E dth_3_261
 E dda_3_261
 E dth_3_262
 E dda_3_262
 E dth_3_263
 E dda_3_263
 E dth_3_264
 E dda_3_264
 E dth_3_265
 E dda_3_265
 E dth_3_266
 E dda_3_266
 E dth_3_267
 E dda_3_267
 E dth_3_268
 E dda_3_268
 E dth_3_269
 E dda_3_269
 E dth_3_270
 E dda_3_270
 E dth_3_271
 E dda_3_271
 E dth_3_272
 E dda_3_272
 E dth_3_273
 E dda_3_273
 E dth_3_274
 E dda_3_274
 E dth_3_275
 E dda_3_275
 E dth_3_276
 E dda_3_276
 E dth_3_277
 E dda_3_277
 E dth_3_278
 E dda_3_278
 E dth_3_279
 E dda_3_279
 E dth_3_280
 E dda_3_280
 E dth_3_281
 E dda_3_281
 E dth_3_282
 E dda_3_282
 E dth_3_283
 E dda_3_283
 E dth_3_284
 E dda_3_284
 E dth_3_285
 E dda_3_285
 E dth_3_286
 E dda_3_286
 E dth_3_287
 E dda_3_287
 E dth_3_288
 E dda_3_288
 E dth_3_289
 E dda_3_289
 E dth_3_290
 E dda_3_290
 E dth_3_291
 E dda_3_291
 E dth_3_292
 E dda_3_292
 E dth_3_293
 E dda_3_293
 E dth_3_294
 E dda_3_294
 E dth_3_295
 E dda_3_295
 E dth_3_296
 E dda_3_296
 E dth_3_297
 E dda_3_297
 E dth_3_298
 E dda_3_298
 E dth_3_299
 E dda_3_299
 E dth_3_300
 E dda_3_300
 E dth_3_301
 E dda_3_301
 E dth_3_302
 E dda_3_302
 E dth_3_303
 E dda_3_303
 E dth_3_304
 E dda_3_304
 E dth_3_305
 E dda_3_305
 E dth_3_306
 E dda_3_306
 E dth_3_307
 E dda_3_307
 E dth_3_308
 E dda_3_308
 E dth_3_309
 E dda_3_309
 E dth_3_310
 E dda_3_310
 E dth_3_311
 E dda_3_311
 E dth_3_312
 E dda_3_312
 E dth_3_313
 E dda_3_313
 E dth_3_314
 E dda_3_314
 E dth_3_315
 E dda_3_315
 E dth_3_316
 E dda_3_316
 E dth_3_317
 E dda_3_317
 E dth_3_318
 E dda_3_318
 E dth_3_319
 E dda_3_319
 E dth_3_320
 E dda_3_320
 E dth_3_321
 E dda_3_321
 E dth_3_322
 E dda_3_322
 E dth_3_323
 E dda_3_323
 E dth_3_324
 E dda_3_324
 E dth_3_325
 E dda_3_325
 E dth_3_326
 E dda_3_326
 E dth_3_327
 E dda_3_327
 E dth_3_328
 E dda_3_328
 E dth_3_329
 E dda_3_329
 E dth_3_330
 E dda_3_330
 E dth_3_331
 E dda_3_331
 E dth_3_332
 E dda_3_332
 E dth_3_333
 E dda_3_333
 E dth_3_334
 E dda_3_334
 E dth_3_335
 E dda_3_335
 E dth_3_336
 E dda_3_336
 E dth_3_337
 E dda_3_337
 E dth_3_338
 E dda_3_338
 E dth_3_339
 E dda_3_339
 E dth_3_340
 E dda_3_340
 E dth_3_341
 E dda_3_341
 E dth_3_342
 E dda_3_342
 E dth_3_343
 E dda_3_343
 E dth_3_344
 E dda_3_344
 E dth_3_345
 E dda_3_345
 E dth_3_346
 E dda_3_346
 E dth_3_347
 E dda_3_347
 E dth_3_348
 E dda_3_348
 E dth_3_349
 E dda_3_349
 E dth_3_350
 E dda_3_350
 E dth_3_351
 E dda_3_351
 E dth_3_352
 E dda_3_352
 E dth_3_353
 E dda_3_353
 E dth_3_354
 E dda_3_354
 E dth_3_355
 E dda_3_355
 E dth_3_356
 E dda_3_356
 E dth_3_357
 E dda_3_357
 E dth_3_358
 E dda_3_358
 E dth_3_359
 E dda_3_359
 E dth_3_360
 E dda_3_360
 E dth_3_361
 E dda_3_361
 E dth_3_362
 E dda_3_362
 E dth_3_363
 E dda_3_363
 E dth_3_364
 E dda_3_364
 E dth_3_365
 E dda_3_365
 E dth_3_366
 E dda_3_366
 E dth_3_367
 E dda_3_367
 E dth_3_368
 E dda_3_368
 E dth_3_369
 E dda_3_369
 E dth_3_370
 E dda_3_370
 E dth_3_371
 E dda_3_371
 E dth_3_372
 E dda_3_372
 E dth_3_373
 E dda_3_373
 E dth_3_374
 E dda_3_374
 E dth_3_375
 E dda_3_375
 E dth_3_376
 E dda_3_376
 E dth_3_377
 E dda_3_377
 E dth_3_378
 E dda_3_378
 E dth_3_379
 E dda_3_379
 E dth_3_380
 E dda_3_380
 E dth_3_381
 E dda_3_381
 E dth_3_382
 E dda_3_382
 E dth_3_383
 E dda_3_383
 E dth_3_384
 E dda_3_384
 E dth_3_385
 E dda_3_385
 E dth_3_386
 E dda_3_386
 E dth_3_387
 E dda_3_387
 E dth_3_388
 E dda_3_388
 E dth_3_389
 E dda_3_389
 E dth_3_390
 E dda_3_390
 E dth_3_391
 E dda_3_391
 E dth_3_392
 E dda_3_392
 E dth_3_393
 E dda_3_393
 E dth_3_394
 E dda_3_394
 E dth_3_395
 E dda_3_395
 E dth_3_396
 E dda_3_396
 E dth_3_397
 E dda_3_397
 E dth_3_398
 E dda_3_398
 E dth_3_399
 E dda_3_399
 E dth_3_400
 E dda_3_400
 E dth_3_401
 E dda_3_401
 E dth_3_402
 E dda_3_402
 E dth_3_403
 E dda_3_403
 E dth_3_404
 E dda_3_404
 E dth_3_405
 E dda_3_405
 E dth_3_406
 E dda_3_406
 E dth_3_407
 E dda_3_407
 E dth_3_408
 E dda_3_408
 E dth_3_409
 E dda_3_409
 E dth_3_410
 E dda_3_410
 E dth_3_411
 E dda_3_411
 E dth_3_412
 E dda_3_412
 E dth_3_413
 E dda_3_413
 E dth_3_414
 E dda_3_414
 E dth_3_415
 E dda_3_415
 E dth_3_416
 E dda_3_416
 E dth_3_417
 E dda_3_417
 E dth_3_418
 E dda_3_418
 E dth_3_419
 E dda_3_419
 E dth_3_420
 E dda_3_420
 E dth_3_421
 E dda_3_421
 E dth_3_422
 E dda_3_422
 E dth_3_423
 E dda_3_423
 E dth_3_424
 E dda_3_424
 E dth_3_425
 E dda_3_425
 E dth_3_426
 E dda_3_426
 E dth_3_427
 E dda_3_427
 E dth_3_428
 E dda_3_428
 E dth_3_429
 E dda_3_429
 E dth_3_430
 E dda_3_430
 E dth_3_431
 E dda_3_431
 E dth_3_432
 E dda_3_432
 E dth_3_433
 E dda_3_433
 E dth_3_434
 E dda_3_434
 E dth_3_435
 E dda_3_435
 E dth_3_436
 E dda_3_436
 E dth_3_437
 E dda_3_437
 E dth_3_438
 E dda_3_438
 E dth_3_439
 E dda_3_439
 E dth_3_440
 E dda_3_440
 E dth_3_441
 E dda_3_441
 E dth_3_442
 E dda_3_442
 E dth_3_443
 E dda_3_443
 E dth_3_444
 E dda_3_444
 E dth_3_445
 E dda_3_445
 E dth_3_446
 E dda_3_446
 E dth_3_447
 E dda_3_447
 E dth_3_448
 E dda_3_448
 E dth_3_449
 E dda_3_449
 E dth_3_450
 E dda_3_450
 E dth_3_451
 E dda_3_451
 E dth_3_452
 E dda_3_452
 E dth_3_453
 E dda_3_453
 E dth_3_454
 E dda_3_454
 E dth_3_455
 E dda_3_455
 E dth_3_456
 E dda_3_456
 E dth_3_457
 E dda_3_457
 E dth_3_458
 E dda_3_458
 E dth_3_459
 E dda_3_459
 E dth_3_460
 E dda_3_460
 E dth_3_461
 E dda_3_461
 E dth_3_462
 E dda_3_462
 E dth_3_463
 E dda_3_463
 E dth_3_464
 E dda_3_464
 E dth_3_465
 E dda_3_465
 E dth_3_466
 E dda_3_466
 E dth_3_467
 E dda_3_467
 E dth_3_468
 E dda_3_468
 E dth_3_469
 E dda_3_469
 E dth_3_470
 E dda_3_470
 E dth_3_471
 E dda_3_471
 E dth_3_472
 E dda_3_472
 E dth_3_473
 E dda_3_473
 E dth_3_474
 E dda_3_474
 E dth_3_475
 E dda_3_475
 E dth_3_476
 E dda_3_476
 E dth_3_477
 E dda_3_477
 E dth_3_478
 E dda_3_478
 E dth_3_479
 E dda_3_479
 E dth_3_480
 E dda_3_480
 E dth_3_481
 E dda_3_481
 E dth_3_482
 E dda_3_482
 E dth_3_483
 E dda_3_483
 E dth_3_484
 E dda_3_484
 E dth_3_485
 E dda_3_485
 E dth_3_486
 E dda_3_486
 E dth_3_487
 E dda_3_487
 E dth_3_488
 E dda_3_488
 E dth_3_489
 E dda_3_489
 E dth_3_490
 E dda_3_490
 E dth_3_491
 E dda_3_491
 E dth_3_492
 E dda_3_492
 E dth_3_493
 E dda_3_493
 E dth_3_494
 E dda_3_494
 E dth_3_495
 E dda_3_495
 E dth_3_496
 E dda_3_496
 E dth_3_497
 E dda_3_497
 E dth_3_498
 E dda_3_498
 E dth_3_499
 E dda_3_499
 E dth_3_500
 E dda_3_500
 E dth_3_501
 E dda_3_501
 E dth_3_502
 E dda_3_502
 E dth_3_503
 E dda_3_503
 E dth_3_504
 E dda_3_504
 E dth_3_505
 E dda_3_505
 E dth_3_506
 E dda_3_506
 E dth_3_507
 E dda_3_507
 E dth_3_508
 E dda_3_508
 E dth_3_509
 E dda_3_509
 E dth_3_510
 E dda_3_510
 E dth_3_511
 E dda_3_511
 E dth_3_512
 E dda_3_512
 E dth_3_513
 E dda_3_513
 E dth_3_514
 E dda_3_514
 E dth_3_515
 E dda_3_515
 E dth_3_516
 E dda_3_516
 E dth_3_517
 E dda_3_517
 E dth_3_518
 E dda_3_518
 E dth_3_519
 E dda_3_519
 E dth_3_520
 E dda_3_520
 E dth_3_521
 E dda_3_521
 E dth_3_522
 E dda_3_522
 E dth_3_523
 E dda_3_523
 E dth_3_524
 E dda_3_524
 E dth_3_525
 E dda_3_525
 E dth_3_526
 E dda_3_526
 E dth_3_527
 E dda_3_527
 E dth_3_528
 E dda_3_528
 E dth_3_529
 E dda_3_529
 E dth_3_530
 E dda_3_530
 E dth_3_531
 E dda_3_531
 E dth_3_532
 E dda_3_532
 E dth_3_533
 E dda_3_533
 E dth_3_534
 E dda_3_534
 E dth_3_535
 E dda_3_535
 E dth_3_536
 E dda_3_536
 E dth_3_537
 E dda_3_537
 E dth_3_538
 E dda_3_538
 E dth_3_539
 E dda_3_539
 E dth_3_540
 E dda_3_540
 E dth_3_541
 E dda_3_541
 E dth_3_542
 E dda_3_542
 E dth_3_543
 E dda_3_543
 E dth_3_544
 E dda_3_544
 E dth_3_545
 E dda_3_545
 E dth_3_546
 E dda_3_546
 E dth_3_547
 E dda_3_547
 E dth_3_548
 E dda_3_548
 E dth_3_549
 E dda_3_549
 E dth_3_550
 E dda_3_550
 E dth_3_551
 E dda_3_551
 E dth_3_552
 E dda_3_552
 E dth_3_553
 E dda_3_553
 E dth_3_554
 E dda_3_554
 E dth_3_555
 E dda_3_555
 E dth_3_556
 E dda_3_556
 E dth_3_557
 E dda_3_557
 E dth_3_558
 E dda_3_558
 E dth_3_559
 E dda_3_559
 E dth_3_560
 E dda_3_560
 E dth_3_561
 E dda_3_561
 E dth_3_562
 E dda_3_562
 E dth_3_563
 E dda_3_563
 E dth_3_564
 E dda_3_564
 E dth_3_565
 E dda_3_565
 E dth_3_566
 E dda_3_566
 E dth_3_567
 E dda_3_567
 E dth_3_568
 E dda_3_568
 E dth_3_569
 E dda_3_569
 E dth_3_570
 E dda_3_570
 E dth_3_571
 E dda_3_571
 E dth_3_572
 E dda_3_572
 E dth_3_573
 E dda_3_573
 E dth_3_574
 E dda_3_574
 E dth_3_575
 E dda_3_575
 E dth_3_576
 E dda_3_576
 E dth_3_577
 E dda_3_577
 E dth_3_578
 E dda_3_578
 E dth_3_579
 E dda_3_579
 E dth_3_580
 E dda_3_580
 E dth_3_581
 E dda_3_581
 E dth_3_582
 E dda_3_582
 E dth_3_583
 E dda_3_583
 E dth_3_584
 E dda_3_584
 E dth_3_585
 E dda_3_585
 E dth_3_586
 E dda_3_586
 E dth_3_587
 E dda_3_587
 E dth_3_588
 E dda_3_588
 E dth_3_589
 E dda_3_589
 E dth_3_590
 E dda_3_590
 E dth_3_591
 E dda_3_591
 E dth_3_592
 E dda_3_592
 E dth_3_593
 E dda_3_593
 E dth_3_594
 E dda_3_594
 E dth_3_595
 E dda_3_595
 E dth_3_596
 E dda_3_596
 E dth_3_597
 E dda_3_597
 E dth_3_598
 E dda_3_598
 E dth_3_599
 E dda_3_599
 E dth_3_600
 E dda_3_600
 E dth_3_601
 E dda_3_601
 E dth_3_602
 E dda_3_602
 E dth_3_603
 E dda_3_603
 E dth_3_604
 E dda_3_604
 E dth_3_605
 E dda_3_605
 E dth_3_606
 E dda_3_606
 E dth_3_607
 E dda_3_607
 E dth_3_608
 E dda_3_608
 E dth_3_609
 E dda_3_609
 E dth_3_610
 E dda_3_610
 E dth_3_611
 E dda_3_611
 E dth_3_612
 E dda_3_612
 E dth_3_613
 E dda_3_613
 E dth_3_614
 E dda_3_614
 E dth_3_615
 E dda_3_615
 E dth_3_616
 E dda_3_616
 E dth_3_617
 E dda_3_617
 E dth_3_618
 E dda_3_618
 E dth_3_619
 E dda_3_619
 E dth_3_620
 E dda_3_620
 E dth_3_621
 E dda_3_621
 E dth_3_622
 E dda_3_622
 E dth_3_623
 E dda_3_623
 E dth_3_624
 E dda_3_624
 E dth_3_625
 E dda_3_625
 E dth_3_626
 E dda_3_626
 E dth_3_627
 E dda_3_627
 E dth_3_628
 E dda_3_628
 E dth_3_629
 E dda_3_629
 E dth_3_630
 E dda_3_630
 E dth_3_631
 E dda_3_631
 E dth_3_632
 E dda_3_632
 E dth_3_633
 E dda_3_633
 E dth_3_634
 E dda_3_634
 E dth_3_635
 E dda_3_635
 E dth_3_636
 E dda_3_636
 E dth_3_637
 E dda_3_637
 E dth_3_638
 E dda_3_638
 E dth_3_639
 E dda_3_639
 E dth_3_640
 E dda_3_640
 E dth_3_641
 E dda_3_641
 E dth_3_642
 E dda_3_642
 E dth_3_643
 E dda_3_643
 E dth_3_644
 E dda_3_644
 E dth_3_645
 E dda_3_645
 E dth_3_646
 E dda_3_646
 E dth_3_647
 E dda_3_647
 E dth_3_648
 E dda_3_648
 E dth_3_649
 E dda_3_649
 E dth_3_650
 E dda_3_650
 E dth_3_651
 E dda_3_651
 E dth_3_652
 E dda_3_652
 E dth_3_653
 E dda_3_653
 E dth_3_654
 E dda_3_654
 E dth_3_655
 E dda_3_655
 E dth_3_656
 E dda_3_656
 E dth_3_657
 E dda_3_657
 E dth_3_658
 E dda_3_658
 E dth_3_659
 E dda_3_659
 E dth_3_660
 E dda_3_660
 E dth_3_661
 E dda_3_661
 E dth_3_662
 E dda_3_662
 E dth_3_663
 E dda_3_663
 E dth_3_664
 E dda_3_664
 E dth_3_665
 E dda_3_665
 E dth_3_666
 E dda_3_666
 E dth_3_667
 E dda_3_667
 E dth_3_668
 E dda_3_668
 E dth_3_669
 E dda_3_669
 E dth_3_670
 E dda_3_670
 E dth_3_671
 E dda_3_671
 E dth_3_672
 E dda_3_672
 E dth_3_673
 E dda_3_673
 E dth_3_674
 E dda_3_674
 E dth_3_675
 E dda_3_675
 E dth_3_676
 E dda_3_676
 E dth_3_677
 E dda_3_677
 E dth_3_678
 E dda_3_678
 E dth_3_679
 E dda_3_679
 E dth_3_680
 E dda_3_680
 E dth_3_681
 E dda_3_681
 E dth_3_682
 E dda_3_682
 E dth_3_683
 E dda_3_683
 E dth_3_684
 E dda_3_684
 E dth_3_685
 E dda_3_685
 E dth_3_686
 E dda_3_686
 E dth_3_687
 E dda_3_687
 E dth_3_688
 E dda_3_688
 E dth_3_689
 E dda_3_689
 E dth_3_690
 E dda_3_690
 E dth_3_691
 E dda_3_691
 E dth_3_692
 E dda_3_692
 E dth_3_693
 E dda_3_693
 E dth_3_694
 E dda_3_694
 E dth_3_695
 E dda_3_695
 E dth_3_696
 E dda_3_696
 E dth_3_697
 E dda_3_697
 E dth_3_698
 E dda_3_698
 E dth_3_699
 E dda_3_699
 L absp_2_2
 L absm_2_2
 L absp_2_3
 L absm_2_3
 L absp_2_4
 L absm_2_4
 L absp_2_5
 L absm_2_5
 L absp_2_6
 L absm_2_6
 L absp_2_7
 L absm_2_7
 L absp_2_8
 L absm_2_8
 L absp_2_9
 L absm_2_9
 L absp_2_10
 L absm_2_10
 L absp_2_11
 L absm_2_11
 L absp_2_12
 L absm_2_12
 L absp_2_13
 L absm_2_13
 L absp_2_14
 L absm_2_14
 L absp_2_15
 L absm_2_15
 L absp_2_16
 L absm_2_16
 L absp_2_17
 L absm_2_17
 L absp_2_18
 L absm_2_18
 L absp_2_19
 L absm_2_19
 L absp_2_20
 L absm_2_20
 L absp_2_21
 L absm_2_21
 L absp_2_22
 L absm_2_22
 L absp_2_23
 L absm_2_23
 L absp_2_24
 L absm_2_24
 L absp_2_25
 L absm_2_25
 L absp_2_26
 L absm_2_26
 L absp_2_27
 L absm_2_27
 L absp_2_28
 L absm_2_28
 L absp_2_29
 L absm_2_29
 L absp_2_30
 L absm_2_30
 L absp_2_31
 L absm_2_31
 L absp_2_32
 L absm_2_32
 L absp_2_33
 L absm_2_33
 L absp_2_34
 L absm_2_34
 L absp_2_35
 L absm_2_35
 L absp_2_36
 L absm_2_36
 L absp_2_37
 L absm_2_37
 L absp_2_38
 L absm_2_38
 L absp_2_39
 L absm_2_39
 L absp_2_40
 L absm_2_40
 L absp_2_41
 L absm_2_41
 L absp_2_42
 L absm_2_42
 L absp_2_43
 L absm_2_43
 L absp_2_44
 L absm_2_44
 L absp_2_45
 L absm_2_45
 L absp_2_46
 L absm_2_46
 L absp_2_47
 L absm_2_47
 L absp_2_48
 L absm_2_48
 L absp_2_49
 L absm_2_49
 L absp_2_50
 L absm_2_50
 L absp_2_51
 L absm_2_51
 L absp_2_52
 L absm_2_52
 L absp_2_53
 L absm_2_53
 L absp_2_54
 L absm_2_54
 L absp_2_55
 L absm_2_55
 L absp_2_56
 L absm_2_56
 L absp_2_57
 L absm_2_57
 L absp_2_58
 L absm_2_58
 L absp_2_59
 L absm_2_59
 L absp_2_60
 L absm_2_60
 L absp_2_61
 L absm_2_61
 L absp_2_62
 L absm_2_62
 L absp_2_63
 L absm_2_63
 L absp_2_64
 L absm_2_64
 L absp_2_65
 L absm_2_65
 L absp_2_66
 L absm_2_66
 L absp_2_67
 L absm_2_67
 L absp_2_68
 L absm_2_68
 L absp_2_69
 L absm_2_69
 L absp_2_70
 L absm_2_70
 L absp_2_71
 L absm_2_71
 L absp_2_72
 L absm_2_72
 L absp_2_73
 L absm_2_73
 L absp_2_74
 L absm_2_74
 L absp_2_75
 L absm_2_75
 L absp_2_76
 L absm_2_76
 L absp_2_77
 L absm_2_77
 L absp_2_78
 L absm_2_78
 L absp_2_79
 L absm_2_79
 L absp_2_80
 L absm_2_80
 L absp_2_81
 L absm_2_81
 L absp_2_82
 L absm_2_82
 L absp_2_83
 L absm_2_83
 L absp_2_84
 L absm_2_84
 L absp_2_85
 L absm_2_85
 L absp_2_86
 L absm_2_86
 L absp_2_87
 L absm_2_87
 L absp_2_88
 L absm_2_88
 L absp_2_89
 L absm_2_89
 L absp_2_90
 L absm_2_90
 L absp_2_91
 L absm_2_91
 L absp_2_92
 L absm_2_92
 L absp_2_93
 L absm_2_93
 L absp_2_94
 L absm_2_94
 L absp_2_95
 L absm_2_95
 L absp_2_96
 L absm_2_96
 L absp_2_97
 L absm_2_97
 L absp_2_98
 L absm_2_98
 L absp_2_99
 L absm_2_99
 L absp_2_100
 L absm_2_100
 L absp_2_101
 L absm_2_101
 L absp_2_102
 L absm_2_102
 L absp_2_103
 L absm_2_103
 L absp_2_104
 L absm_2_104
 L absp_2_105
 L absm_2_105
 L absp_2_106
 L absm_2_106
 L absp_2_107
 L absm_2_107
 L absp_2_108
 L absm_2_108
 L absp_2_109
 L absm_2_109
 L absp_2_110
 L absm_2_110
 L absp_2_111
 L absm_2_111
 L absp_2_112
 L absm_2_112
 L absp_2_113
 L absm_2_113
 L absp_2_114
 L absm_2_114
 L absp_2_115
 L absm_2_115
 L absp_2_116
 L absm_2_116
 L absp_2_117
 L absm_2_117
 L absp_2_118
 L absm_2_118
 L absp_2_119
 L absm_2_119
 L absp_2_120
 L absm_2_120
 L absp_2_121
 L absm_2_121
 L absp_2_122
 L absm_2_122
 L absp_2_123
 L absm_2_123
 L absp_2_124
 L absm_2_124
 L absp_2_125
 L absm_2_125
 L absp_2_126
 L absm_2_126
 L absp_2_127
 L absm_2_127
 L absp_2_128
 L absm_2_128
 L absp_2_129
 L absm_2_129
 L absp_2_130
 L absm_2_130
 L absp_2_131
 L absm_2_131
 L absp_2_132
 L absm_2_132
 L absp_2_133
 L absm_2_133
 L absp_2_134
 L absm_2_134
 L absp_2_135
 L absm_2_135
 L absp_2_136
 L absm_2_136
 L absp_2_137
 L absm_2_137
 L absp_2_138
 L absm_2_138
 L absp_2_139
 L absm_2_139
 L absp_2_140
 L absm_2_140
 L absp_2_141
 L absm_2_141
 L absp_2_142
 L absm_2_142
 L absp_2_143
 L absm_2_143
 L absp_2_144
 L absm_2_144
 L absp_2_145
 L absm_2_145
 L absp_2_146
 L absm_2_146
 L absp_2_147
 L absm_2_147
 L absp_2_148
 L absm_2_148
 L absp_2_149
 L absm_2_149
 L absp_2_150
 L absm_2_150
 L absp_2_151
 L absm_2_151
 L absp_2_152
 L absm_2_152
 L absp_2_153
 L absm_2_153
 L absp_2_154
 L absm_2_154
 L absp_2_155
 L absm_2_155
 L absp_2_156
 L absm_2_156
 L absp_2_157
 L absm_2_157
 L absp_2_158
 L absm_2_158
 L absp_2_159
 L absm_2_159
 L absp_2_160
 L absm_2_160
 L absp_2_161
 L absm_2_161
 L absp_2_162
 L absm_2_162
 L absp_2_163
 L absm_2_163
 L absp_2_164
 L absm_2_164
 L absp_2_165
 L absm_2_165
 L absp_2_166
 L absm_2_166
 L absp_2_167
 L absm_2_167
 L absp_2_168
 L absm_2_168
 L absp_2_169
 L absm_2_169
 L absp_2_170
 L absm_2_170
 L absp_2_171
 L absm_2_171
 L absp_2_172
 L absm_2_172
 L absp_2_173
 L absm_2_173
 L absp_2_174
 L absm_2_174
 L absp_2_175
 L absm_2_175
 L absp_2_176
 L absm_2_176
 L absp_2_177
 L absm_2_177
 L absp_2_178
 L absm_2_178
 L absp_2_179
 L absm_2_179
 L absp_2_180
 L absm_2_180
 L absp_2_181
 L absm_2_181
 L absp_2_182
 L absm_2_182
 L absp_2_183
 L absm_2_183
 L absp_2_184
 L absm_2_184
 L absp_2_185
 L absm_2_185
 L absp_2_186
 L absm_2_186
 L absp_2_187
 L absm_2_187
 L absp_2_188
 L absm_2_188
 L absp_2_189
 L absm_2_189
 L absp_2_190
 L absm_2_190
 L absp_2_191
 L absm_2_191
 L absp_2_192
 L absm_2_192
 L absp_2_193
 L absm_2_193
 L absp_2_194
 L absm_2_194
 L absp_2_195
 L absm_2_195
 L absp_2_196
 L absm_2_196
 L absp_2_197
 L absm_2_197
 L absp_2_198
 L absm_2_198
 L absp_2_199
 L absm_2_199
 L absp_2_200
 L absm_2_200
 L absp_2_201
 L absm_2_201
 L absp_2_202
 L absm_2_202
 L absp_2_203
 L absm_2_203
 L absp_2_204
 L absm_2_204
 L absp_2_205
 L absm_2_205
 L absp_2_206
 L absm_2_206
 L absp_2_207
 L absm_2_207
 L absp_2_208
 L absm_2_208
 L absp_2_209
 L absm_2_209
 L absp_2_210
 L absm_2_210
 L absp_2_211
 L absm_2_211
 L absp_2_212
 L absm_2_212
 L absp_2_213
 L absm_2_213
 L absp_2_214
 L absm_2_214
 L absp_2_215
 L absm_2_215
 L absp_2_216
 L absm_2_216
 L absp_2_217
 L absm_2_217
 L absp_2_218
 L absm_2_218
 L absp_2_219
 L absm_2_219
 L absp_2_220
 L absm_2_220
 L absp_2_221
 L absm_2_221
 L absp_2_222
 L absm_2_222
 L absp_2_223
 L absm_2_223
 L absp_2_224
 L absm_2_224
 L absp_2_225
 L absm_2_225
 L absp_2_226
 L absm_2_226
 L absp_2_227
 L absm_2_227
 L absp_2_228
 L absm_2_228
 L absp_2_229
 L absm_2_229
 L absp_2_230
 L absm_2_230
 L absp_2_231
 L absm_2_231
 L absp_2_232
 L absm_2_232
 L absp_2_233
 L absm_2_233
 L absp_2_234
 L absm_2_234
 L absp_2_235
 L absm_2_235
 L absp_2_236
 L absm_2_236
 L absp_2_237
 L absm_2_237
 L absp_2_238
 L absm_2_238
 L absp_2_239
 L absm_2_239
 L absp_2_240
 L absm_2_240
 L absp_2_241
 L absm_2_241
 L absp_2_242
 L absm_2_242
 L absp_2_243
 L absm_2_243
 L absp_2_244
 L absm_2_244
 L absp_2_245
 L absm_2_245
 L absp_2_246
 L absm_2_246
 L absp_2_247
 L absm_2_247
 L absp_2_248
 L absm_2_248
 L absp_2_249
 L absm_2_249
 L absp_2_250
 L absm_2_250
 L absp_2_251
 L absm_2_251
 L absp_2_252
 L absm_2_252
 L absp_2_253
 L absm_2_253
 L absp_2_254
 L absm_2_254
 L absp_2_255
 L absm_2_255
 L absp_2_256
 L absm_2_256
 L absp_2_257
 L absm_2_257
 L absp_2_258
 L absm_2_258
 L absp_2_259
 L absm_2_259
 L absp_2_260
 L absm_2_260
 L absp_2_261
 L absm_2_261
 L absp_2_262
 L absm_2_262
 L absp_2_263
 L absm_2_263
 L absp_2_264
 L absm_2_264
 L absp_2_265
 L absm_2_265
 L absp_2_266
 L absm_2_266
 L absp_2_267
 L absm_2_267
 L absp_2_268
 L absm_2_268
 L absp_2_269
 L absm_2_269
 L absp_2_270
 L absm_2_270
 L absp_2_271
 L absm_2_271
 L absp_2_272
 L absm_2_272
 L absp_2_273
 L absm_2_273
 L absp_2_274
 L absm_2_274
 L absp_2_275
 L absm_2_275
 L absp_2_276
 L absm_2_276
 L absp_2_277
 L absm_2_277
 L absp_2_278
 L absm_2_278
 L absp_2_279
 L absm_2_279
 L absp_2_280
 L absm_2_280
 L absp_2_281
 L absm_2_281
 L absp_2_282
 L absm_2_282
 L absp_2_283
 L absm_2_283
 L absp_2_284
 L absm_2_284
 L absp_2_285
 L absm_2_285
 L absp_2_286
 L absm_2_286
 L absp_2_287
 L absm_2_287
 L absp_2_288
 L absm_2_288
 L absp_2_289
 L absm_2_289
 L absp_2_290
 L absm_2_290
 L absp_2_291
 L absm_2_291
 L absp_2_292
 L absm_2_292
 L absp_2_293
 L absm_2_293
 L absp_2_294
 L absm_2_294
 L absp_2_295
 L absm_2_295
 L absp_2_296
 L absm_2_296
 L absp_2_297
 L absm_2_297
 L absp_2_298
 L absm_2_298
 L absp_2_299
 L absm_2_299
 L absp_2_300
 L absm_2_300
 L absp_2_301
 L absm_2_301
 L absp_2_302
 L absm_2_302
 L absp_2_303
 L absm_2_303
 L absp_2_304
 L absm_2_304
 L absp_2_305
 L absm_2_305
 L absp_2_306
 L absm_2_306
 L absp_2_307
 L absm_2_307
 L absp_2_308
 L absm_2_308
 L absp_2_309
 L absm_2_309
 L absp_2_310
 L absm_2_310
 L absp_2_311
 L absm_2_311
 L absp_2_312
 L absm_2_312
 L absp_2_313
 L absm_2_313
 L absp_2_314
 L absm_2_314
 L absp_2_315
 L absm_2_315
 L absp_2_316
 L absm_2_316
 L absp_2_317
 L absm_2_317
 L absp_2_318
 L absm_2_318
 L absp_2_319
 L absm_2_319
 L absp_2_320
 L absm_2_320
 L absp_2_321
 L absm_2_321
 L absp_2_322
 L absm_2_322
 L absp_2_323
 L absm_2_323
 L absp_2_324
 L absm_2_324
 L absp_2_325
 L absm_2_325
 L absp_2_326
 L absm_2_326
 L absp_2_327
 L absm_2_327
 L absp_2_328
 L absm_2_328
 L absp_2_329
 L absm_2_329
 L absp_2_330
 L absm_2_330
 L absp_2_331
 L absm_2_331
 L absp_2_332
 L absm_2_332
 L absp_2_333
 L absm_2_333
 L absp_2_334
 L absm_2_334
 L absp_2_335
 L absm_2_335
 L absp_2_336
 L absm_2_336
 L absp_2_337
 L absm_2_337
 L absp_2_338
 L absm_2_338
 L absp_2_339
 L absm_2_339
 L absp_2_340
 L absm_2_340
 L absp_2_341
 L absm_2_341
 L absp_2_342
 L absm_2_342
 L absp_2_343
 L absm_2_343
 L absp_2_344
 L absm_2_344
 L absp_2_345
 L absm_2_345
 L absp_2_346
 L absm_2_346
 L absp_2_347
 L absm_2_347
 L absp_2_348
 L absm_2_348
 L absp_2_349
 L absm_2_349
 L absp_2_350
 L absm_2_350
 L absp_2_351
 L absm_2_351
 L absp_2_352
 L absm_2_352
 L absp_2_353
 L absm_2_353
 L absp_2_354
 L absm_2_354
 L absp_2_355
 L absm_2_355
 L absp_2_356
 L absm_2_356
 L absp_2_357
 L absm_2_357
 L absp_2_358
 L absm_2_358
 L absp_2_359
 L absm_2_359
 L absp_2_360
 L absm_2_360
 L absp_2_361
 L absm_2_361
 L absp_2_362
 L absm_2_362
 L absp_2_363
 L absm_2_363
 L absp_2_364
 L absm_2_364
 L absp_2_365
 L absm_2_365
 L absp_2_366
 L absm_2_366
 L absp_2_367
 L absm_2_367
 L absp_2_368
 L absm_2_368
 L absp_2_369
 L absm_2_369
 L absp_2_370
 L absm_2_370
 L absp_2_371
 L absm_2_371
 L absp_2_372
 L absm_2_372
 L absp_2_373
 L absm_2_373
 L absp_2_374
 L absm_2_374
 L absp_2_375
 L absm_2_375
 L absp_2_376
 L absm_2_376
 L absp_2_377
 L absm_2_377
 L absp_2_378
 L absm_2_378
 L absp_2_379
 L absm_2_379
 L absp_2_380
 L absm_2_380
 L absp_2_381
 L absm_2_381
 L absp_2_382
 L absm_2_382
 L absp_2_383
 L absm_2_383
 L absp_2_384
 L absm_2_384
 L absp_2_385
 L absm_2_385
 L absp_2_386
 L absm_2_386
 L absp_2_387
 L absm_2_387
 L absp_2_388
 L absm_2_388
 L absp_2_389
 L absm_2_389
 L absp_2_390
 L absm_2_390
 L absp_2_391
 L absm_2_391
 L absp_2_392
 L absm_2_392
 L absp_2_393
 L absm_2_393
 L absp_2_394
 L absm_2_394
 L absp_2_395
 L absm_2_395
 L absp_2_396
 L absm_2_396
 L absp_2_397
 L absm_2_397
 L absp_2_398
 L absm_2_398
 L absp_2_399
 L absm_2_399
 L absp_2_400
 L absm_2_400
 L absp_2_401
 L absm_2_401
 L absp_2_402
 L absm_2_402
 L absp_2_403
 L absm_2_403
 L absp_2_404
 L absm_2_404
 L absp_2_405
 L absm_2_405
 L absp_2_406
 L absm_2_406
 L absp_2_407
 L absm_2_407
 L absp_2_408
 L absm_2_408
 L absp_2_409
 L absm_2_409
 L absp_2_410
 L absm_2_410
 L absp_2_411
 L absm_2_411
 L absp_2_412
 L absm_2_412
 L absp_2_413
 L absm_2_413
 L absp_2_414
 L absm_2_414
 L absp_2_415
 L absm_2_415
 L absp_2_416
 L absm_2_416
 L absp_2_417
 L absm_2_417
 L absp_2_418
 L absm_2_418
 L absp_2_419
 L absm_2_419
 L absp_2_420
 L absm_2_420
 L absp_2_421
 L absm_2_421
 L absp_2_422
 L absm_2_422
 L absp_2_423
 L absm_2_423
 L absp_2_424
 L absm_2_424
 L absp_2_425
 L absm_2_425
 L absp_2_426
 L absm_2_426
 L absp_2_427
 L absm_2_427
 L absp_2_428
 L absm_2_428
 L absp_2_429
 L absm_2_429
 L absp_2_430
 L absm_2_430
 L absp_2_431
 L absm_2_431
 L absp_2_432
 L absm_2_432
 L absp_2_433
 L absm_2_433
 L absp_2_434
 L absm_2_434
 L absp_2_435
 L absm_2_435
 L absp_2_436
 L absm_2_436
 L absp_2_437
 L absm_2_437
 L absp_2_438
 L absm_2_438
 L absp_2_439
 L absm_2_439
 L absp_2_440
 L absm_2_440
 L absp_2_441
 L absm_2_441
 L absp_2_442
 L absm_2_442
 L absp_2_443
 L absm_2_443
 L absp_2_444
 L absm_2_444
 L absp_2_445
 L absm_2_445
 L absp_2_446
 L absm_2_446
 L absp_2_447
 L absm_2_447
 L absp_2_448
 L absm_2_448
 L absp_2_449
 L absm_2_449
 L absp_2_450
 L absm_2_450
 L absp_2_451
 L absm_2_451
 L absp_2_452
 L absm_2_452
 L absp_2_453
 L absm_2_453
 L absp_2_454
 L absm_2_454
 L absp_2_455
 L absm_2_455
 L absp_2_456
 L absm_2_456
 L absp_2_457
 L absm_2_457
 L absp_2_458
 L absm_2_458
 L absp_2_459
 L absm_2_459
 L absp_2_460
 L absm_2_460
 L absp_2_461
 L absm_2_461
 L absp_2_462
 L absm_2_462
 L absp_2_463
 L absm_2_463
 L absp_2_464
 L absm_2_464
 L absp_2_465
 L absm_2_465
 L absp_2_466
 L absm_2_466
 L absp_2_467
 L absm_2_467
 L absp_2_468
 L absm_2_468
 L absp_2_469
 L absm_2_469
 L absp_2_470
 L absm_2_470
 L absp_2_471
 L absm_2_471
 L absp_2_472
 L absm_2_472
 L absp_2_473
 L absm_2_473
 L absp_2_474
 L absm_2_474
 L absp_2_475
 L absm_2_475
 L absp_2_476
 L absm_2_476
 L absp_2_477
 L absm_2_477
 L absp_2_478
 L absm_2_478
 L absp_2_479
 L absm_2_479
 L absp_2_480
 L absm_2_480
 L absp_2_481
 L absm_2_481
 L absp_2_482
 L absm_2_482
 L absp_2_483
 L absm_2_483
 L absp_2_484
 L absm_2_484
 L absp_2_485
 L absm_2_485
 L absp_2_486
 L absm_2_486
 L absp_2_487
 L absm_2_487
 L absp_2_488
 L absm_2_488
 L absp_2_489
 L absm_2_489
 L absp_2_490
 L absm_2_490
 L absp_2_491
 L absm_2_491
 L absp_2_492
 L absm_2_492
 L absp_2_493
 L absm_2_493
 L absp_2_494
 L absm_2_494
 L absp_2_495
 L absm_2_495
 L absp_2_496
 L absm_2_496
 L absp_2_497
 L absm_2_497
 L absp_2_498
 L absm_2_498
 L absp_2_499
 L absm_2_499
 L absp_2_500
 L absm_2_500
 L absp_2_501
 L absm_2_501
 L absp_2_502
 L absm_2_502
 L absp_2_503
 L absm_2_503
 L absp_2_504
 L absm_2_504
 L absp_2_505
 L absm_2_505
 L absp_2_506
 L absm_2_506
 L absp_2_507
 L absm_2_507
 L absp_2_508
 L absm_2_508
 L absp_2_509
 L absm_2_509
 L absp_2_510
 L absm_2_510
 L absp_2_511
 L absm_2_511
 L absp_2_512
 L absm_2_512
 L absp_2_513
 L absm_2_513
 L absp_2_514
 L absm_2_514
 L absp_2_515
 L absm_2_515
 L absp_2_516
 L absm_2_516
 L absp_2_517
 L absm_2_517
 L absp_2_518
 L absm_2_518
 L absp_2_519
 L absm_2_519
 L absp_2_520
 L absm_2_520
 L absp_2_521
 L absm_2_521
 L absp_2_522
 L absm_2_522
 L absp_2_523
 L absm_2_523
 L absp_2_524
 L absm_2_524
 L absp_2_525
 L absm_2_525
 L absp_2_526
 L absm_2_526
 L absp_2_527
 L absm_2_527
 L absp_2_528
 L absm_2_528
 L absp_2_529
 L absm_2_529
 L absp_2_530
 L absm_2_530
 L absp_2_531
 L absm_2_531
 L absp_2_532
 L absm_2_532
 L absp_2_533
 L absm_2_533
 L absp_2_534
 L absm_2_534
 L absp_2_535
 L absm_2_535
 L absp_2_536
 L absm_2_536
 L absp_2_537
 L absm_2_537
 L absp_2_538
 L absm_2_538
 L absp_2_539
 L absm_2_539
 L absp_2_540
 L absm_2_540
 L absp_2_541
 L absm_2_541
 L absp_2_542
 L absm_2_542
 L absp_2_543
 L absm_2_543
 L absp_2_544
 L absm_2_544
 L absp_2_545
 L absm_2_545
 L absp_2_546
 L absm_2_546
 L absp_2_547
 L absm_2_547
 L absp_2_548
 L absm_2_548
 L absp_2_549
 L absm_2_549
 L absp_2_550
 L absm_2_550
 L absp_2_551
 L absm_2_551
 L absp_2_552
 L absm_2_552
 L absp_2_553
 L absm_2_553
 L absp_2_554
 L absm_2_554
 L absp_2_555
 L absm_2_555
 L absp_2_556
 L absm_2_556
 L absp_2_557
 L absm_2_557
 L absp_2_558
 L absm_2_558
 L absp_2_559
 L absm_2_559
 L absp_2_560
 L absm_2_560
 L absp_2_561
 L absm_2_561
 L absp_2_562
 L absm_2_562
 L absp_2_563
 L absm_2_563
 L absp_2_564
 L absm_2_564
 L absp_2_565
 L absm_2_565
 L absp_2_566
 L absm_2_566
 L absp_2_567
 L absm_2_567
 L absp_2_568
 L absm_2_568
 L absp_2_569
 L absm_2_569
 L absp_2_570
 L absm_2_570
 L absp_2_571
 L absm_2_571
 L absp_2_572
 L absm_2_572
 L absp_2_573
 L absm_2_573
 L absp_2_574
 L absm_2_574
 L absp_2_575
 L absm_2_575
 L absp_2_576
 L absm_2_576
 L absp_2_577
 L absm_2_577
 L absp_2_578
 L absm_2_578
 L absp_2_579
 L absm_2_579
 L absp_2_580
 L absm_2_580
 L absp_2_581
 L absm_2_581
 L absp_2_582
 L absm_2_582
 L absp_2_583
 L absm_2_583
 L absp_2_584
 L absm_2_584
 L absp_2_585
 L absm_2_585
 L absp_2_586
 L absm_2_586
 L absp_2_587
 L absm_2_587
 L absp_2_588
 L absm_2_588
 L absp_2_589
 L absm_2_589
 L absp_2_590
 L absm_2_590
 L absp_2_591
 L absm_2_591
 L absp_2_592
 L absm_2_592
 L absp_2_593
 L absm_2_593
 L absp_2_594
 L absm_2_594
 L absp_2_595
 L absm_2_595
 L absp_2_596
 L absm_2_596
 L absp_2_597
 L absm_2_597
 L absp_2_598
 L absm_2_598
 L absp_2_599
 L absm_2_599
 L absp_2_600
 L absm_2_600
 L absp_2_601
 L absm_2_601
 L absp_2_602
 L absm_2_602
 L absp_2_603
 L absm_2_603
 L absp_2_604
 L absm_2_604
 L absp_2_605
 L absm_2_605
 L absp_2_606
 L absm_2_606
 L absp_2_607
 L absm_2_607
 L absp_2_608
 L absm_2_608
 L absp_2_609
 L absm_2_609
 L absp_2_610
 L absm_2_610
 L absp_2_611
 L absm_2_611
 L absp_2_612
 L absm_2_612
 L absp_2_613
 L absm_2_613
 L absp_2_614
 L absm_2_614
 L absp_2_615
 L absm_2_615
 L absp_2_616
 L absm_2_616
 L absp_2_617
 L absm_2_617
 L absp_2_618
 L absm_2_618
 L absp_2_619
 L absm_2_619
 L absp_2_620
 L absm_2_620
 L absp_2_621
 L absm_2_621
 L absp_2_622
 L absm_2_622
 L absp_2_623
 L absm_2_623
 L absp_2_624
 L absm_2_624
 L absp_2_625
 L absm_2_625
 L absp_2_626
 L absm_2_626
 L absp_2_627
 L absm_2_627
 L absp_2_628
 L absm_2_628
 L absp_2_629
 L absm_2_629
 L absp_2_630
 L absm_2_630
 L absp_2_631
 L absm_2_631
 L absp_2_632
 L absm_2_632
 L absp_2_633
 L absm_2_633
 L absp_2_634
 L absm_2_634
 L absp_2_635
 L absm_2_635
 L absp_2_636
 L absm_2_636
 L absp_2_637
 L absm_2_637
 L absp_2_638
 L absm_2_638
 L absp_2_639
 L absm_2_639
 L absp_2_640
 L absm_2_640
 L absp_2_641
 L absm_2_641
 L absp_2_642
 L absm_2_642
 L absp_2_643
 L absm_2_643
 L absp_2_644
 L absm_2_644
 L absp_2_645
 L absm_2_645
 L absp_2_646
 L absm_2_646
 L absp_2_647
 L absm_2_647
 L absp_2_648
 L absm_2_648
 L absp_2_649
 L absm_2_649
 L absp_2_650
 L absm_2_650
 L absp_2_651
 L absm_2_651
 L absp_2_652
 L absm_2_652
 L absp_2_653
 L absm_2_653
 L absp_2_654
 L absm_2_654
 L absp_2_655
 L absm_2_655
 L absp_2_656
 L absm_2_656
 L absp_2_657
 L absm_2_657
 L absp_2_658
 L absm_2_658
 L absp_2_659
 L absm_2_659
 L absp_2_660
 L absm_2_660
 L absp_2_661
 L absm_2_661
 L absp_2_662
 L absm_2_662
 L absp_2_663
 L absm_2_663
 L absp_2_664
 L absm_2_664
 L absp_2_665
 L absm_2_665
 L absp_2_666
 L absm_2_666
 L absp_2_667
 L absm_2_667
 L absp_2_668
 L absm_2_668
 L absp_2_669
 L absm_2_669
 L absp_2_670
 L absm_2_670
 L absp_2_671
 L absm_2_671
 L absp_2_672
 L absm_2_672
 L absp_2_673
 L absm_2_673
 L absp_2_674
 L absm_2_674
 L absp_2_675
 L absm_2_675
 L absp_2_676
 L absm_2_676
 L absp_2_677
 L absm_2_677
 L absp_2_678
 L absm_2_678
 L absp_2_679
 L absm_2_679
 L absp_2_680
 L absm_2_680
 L absp_2_681
 L absm_2_681
 L absp_2_682
 L absm_2_682
 L absp_2_683
 L absm_2_683
 L absp_2_684
 L absm_2_684
 L absp_2_685
 L absm_2_685
 L absp_2_686
 L absm_2_686
 L absp_2_687
 L absm_2_687
 L absp_2_688
 L absm_2_688
 L absp_2_689
 L absm_2_689
 L absp_2_690
 L absm_2_690
 L absp_2_691
 L absm_2_691
 L absp_2_692
 L absm_2_692
 L absp_2_693
 L absm_2_693
 L absp_2_694
 L absm_2_694
 L absp_2_695
 L absm_2_695
 L absp_2_696
 L absm_2_696
 L absp_2_697
 L absm_2_697
 L absp_2_698
 L absm_2_698
 L absp_2_699
 L absm_2_699
 L absp_2_700
 L absm_2_700
 L absp_3_2
 L absm_3_2
 L absp_3_3
 L absm_3_3
 L absp_3_4
 L absm_3_4
 L absp_3_5
 L absm_3_5
 L absp_3_6
 L absm_3_6
 L absp_3_7
 L absm_3_7
 L absp_3_8
 L absm_3_8
 L absp_3_9
 L absm_3_9
 L absp_3_10
 L absm_3_10
 L absp_3_11
 L absm_3_11
 L absp_3_12
 L absm_3_12
 L absp_3_13
 L absm_3_13
 L absp_3_14
 L absm_3_14
 L absp_3_15
 L absm_3_15
 L absp_3_16
 L absm_3_16
 L absp_3_17
 L absm_3_17
 L absp_3_18
 L absm_3_18
 L absp_3_19
 L absm_3_19
 L absp_3_20
 L absm_3_20
 L absp_3_21
 L absm_3_21
 L absp_3_22
 L absm_3_22
 L absp_3_23
 L absm_3_23
 L absp_3_24
 L absm_3_24
 L absp_3_25
 L absm_3_25
 L absp_3_26
 L absm_3_26
 L absp_3_27
 L absm_3_27
 L absp_3_28
 L absm_3_28
 L absp_3_29
 L absm_3_29
 L absp_3_30
 L absm_3_30
 L absp_3_31
 L absm_3_31
 L absp_3_32
 L absm_3_32
 L absp_3_33
 L absm_3_33
 L absp_3_34
 L absm_3_34
 L absp_3_35
 L absm_3_35
 L absp_3_36
 L absm_3_36
 L absp_3_37
 L absm_3_37
 L absp_3_38
 L absm_3_38
 L absp_3_39
 L absm_3_39
 L absp_3_40
 L absm_3_40
 L absp_3_41
 L absm_3_41
 L absp_3_42
 L absm_3_42
 L absp_3_43
 L absm_3_43
 L absp_3_44
 L absm_3_44
 L absp_3_45
 L absm_3_45
 L absp_3_46
 L absm_3_46
 L absp_3_47
 L absm_3_47
 L absp_3_48
 L absm_3_48
 L absp_3_49
 L absm_3_49
 L absp_3_50
 L absm_3_50
 L absp_3_51
 L absm_3_51
 L absp_3_52
 L absm_3_52
 L absp_3_53
 L absm_3_53
 L absp_3_54
 L absm_3_54
 L absp_3_55
 L absm_3_55
 L absp_3_56
 L absm_3_56
 L absp_3_57
 L absm_3_57
 L absp_3_58
 L absm_3_58
 L absp_3_59
 L absm_3_59
 L absp_3_60
 L absm_3_60
 L absp_3_61
 L absm_3_61
 L absp_3_62
 L absm_3_62
 L absp_3_63
 L absm_3_63
 L absp_3_64
 L absm_3_64
 L absp_3_65
 L absm_3_65
 L absp_3_66
 L absm_3_66
 L absp_3_67
 L absm_3_67
 L absp_3_68
 L absm_3_68
 L absp_3_69
 L absm_3_69
 L absp_3_70
 L absm_3_70
 L absp_3_71
 L absm_3_71
 L absp_3_72
 L absm_3_72
 L absp_3_73
 L absm_3_73
 L absp_3_74
 L absm_3_74
 L absp_3_75
 L absm_3_75
 L absp_3_76
 L absm_3_76
 L absp_3_77
 L absm_3_77
 L absp_3_78
 L absm_3_78
 L absp_3_79
 L absm_3_79
 L absp_3_80
 L absm_3_80
 L absp_3_81
 L absm_3_81
 L absp_3_82
 L absm_3_82
 L absp_3_83
 L absm_3_83
 L absp_3_84
 L absm_3_84
 L absp_3_85
 L absm_3_85
 L absp_3_86
 L absm_3_86
 L absp_3_87
 L absm_3_87
 L absp_3_88
 L absm_3_88
 L absp_3_89
 L absm_3_89
 L absp_3_90
 L absm_3_90
 L absp_3_91
 L absm_3_91
 L absp_3_92
 L absm_3_92
 L absp_3_93
 L absm_3_93
 L absp_3_94
 L absm_3_94
 L absp_3_95
 L absm_3_95
 L absp_3_96
 L absm_3_96
 L absp_3_97
 L absm_3_97
 L absp_3_98
 L absm_3_98
 L absp_3_99
 L absm_3_99
 L absp_3_100
 L absm_3_100
 L absp_3_101
 L absm_3_101
 L absp_3_102
 L absm_3_102
 L absp_3_103
 L absm_3_103
 L absp_3_104
 L absm_3_104
 L absp_3_105
 L absm_3_105
 L absp_3_106
 L absm_3_106
 L absp_3_107
 L absm_3_107
 L absp_3_108
 L absm_3_108
 L absp_3_109
 L absm_3_109
 L absp_3_110
 L absm_3_110
 L absp_3_111
 L absm_3_111
 L absp_3_112
 L absm_3_112
 L absp_3_113
 L absm_3_113
 L absp_3_114
 L absm_3_114
 L absp_3_115
 L absm_3_115
 L absp_3_116
 L absm_3_116
 L absp_3_117
 L absm_3_117
 L absp_3_118
 L absm_3_118
 L absp_3_119
 L absm_3_119
 L absp_3_120
 L absm_3_120
 L absp_3_121
 L absm_3_121
 L absp_3_122
 L absm_3_122
 L absp_3_123
 L absm_3_123
 L absp_3_124
 L absm_3_124
 L absp_3_125
 L absm_3_125
 L absp_3_126
 L absm_3_126
 L absp_3_127
 L absm_3_127
 L absp_3_128
 L absm_3_128
 L absp_3_129
 L absm_3_129
 L absp_3_130
 L absm_3_130
 L absp_3_131
 L absm_3_131
 L absp_3_132
 L absm_3_132
 L absp_3_133
 L absm_3_133
 L absp_3_134
 L absm_3_134
 L absp_3_135
 L absm_3_135
 L absp_3_136
 L absm_3_136
 L absp_3_137
 L absm_3_137
 L absp_3_138
 L absm_3_138
 L absp_3_139
 L absm_3_139
 L absp_3_140
 L absm_3_140
 L absp_3_141
 L absm_3_141
 L absp_3_142
 L absm_3_142
 L absp_3_143
 L absm_3_143
 L absp_3_144
 L absm_3_144
 L absp_3_145
 L absm_3_145
 L absp_3_146
 L absm_3_146
 L absp_3_147
 L absm_3_147
 L absp_3_148
 L absm_3_148
 L absp_3_149
 L absm_3_149
 L absp_3_150
 L absm_3_150
 L absp_3_151
 L absm_3_151
 L absp_3_152
 L absm_3_152
 L absp_3_153
 L absm_3_153
 L absp_3_154
 L absm_3_154
 L absp_3_155
 L absm_3_155
 L absp_3_156
 L absm_3_156
 L absp_3_157
 L absm_3_157
 L absp_3_158
 L absm_3_158
 L absp_3_159
 L absm_3_159
 L absp_3_160
 L absm_3_160
 L absp_3_161
 L absm_3_161
 L absp_3_162
 L absm_3_162
 L absp_3_163
 L absm_3_163
 L absp_3_164
 L absm_3_164
 L absp_3_165
 L absm_3_165
 L absp_3_166
 L absm_3_166
 L absp_3_167
 L absm_3_167
 L absp_3_168
 L absm_3_168
 L absp_3_169
 L absm_3_169
 L absp_3_170
 L absm_3_170
 L absp_3_171
 L absm_3_171
 L absp_3_172
 L absm_3_172
 L absp_3_173
 L absm_3_173
 L absp_3_174
 L absm_3_174
 L absp_3_175
 L absm_3_175
 L absp_3_176
 L absm_3_176
 L absp_3_177
 L absm_3_177
 L absp_3_178
 L absm_3_178
 L absp_3_179
 L absm_3_179
 L absp_3_180
 L absm_3_180
 L absp_3_181
 L absm_3_181
 L absp_3_182
 L absm_3_182
 L absp_3_183
 L absm_3_183
 L absp_3_184
 L absm_3_184
 L absp_3_185
 L absm_3_185
 L absp_3_186
 L absm_3_186
 L absp_3_187
 L absm_3_187
 L absp_3_188
 L absm_3_188
 L absp_3_189
 L absm_3_189
 L absp_3_190
 L absm_3_190
 L absp_3_191
 L absm_3_191
 L absp_3_192
 L absm_3_192
 L absp_3_193
 L absm_3_193
 L absp_3_194
 L absm_3_194
 L absp_3_195
 L absm_3_195
 L absp_3_196
 L absm_3_196
 L absp_3_197
 L absm_3_197
 L absp_3_198
 L absm_3_198
 L absp_3_199
 L absm_3_199
 L absp_3_200
 L absm_3_200
 L absp_3_201
 L absm_3_201
 L absp_3_202
 L absm_3_202
 L absp_3_203
 L absm_3_203
 L absp_3_204
 L absm_3_204
 L absp_3_205
 L absm_3_205
 L absp_3_206
 L absm_3_206
 L absp_3_207
 L absm_3_207
 L absp_3_208
 L absm_3_208
 L absp_3_209
 L absm_3_209
 L absp_3_210
 L absm_3_210
 L absp_3_211
 L absm_3_211
 L absp_3_212
 L absm_3_212
 L absp_3_213
 L absm_3_213
 L absp_3_214
 L absm_3_214
 L absp_3_215
 L absm_3_215
 L absp_3_216
 L absm_3_216
 L absp_3_217
 L absm_3_217
 L absp_3_218
 L absm_3_218
 L absp_3_219
 L absm_3_219
 L absp_3_220
 L absm_3_220
 L absp_3_221
 L absm_3_221
 L absp_3_222
 L absm_3_222
 L absp_3_223
 L absm_3_223
 L absp_3_224
 L absm_3_224
 L absp_3_225
 L absm_3_225
 L absp_3_226
 L absm_3_226
 L absp_3_227
 L absm_3_227
 L absp_3_228
 L absm_3_228
 L absp_3_229
 L absm_3_229
 L absp_3_230
 L absm_3_230
 L absp_3_231
 L absm_3_231
 L absp_3_232
 L absm_3_232
 L absp_3_233
 L absm_3_233
 L absp_3_234
 L absm_3_234
 L absp_3_235
 L absm_3_235
 L absp_3_236
 L absm_3_236
 L absp_3_237
 L absm_3_237
 L absp_3_238
 L absm_3_238
 L absp_3_239
 L absm_3_239
 L absp_3_240
 L absm_3_240
 L absp_3_241
 L absm_3_241
 L absp_3_242
 L absm_3_242
 L absp_3_243
 L absm_3_243
 L absp_3_244
 L absm_3_244
 L absp_3_245
 L absm_3_245
 L absp_3_246
 L absm_3_246
 L absp_3_247
 L absm_3_247
 L absp_3_248
 L absm_3_248
 L absp_3_249
 L absm_3_249
 L absp_3_250
 L absm_3_250
 L absp_3_251
 L absm_3_251
 L absp_3_252
 L absm_3_252
 L absp_3_253
 L absm_3_253
 L absp_3_254
 L absm_3_254
 L absp_3_255
 L absm_3_255
 L absp_3_256
 L absm_3_256
 L absp_3_257
 L absm_3_257
 L absp_3_258
 L absm_3_258
 L absp_3_259
 L absm_3_259
 L absp_3_260
 L absm_3_260
 L absp_3_261
 L absm_3_261
 L absp_3_262
 L absm_3_262
 L absp_3_263
 L absm_3_263
 L absp_3_264
 L absm_3_264
 L absp_3_265
 L absm_3_265
 L absp_3_266
 L absm_3_266
 L absp_3_267
 L absm_3_267
 L absp_3_268
 L absm_3_268
 L absp_3_269
 L absm_3_269
 L absp_3_270
 L absm_3_270
 L absp_3_271
 L absm_3_271
 L absp_3_272
 L absm_3_272
 L absp_3_273
 L absm_3_273
 L absp_3_274
 L absm_3_274
 L absp_3_275
 L absm_3_275
 L absp_3_276
 L absm_3_276
 L absp_3_277
 L absm_3_277
 L absp_3_278
 L absm_3_278
 L absp_3_279
 L absm_3_279
 L absp_3_280
 L absm_3_280
 L absp_3_281
 L absm_3_281
 L absp_3_282
 L absm_3_282
 L absp_3_283
 L absm_3_283
 L absp_3_284
 L absm_3_284
 L absp_3_285
 L absm_3_285
 L absp_3_286
 L absm_3_286
 L absp_3_287
 L absm_3_287
 L absp_3_288
 L absm_3_288
 L absp_3_289
 L absm_3_289
 L absp_3_290
 L absm_3_290
 L absp_3_291
 L absm_3_291
 L absp_3_292
 L absm_3_292
 L absp_3_293
 L absm_3_293
 L absp_3_294
 L absm_3_294
 L absp_3_295
 L absm_3_295
 L absp_3_296
 L absm_3_296
 L absp_3_297
 L absm_3_297
 L absp_3_298
 L absm_3_298
 L absp_3_299
 L absm_3_299
 L absp_3_300
 L absm_3_300
 L absp_3_301
 L absm_3_301
 L absp_3_302
 L absm_3_302
 L absp_3_303
 L absm_3_303
 L absp_3_304
 L absm_3_304
 L absp_3_305
 L absm_3_305
 L absp_3_306
 L absm_3_306
 L absp_3_307
 L absm_3_307
 L absp_3_308
 L absm_3_308
 L absp_3_309
 L absm_3_309
 L absp_3_310
 L absm_3_310
 L absp_3_311
 L absm_3_311
 L absp_3_312
 L absm_3_312
 L absp_3_313
 L absm_3_313
 L absp_3_314
 L absm_3_314
 L absp_3_315
 L absm_3_315
 L absp_3_316
 L absm_3_316
 L absp_3_317
 L absm_3_317
 L absp_3_318
 L absm_3_318
 L absp_3_319
 L absm_3_319
 L absp_3_320
 L absm_3_320
 L absp_3_321
 L absm_3_321
 L absp_3_322
 L absm_3_322
 L absp_3_323
 L absm_3_323
 L absp_3_324
 L absm_3_324
 L absp_3_325
 L absm_3_325
 L absp_3_326
 L absm_3_326
 L absp_3_327
 L absm_3_327
 L absp_3_328
 L absm_3_328
 L absp_3_329
 L absm_3_329
 L absp_3_330
 L absm_3_330
 L absp_3_331
 L absm_3_331
 L absp_3_332
 L absm_3_332
 L absp_3_333
 L absm_3_333
 L absp_3_334
 L absm_3_334
 L absp_3_335
 L absm_3_335
 L absp_3_336
 L absm_3_336
 L absp_3_337
 L absm_3_337
 L absp_3_338
 L absm_3_338
 L absp_3_339
 L absm_3_339
 L absp_3_340
 L absm_3_340
 L absp_3_341
 L absm_3_341
 L absp_3_342
 L absm_3_342
 L absp_3_343
 L absm_3_343
 L absp_3_344
 L absm_3_344
 L absp_3_345
 L absm_3_345
 L absp_3_346
 L absm_3_346
 L absp_3_347
 L absm_3_347
 L absp_3_348
 L absm_3_348
 L absp_3_349
 L absm_3_349
 L absp_3_350
 L absm_3_350
 L absp_3_351
 L absm_3_351
 L absp_3_352
 L absm_3_352
 L absp_3_353
 L absm_3_353
 L absp_3_354
 L absm_3_354
 L absp_3_355
 L absm_3_355
 L absp_3_356
 L absm_3_356
 L absp_3_357
 L absm_3_357
 L absp_3_358
 L absm_3_358
 L absp_3_359
 L absm_3_359
 L absp_3_360
 L absm_3_360
 L absp_3_361
 L absm_3_361
 L absp_3_362
 L absm_3_362
 L absp_3_363
 L absm_3_363
 L absp_3_364
 L absm_3_364
 L absp_3_365
 L absm_3_365
 L absp_3_366
 L absm_3_366
 L absp_3_367
 L absm_3_367
 L absp_3_368
 L absm_3_368
 L absp_3_369
 L absm_3_369
 L absp_3_370
 L absm_3_370
 L absp_3_371
 L absm_3_371
 L absp_3_372
 L absm_3_372
 L absp_3_373
 L absm_3_373
 L absp_3_374
 L absm_3_374
 L absp_3_375
 L absm_3_375
 L absp_3_376
 L absm_3_376
 L absp_3_377
 L absm_3_377
 L absp_3_378
 L absm_3_378
 L absp_3_379
 L absm_3_379
 L absp_3_380
 L absm_3_380
 L absp_3_381
 L absm_3_381
 L absp_3_382
 L absm_3_382
 L absp_3_383
 L absm_3_383
 L absp_3_384
 L absm_3_384
 L absp_3_385
 L absm_3_385
 L absp_3_386
 L absm_3_386
 L absp_3_387
 L absm_3_387
 L absp_3_388
 L absm_3_388
 L absp_3_389
 L absm_3_389
 L absp_3_390
 L absm_3_390
 L absp_3_391
 L absm_3_391
 L absp_3_392
 L absm_3_392
 L absp_3_393
 L absm_3_393
 L absp_3_394
 L absm_3_394
 L absp_3_395
 L absm_3_395
 L absp_3_396
 L absm_3_396
 L absp_3_397
 L absm_3_397
 L absp_3_398
 L absm_3_398
 L absp_3_399
 L absm_3_399
 L absp_3_400
 L absm_3_400
 L absp_3_401
 L absm_3_401
 L absp_3_402
 L absm_3_402
 L absp_3_403
 L absm_3_403
 L absp_3_404
 L absm_3_404
 L absp_3_405
 L absm_3_405
 L absp_3_406
 L absm_3_406
 L absp_3_407
 L absm_3_407
 L absp_3_408
 L absm_3_408
 L absp_3_409
 L absm_3_409
 L absp_3_410
 L absm_3_410
 L absp_3_411
 L absm_3_411
 L absp_3_412
 L absm_3_412
 L absp_3_413
 L absm_3_413
 L absp_3_414
 L absm_3_414
 L absp_3_415
 L absm_3_415
 L absp_3_416
 L absm_3_416
 L absp_3_417
 L absm_3_417
 L absp_3_418
 L absm_3_418
 L absp_3_419
 L absm_3_419
 L absp_3_420
 L absm_3_420
 L absp_3_421
 L absm_3_421
 L absp_3_422
 L absm_3_422
 L absp_3_423
 L absm_3_423
 L absp_3_424
 L absm_3_424
 L absp_3_425
 L absm_3_425
 L absp_3_426
 L absm_3_426
 L absp_3_427
 L absm_3_427
 L absp_3_428
 L absm_3_428
 L absp_3_429
 L absm_3_429
 L absp_3_430
 L absm_3_430
 L absp_3_431
 L absm_3_431
 L absp_3_432
 L absm_3_432
 L absp_3_433
 L absm_3_433
 L absp_3_434
 L absm_3_434
 L absp_3_435
 L absm_3_435
 L absp_3_436
 L absm_3_436
 L absp_3_437
 L absm_3_437
 L absp_3_438
 L absm_3_438
 L absp_3_439
 L absm_3_439
 L absp_3_440
 L absm_3_440
 L absp_3_441
 L absm_3_441
 L absp_3_442
 L absm_3_442
 L absp_3_443
 L absm_3_443
 L absp_3_444
 L absm_3_444
 L absp_3_445
 L absm_3_445
 L absp_3_446
 L absm_3_446
 L absp_3_447
 L absm_3_447
 L absp_3_448
 L absm_3_448
 L absp_3_449
 L absm_3_449
 L absp_3_450
 L absm_3_450
 L absp_3_451
 L absm_3_451
 L absp_3_452
 L absm_3_452
 L absp_3_453
 L absm_3_453
 L absp_3_454
 L absm_3_454
 L absp_3_455
 L absm_3_455
 L absp_3_456
 L absm_3_456
 L absp_3_457
 L absm_3_457
 L absp_3_458
 L absm_3_458
 L absp_3_459
 L absm_3_459
 L absp_3_460
 L absm_3_460
 L absp_3_461
 L absm_3_461
 L absp_3_462
 L absm_3_462
 L absp_3_463
 L absm_3_463
 L absp_3_464
 L absm_3_464
 L absp_3_465
 L absm_3_465
 L absp_3_466
 L absm_3_466
 L absp_3_467
 L absm_3_467
 L absp_3_468
 L absm_3_468
 L absp_3_469
 L absm_3_469
 L absp_3_470
 L absm_3_470
 L absp_3_471
 L absm_3_471
 L absp_3_472
 L absm_3_472
 L absp_3_473
 L absm_3_473
 L absp_3_474
 L absm_3_474
 L absp_3_475
 L absm_3_475
 L absp_3_476
 L absm_3_476
 L absp_3_477
 L absm_3_477
 L absp_3_478
 L absm_3_478
 L absp_3_479
 L absm_3_479
 L absp_3_480
 L absm_3_480
 L absp_3_481
 L absm_3_481
 L absp_3_482
 L absm_3_482
 L absp_3_483
 L absm_3_483
 L absp_3_484
 L absm_3_484
 L absp_3_485
 L absm_3_485
 L absp_3_486
 L absm_3_486
 L absp_3_487
 L absm_3_487
 L absp_3_488
 L absm_3_488
 L absp_3_489
 L absm_3_489
 L absp_3_490
 L absm_3_490
 L absp_3_491
 L absm_3_491
 L absp_3_492
 L absm_3_492
 L absp_3_493
 L absm_3_493
 L absp_3_494
 L absm_3_494
 L absp_3_495
 L absm_3_495
 L absp_3_496
 L absm_3_496
 L absp_3_497
 L absm_3_497
 L absp_3_498
 L absm_3_498
 L absp_3_499
 L absm_3_499
 L absp_3_500
 L absm_3_500
 L absp_3_501
 L absm_3_501
 L absp_3_502
 L absm_3_502
 L absp_3_503
 L absm_3_503
 L absp_3_504
 L absm_3_504
 L absp_3_505
 L absm_3_505
 L absp_3_506
 L absm_3_506
 L absp_3_507
 L absm_3_507
 L absp_3_508
 L absm_3_508
 L absp_3_509
 L absm_3_509
 L absp_3_510
 L absm_3_510
 L absp_3_511
 L absm_3_511
 L absp_3_512
 L absm_3_512
 L absp_3_513
 L absm_3_513
 L absp_3_514
 L absm_3_514
 L absp_3_515
 L absm_3_515
 L absp_3_516
 L absm_3_516
 L absp_3_517
 L absm_3_517
 L absp_3_518
 L absm_3_518
 L absp_3_519
 L absm_3_519
 L absp_3_520
 L absm_3_520
 L absp_3_521
 L absm_3_521
 L absp_3_522
 L absm_3_522
 L absp_3_523
 L absm_3_523
 L absp_3_524
 L absm_3_524
 L absp_3_525
 L absm_3_525
 L absp_3_526
 L absm_3_526
 L absp_3_527
 L absm_3_527
 L absp_3_528
 L absm_3_528
 L absp_3_529
 L absm_3_529
 L absp_3_530
 L absm_3_530
 L absp_3_531
 L absm_3_531
 L absp_3_532
 L absm_3_532
 L absp_3_533
 L absm_3_533
 L absp_3_534
 L absm_3_534
 L absp_3_535
 L absm_3_535
 L absp_3_536
 L absm_3_536
 L absp_3_537
 L absm_3_537
 L absp_3_538
 L absm_3_538
 L absp_3_539
 L absm_3_539
 L absp_3_540
 L absm_3_540
 L absp_3_541
 L absm_3_541
 L absp_3_542
 L absm_3_542
 L absp_3_543
 L absm_3_543
 L absp_3_544
 L absm_3_544
 L absp_3_545
 L absm_3_545
 L absp_3_546
 L absm_3_546
 L absp_3_547
 L absm_3_547
 L absp_3_548
 L absm_3_548
 L absp_3_549
 L absm_3_549
 L absp_3_550
 L absm_3_550
 L absp_3_551
 L absm_3_551
 L absp_3_552
 L absm_3_552
 L absp_3_553
 L absm_3_553
 L absp_3_554
 L absm_3_554
 L absp_3_555
 L absm_3_555
 L absp_3_556
 L absm_3_556
 L absp_3_557
 L absm_3_557
 L absp_3_558
 L absm_3_558
 L absp_3_559
 L absm_3_559
 L absp_3_560
 L absm_3_560
 L absp_3_561
 L absm_3_561
 L absp_3_562
 L absm_3_562
 L absp_3_563
 L absm_3_563
 L absp_3_564
 L absm_3_564
 L absp_3_565
 L absm_3_565
 L absp_3_566
 L absm_3_566
 L absp_3_567
 L absm_3_567
 L absp_3_568
 L absm_3_568
 L absp_3_569
 L absm_3_569
 L absp_3_570
 L absm_3_570
 L absp_3_571
 L absm_3_571
 L absp_3_572
 L absm_3_572
 L absp_3_573
 L absm_3_573
 L absp_3_574
 L absm_3_574
 L absp_3_575
 L absm_3_575
 L absp_3_576
 L absm_3_576
 L absp_3_577
 L absm_3_577
 L absp_3_578
 L absm_3_578
 L absp_3_579
 L absm_3_579
 L absp_3_580
 L absm_3_580
 L absp_3_581
 L absm_3_581
 L absp_3_582
 L absm_3_582
 L absp_3_583
 L absm_3_583
 L absp_3_584
 L absm_3_584
 L absp_3_585
 L absm_3_585
 L absp_3_586
 L absm_3_586
 L absp_3_587
 L absm_3_587
 L absp_3_588
 L absm_3_588
 L absp_3_589
 L absm_3_589
 L absp_3_590
 L absm_3_590
 L absp_3_591
 L absm_3_591
 L absp_3_592
 L absm_3_592
 L absp_3_593
 L absm_3_593
 L absp_3_594
 L absm_3_594
 L absp_3_595
 L absm_3_595
 L absp_3_596
 L absm_3_596
 L absp_3_597
 L absm_3_597
 L absp_3_598
 L absm_3_598
 L absp_3_599
 L absm_3_599
 L absp_3_600
 L absm_3_600
 L absp_3_601
 L absm_3_601
 L absp_3_602
 L absm_3_602
 L absp_3_603
 L absm_3_603
 L absp_3_604
 L absm_3_604
 L absp_3_605
 L absm_3_605
 L absp_3_606
 L absm_3_606
 L absp_3_607
 L absm_3_607
 L absp_3_608
 L absm_3_608
 L absp_3_609
 L absm_3_609
 L absp_3_610
 L absm_3_610
 L absp_3_611
 L absm_3_611
 L absp_3_612
 L absm_3_612
 L absp_3_613
 L absm_3_613
 L absp_3_614
 L absm_3_614
 L absp_3_615
 L absm_3_615
 L absp_3_616
 L absm_3_616
 L absp_3_617
 L absm_3_617
 L absp_3_618
 L absm_3_618
 L absp_3_619
 L absm_3_619
 L absp_3_620
 L absm_3_620
 L absp_3_621
 L absm_3_621
 L absp_3_622
 L absm_3_622
 L absp_3_623
 L absm_3_623
 L absp_3_624
 L absm_3_624
 L absp_3_625
 L absm_3_625
 L absp_3_626
 L absm_3_626
 L absp_3_627
 L absm_3_627
 L absp_3_628
 L absm_3_628
 L absp_3_629
 L absm_3_629
 L absp_3_630
 L absm_3_630
 L absp_3_631
 L absm_3_631
 L absp_3_632
 L absm_3_632
 L absp_3_633
 L absm_3_633
 L absp_3_634
 L absm_3_634
 L absp_3_635
 L absm_3_635
 L absp_3_636
 L absm_3_636
 L absp_3_637
 L absm_3_637
 L absp_3_638
 L absm_3_638
 L absp_3_639
 L absm_3_639
 L absp_3_640
 L absm_3_640
 L absp_3_641
 L absm_3_641
 L absp_3_642
 L absm_3_642
 L absp_3_643
 L absm_3_643
 L absp_3_644
 L absm_3_644
 L absp_3_645
 L absm_3_645
 L absp_3_646
 L absm_3_646
 L absp_3_647
 L absm_3_647
 L absp_3_648
 L absm_3_648
 L absp_3_649
 L absm_3_649
 L absp_3_650
 L absm_3_650
 L absp_3_651
 L absm_3_651
 L absp_3_652
 L absm_3_652
 L absp_3_653
 L absm_3_653
 L absp_3_654
 L absm_3_654
 L absp_3_655
 L absm_3_655
 L absp_3_656
 L absm_3_656
 L absp_3_657
 L absm_3_657
 L absp_3_658
 L absm_3_658
 L absp_3_659
 L absm_3_659
 L absp_3_660
 L absm_3_660
 L absp_3_661
 L absm_3_661
 L absp_3_662
 L absm_3_662
 L absp_3_663
 L absm_3_663
 L absp_3_664
 L absm_3_664
 L absp_3_665
 L absm_3_665
 L absp_3_666
 L absm_3_666
 L absp_3_667
 L absm_3_667
 L absp_3_668
 L absm_3_668
 L absp_3_669
 L absm_3_669
 L absp_3_670
 L absm_3_670
 L absp_3_671
 L absm_3_671
 L absp_3_672
 L absm_3_672
 L absp_3_673
 L absm_3_673
 L absp_3_674
 L absm_3_674
 L absp_3_675
 L absm_3_675
 L absp_3_676
 L absm_3_676
 L absp_3_677
 L absm_3_677
 L absp_3_678
 L absm_3_678
 L absp_3_679
 L absm_3_679
 L absp_3_680
 L absm_3_680
 L absp_3_681
 L absm_3_681
 L absp_3_682
 L absm_3_682
 L absp_3_683
 L absm_3_683
 L absp_3_684
 L absm_3_684
 L absp_3_685
 L absm_3_685
 L absp_3_686
 L absm_3_686
 L absp_3_687
 L absm_3_687
 L absp_3_688
 L absm_3_688
 L absp_3_689
 L absm_3_689
 L absp_3_690
 L absm_3_690
 L absp_3_691
 L absm_3_691
 L absp_3_692
 L absm_3_692
 L absp_3_693
 L absm_3_693
 L absp_3_694
 L absm_3_694
 L absp_3_695
 L absm_3_695
 L absp_3_696
 L absm_3_696
 L absp_3_697
 L absm_3_697
 L absp_3_698
 L absm_3_698
 L absp_3_699
 L absm_3_699
 L absp_3_700
 L absm_3_700
COLUMNS
 u_1_1 COST 1e0
 u_1_1 dth_2_1 4.1756906423784735e-5
 u_1_1 dda_2_1 -6.041613073085129e1
 u_1_1 dth_3_1 4.1756906423784735e-5
 u_1_1 dda_3_1 -6.041613073085129e1
 u_1_2 COST 1e0
 u_1_2 dth_2_2 4.1756906423784735e-5
 u_1_2 dda_2_2 -6.041613073085129e1
 u_1_2 dth_3_2 4.1756906423784735e-5
 u_1_2 dda_3_2 -6.041613073085129e1
 u_1_3 COST 1e0
 u_1_3 dth_2_3 4.1756906423784735e-5
 u_1_3 dda_2_3 -6.041613073085129e1
 u_1_3 dth_3_3 4.1756906423784735e-5
 u_1_3 dda_3_3 -6.041613073085129e1
 u_1_4 COST 1e0
 u_1_4 dth_2_4 4.1756906423784735e-5
 u_1_4 dda_2_4 -6.041613073085129e1
 u_1_4 dth_3_4 4.1756906423784735e-5
 u_1_4 dda_3_4 -6.041613073085129e1
 u_1_5 COST 1e0
 u_1_5 dth_2_5 4.1756906423784735e-5
 u_1_5 dda_2_5 -6.041613073085129e1
 u_1_5 dth_3_5 4.1756906423784735e-5
 u_1_5 dda_3_5 -6.041613073085129e1
 u_1_6 COST 1e0
 u_1_6 dth_2_6 4.1756906423784735e-5
 u_1_6 dda_2_6 -6.041613073085129e1
 u_1_6 dth_3_6 4.1756906423784735e-5
 u_1_6 dda_3_6 -6.041613073085129e1
 u_1_7 COST 1e0
 u_1_7 dth_2_7 4.1756906423784735e-5
 u_1_7 dda_2_7 -6.041613073085129e1
 u_1_7 dth_3_7 4.1756906423784735e-5
 u_1_7 dda_3_7 -6.041613073085129e1
 u_1_8 COST 1e0
 u_1_8 dth_2_8 4.1756906423784735e-5
 u_1_8 dda_2_8 -6.041613073085129e1
 u_1_8 dth_3_8 4.1756906423784735e-5
 u_1_8 dda_3_8 -6.041613073085129e1
 u_1_9 COST 1e0
 u_1_9 dth_2_9 4.1756906423784735e-5
 u_1_9 dda_2_9 -6.041613073085129e1
 u_1_9 dth_3_9 4.1756906423784735e-5
 u_1_9 dda_3_9 -6.041613073085129e1
 u_1_10 COST 1e0
 u_1_10 dth_2_10 4.1756906423784735e-5
 u_1_10 dda_2_10 -6.041613073085129e1
 u_1_10 dth_3_10 4.1756906423784735e-5
 u_1_10 dda_3_10 -6.041613073085129e1
 u_1_11 COST 1e0
 u_1_11 dth_2_11 4.1756906423784735e-5
 u_1_11 dda_2_11 -6.041613073085129e1
 u_1_11 dth_3_11 4.1756906423784735e-5
 u_1_11 dda_3_11 -6.041613073085129e1
 u_1_12 COST 1e0
 u_1_12 dth_2_12 4.1756906423784735e-5
 u_1_12 dda_2_12 -6.041613073085129e1
 u_1_12 dth_3_12 4.1756906423784735e-5
 u_1_12 dda_3_12 -6.041613073085129e1
 u_1_13 COST 1e0
 u_1_13 dth_2_13 4.1756906423784735e-5
 u_1_13 dda_2_13 -6.041613073085129e1
 u_1_13 dth_3_13 4.1756906423784735e-5
 u_1_13 dda_3_13 -6.041613073085129e1
 u_1_14 COST 1e0
 u_1_14 dth_2_14 4.1756906423784735e-5
 u_1_14 dda_2_14 -6.041613073085129e1
 u_1_14 dth_3_14 4.1756906423784735e-5
 u_1_14 dda_3_14 -6.041613073085129e1
 u_1_15 COST 1e0
 u_1_15 dth_2_15 4.1756906423784735e-5
 u_1_15 dda_2_15 -6.041613073085129e1
 u_1_15 dth_3_15 4.1756906423784735e-5
 u_1_15 dda_3_15 -6.041613073085129e1
 u_1_16 COST 1e0
 u_1_16 dth_2_16 4.1756906423784735e-5
 u_1_16 dda_2_16 -6.041613073085129e1
 u_1_16 dth_3_16 4.1756906423784735e-5
 u_1_16 dda_3_16 -6.041613073085129e1
 u_1_17 COST 1e0
 u_1_17 dth_2_17 4.1756906423784735e-5
 u_1_17 dda_2_17 -6.041613073085129e1
 u_1_17 dth_3_17 4.1756906423784735e-5
 u_1_17 dda_3_17 -6.041613073085129e1
 u_1_18 COST 1e0
 u_1_18 dth_2_18 4.1756906423784735e-5
 u_1_18 dda_2_18 -6.041613073085129e1
 u_1_18 dth_3_18 4.1756906423784735e-5
 u_1_18 dda_3_18 -6.041613073085129e1
 u_1_19 COST 1e0
 u_1_19 dth_2_19 4.1756906423784735e-5
 u_1_19 dda_2_19 -6.041613073085129e1
 u_1_19 dth_3_19 4.1756906423784735e-5
 u_1_19 dda_3_19 -6.041613073085129e1
 u_1_20 COST 1e0
 u_1_20 dth_2_20 4.1756906423784735e-5
 u_1_20 dda_2_20 -6.041613073085129e1
 u_1_20 dth_3_20 4.1756906423784735e-5
 u_1_20 dda_3_20 -6.041613073085129e1
 u_1_21 COST 1e0
 u_1_21 dth_2_21 4.1756906423784735e-5
 u_1_21 dda_2_21 -6.041613073085129e1
 u_1_21 dth_3_21 4.1756906423784735e-5
 u_1_21 dda_3_21 -6.041613073085129e1
 u_1_22 COST 1e0
 u_1_22 dth_2_22 4.1756906423784735e-5
 u_1_22 dda_2_22 -6.041613073085129e1
 u_1_22 dth_3_22 4.1756906423784735e-5
 u_1_22 dda_3_22 -6.041613073085129e1
 u_1_23 COST 1e0
 u_1_23 dth_2_23 4.1756906423784735e-5
 u_1_23 dda_2_23 -6.041613073085129e1
 u_1_23 dth_3_23 4.1756906423784735e-5
 u_1_23 dda_3_23 -6.041613073085129e1
 u_1_24 COST 1e0
 u_1_24 dth_2_24 4.1756906423784735e-5
 u_1_24 dda_2_24 -6.041613073085129e1
 u_1_24 dth_3_24 4.1756906423784735e-5
 u_1_24 dda_3_24 -6.041613073085129e1
 u_1_25 COST 1e0
 u_1_25 dth_2_25 4.1756906423784735e-5
 u_1_25 dda_2_25 -6.041613073085129e1
 u_1_25 dth_3_25 4.1756906423784735e-5
 u_1_25 dda_3_25 -6.041613073085129e1
 u_1_26 COST 1e0
 u_1_26 dth_2_26 4.1756906423784735e-5
 u_1_26 dda_2_26 -6.041613073085129e1
 u_1_26 dth_3_26 4.1756906423784735e-5
 u_1_26 dda_3_26 -6.041613073085129e1
 u_1_27 COST 1e0
 u_1_27 dth_2_27 4.1756906423784735e-5
 u_1_27 dda_2_27 -6.041613073085129e1
 u_1_27 dth_3_27 4.1756906423784735e-5
 u_1_27 dda_3_27 -6.041613073085129e1
 u_1_28 COST 1e0
 u_1_28 dth_2_28 4.1756906423784735e-5
 u_1_28 dda_2_28 -6.041613073085129e1
 u_1_28 dth_3_28 4.1756906423784735e-5
 u_1_28 dda_3_28 -6.041613073085129e1
 u_1_29 COST 1e0
 u_1_29 dth_2_29 4.1756906423784735e-5
 u_1_29 dda_2_29 -6.041613073085129e1
 u_1_29 dth_3_29 4.1756906423784735e-5
 u_1_29 dda_3_29 -6.041613073085129e1
 u_1_30 COST 1e0
 u_1_30 dth_2_30 4.1756906423784735e-5
 u_1_30 dda_2_30 -6.041613073085129e1
 u_1_30 dth_3_30 4.1756906423784735e-5
 u_1_30 dda_3_30 -6.041613073085129e1
 u_1_31 COST 1e0
 u_1_31 dth_2_31 4.1756906423784735e-5
 u_1_31 dda_2_31 -6.041613073085129e1
 u_1_31 dth_3_31 4.1756906423784735e-5
 u_1_31 dda_3_31 -6.041613073085129e1
 u_1_32 COST 1e0
 u_1_32 dth_2_32 4.1756906423784735e-5
 u_1_32 dda_2_32 -6.041613073085129e1
 u_1_32 dth_3_32 4.1756906423784735e-5
 u_1_32 dda_3_32 -6.041613073085129e1
 u_1_33 COST 1e0
 u_1_33 dth_2_33 4.1756906423784735e-5
 u_1_33 dda_2_33 -6.041613073085129e1
 u_1_33 dth_3_33 4.1756906423784735e-5
 u_1_33 dda_3_33 -6.041613073085129e1
 u_1_34 COST 1e0
 u_1_34 dth_2_34 4.1756906423784735e-5
 u_1_34 dda_2_34 -6.041613073085129e1
 u_1_34 dth_3_34 4.1756906423784735e-5
 u_1_34 dda_3_34 -6.041613073085129e1
 u_1_35 COST 1e0
 u_1_35 dth_2_35 4.1756906423784735e-5
 u_1_35 dda_2_35 -6.041613073085129e1
 u_1_35 dth_3_35 4.1756906423784735e-5
 u_1_35 dda_3_35 -6.041613073085129e1
 u_1_36 COST 1e0
 u_1_36 dth_2_36 4.1756906423784735e-5
 u_1_36 dda_2_36 -6.041613073085129e1
 u_1_36 dth_3_36 4.1756906423784735e-5
 u_1_36 dda_3_36 -6.041613073085129e1
 u_1_37 COST 1e0
 u_1_37 dth_2_37 4.1756906423784735e-5
 u_1_37 dda_2_37 -6.041613073085129e1
 u_1_37 dth_3_37 4.1756906423784735e-5
 u_1_37 dda_3_37 -6.041613073085129e1
 u_1_38 COST 1e0
 u_1_38 dth_2_38 4.1756906423784735e-5
 u_1_38 dda_2_38 -6.041613073085129e1
 u_1_38 dth_3_38 4.1756906423784735e-5
 u_1_38 dda_3_38 -6.041613073085129e1
 u_1_39 COST 1e0
 u_1_39 dth_2_39 4.1756906423784735e-5
 u_1_39 dda_2_39 -6.041613073085129e1
 u_1_39 dth_3_39 4.1756906423784735e-5
 u_1_39 dda_3_39 -6.041613073085129e1
 u_1_40 COST 1e0
 u_1_40 dth_2_40 4.1756906423784735e-5
 u_1_40 dda_2_40 -6.041613073085129e1
 u_1_40 dth_3_40 4.1756906423784735e-5
 u_1_40 dda_3_40 -6.041613073085129e1
 u_1_41 COST 1e0
 u_1_41 dth_2_41 4.1756906423784735e-5
 u_1_41 dda_2_41 -6.041613073085129e1
 u_1_41 dth_3_41 4.1756906423784735e-5
 u_1_41 dda_3_41 -6.041613073085129e1
 u_1_42 COST 1e0
 u_1_42 dth_2_42 4.1756906423784735e-5
 u_1_42 dda_2_42 -6.041613073085129e1
 u_1_42 dth_3_42 4.1756906423784735e-5
 u_1_42 dda_3_42 -6.041613073085129e1
 u_1_43 COST 1e0
 u_1_43 dth_2_43 4.1756906423784735e-5
 u_1_43 dda_2_43 -6.041613073085129e1
 u_1_43 dth_3_43 4.1756906423784735e-5
 u_1_43 dda_3_43 -6.041613073085129e1
 u_1_44 COST 1e0
 u_1_44 dth_2_44 4.1756906423784735e-5
 u_1_44 dda_2_44 -6.041613073085129e1
 u_1_44 dth_3_44 4.1756906423784735e-5
 u_1_44 dda_3_44 -6.041613073085129e1
 u_1_45 COST 1e0
 u_1_45 dth_2_45 4.1756906423784735e-5
 u_1_45 dda_2_45 -6.041613073085129e1
 u_1_45 dth_3_45 4.1756906423784735e-5
 u_1_45 dda_3_45 -6.041613073085129e1
 u_1_46 COST 1e0
 u_1_46 dth_2_46 4.1756906423784735e-5
 u_1_46 dda_2_46 -6.041613073085129e1
 u_1_46 dth_3_46 4.1756906423784735e-5
 u_1_46 dda_3_46 -6.041613073085129e1
 u_1_47 COST 1e0
 u_1_47 dth_2_47 4.1756906423784735e-5
 u_1_47 dda_2_47 -6.041613073085129e1
 u_1_47 dth_3_47 4.1756906423784735e-5
 u_1_47 dda_3_47 -6.041613073085129e1
 u_1_48 COST 1e0
 u_1_48 dth_2_48 4.1756906423784735e-5
 u_1_48 dda_2_48 -6.041613073085129e1
 u_1_48 dth_3_48 4.1756906423784735e-5
 u_1_48 dda_3_48 -6.041613073085129e1
 u_1_49 COST 1e0
 u_1_49 dth_2_49 4.1756906423784735e-5
 u_1_49 dda_2_49 -6.041613073085129e1
 u_1_49 dth_3_49 4.1756906423784735e-5
 u_1_49 dda_3_49 -6.041613073085129e1
 u_1_50 COST 1e0
 u_1_50 dth_2_50 4.1756906423784735e-5
 u_1_50 dda_2_50 -6.041613073085129e1
 u_1_50 dth_3_50 4.1756906423784735e-5
 u_1_50 dda_3_50 -6.041613073085129e1
 u_1_51 COST 1e0
 u_1_51 dth_2_51 4.1756906423784735e-5
 u_1_51 dda_2_51 -6.041613073085129e1
 u_1_51 dth_3_51 4.1756906423784735e-5
 u_1_51 dda_3_51 -6.041613073085129e1
 u_1_52 COST 1e0
 u_1_52 dth_2_52 4.1756906423784735e-5
 u_1_52 dda_2_52 -6.041613073085129e1
 u_1_52 dth_3_52 4.1756906423784735e-5
 u_1_52 dda_3_52 -6.041613073085129e1
 u_1_53 COST 1e0
 u_1_53 dth_2_53 4.1756906423784735e-5
 u_1_53 dda_2_53 -6.041613073085129e1
 u_1_53 dth_3_53 4.1756906423784735e-5
 u_1_53 dda_3_53 -6.041613073085129e1
 u_1_54 COST 1e0
 u_1_54 dth_2_54 4.1756906423784735e-5
 u_1_54 dda_2_54 -6.041613073085129e1
 u_1_54 dth_3_54 4.1756906423784735e-5
 u_1_54 dda_3_54 -6.041613073085129e1
 u_1_55 COST 1e0
 u_1_55 dth_2_55 4.1756906423784735e-5
 u_1_55 dda_2_55 -6.041613073085129e1
 u_1_55 dth_3_55 4.1756906423784735e-5
 u_1_55 dda_3_55 -6.041613073085129e1
 u_1_56 COST 1e0
 u_1_56 dth_2_56 4.1756906423784735e-5
 u_1_56 dda_2_56 -6.041613073085129e1
 u_1_56 dth_3_56 4.1756906423784735e-5
 u_1_56 dda_3_56 -6.041613073085129e1
 u_1_57 COST 1e0
 u_1_57 dth_2_57 4.1756906423784735e-5
 u_1_57 dda_2_57 -6.041613073085129e1
 u_1_57 dth_3_57 4.1756906423784735e-5
 u_1_57 dda_3_57 -6.041613073085129e1
 u_1_58 COST 1e0
 u_1_58 dth_2_58 4.1756906423784735e-5
 u_1_58 dda_2_58 -6.041613073085129e1
 u_1_58 dth_3_58 4.1756906423784735e-5
 u_1_58 dda_3_58 -6.041613073085129e1
 u_1_59 COST 1e0
 u_1_59 dth_2_59 4.1756906423784735e-5
 u_1_59 dda_2_59 -6.041613073085129e1
 u_1_59 dth_3_59 4.1756906423784735e-5
 u_1_59 dda_3_59 -6.041613073085129e1
 u_1_60 COST 1e0
 u_1_60 dth_2_60 4.1756906423784735e-5
 u_1_60 dda_2_60 -6.041613073085129e1
 u_1_60 dth_3_60 4.1756906423784735e-5
 u_1_60 dda_3_60 -6.041613073085129e1
 u_1_61 COST 1e0
 u_1_61 dth_2_61 4.1756906423784735e-5
 u_1_61 dda_2_61 -6.041613073085129e1
 u_1_61 dth_3_61 4.1756906423784735e-5
 u_1_61 dda_3_61 -6.041613073085129e1
 u_1_62 COST 1e0
 u_1_62 dth_2_62 4.1756906423784735e-5
 u_1_62 dda_2_62 -6.041613073085129e1
 u_1_62 dth_3_62 4.1756906423784735e-5
 u_1_62 dda_3_62 -6.041613073085129e1
 u_1_63 COST 1e0
 u_1_63 dth_2_63 4.1756906423784735e-5
 u_1_63 dda_2_63 -6.041613073085129e1
 u_1_63 dth_3_63 4.1756906423784735e-5
 u_1_63 dda_3_63 -6.041613073085129e1
 u_1_64 COST 1e0
 u_1_64 dth_2_64 4.1756906423784735e-5
 u_1_64 dda_2_64 -6.041613073085129e1
 u_1_64 dth_3_64 4.1756906423784735e-5
 u_1_64 dda_3_64 -6.041613073085129e1
 u_1_65 COST 1e0
 u_1_65 dth_2_65 4.1756906423784735e-5
 u_1_65 dda_2_65 -6.041613073085129e1
 u_1_65 dth_3_65 4.1756906423784735e-5
 u_1_65 dda_3_65 -6.041613073085129e1
 u_1_66 COST 1e0
 u_1_66 dth_2_66 4.1756906423784735e-5
 u_1_66 dda_2_66 -6.041613073085129e1
 u_1_66 dth_3_66 4.1756906423784735e-5
 u_1_66 dda_3_66 -6.041613073085129e1
 u_1_67 COST 1e0
 u_1_67 dth_2_67 4.1756906423784735e-5
 u_1_67 dda_2_67 -6.041613073085129e1
 u_1_67 dth_3_67 4.1756906423784735e-5
 u_1_67 dda_3_67 -6.041613073085129e1
 u_1_68 COST 1e0
 u_1_68 dth_2_68 4.1756906423784735e-5
 u_1_68 dda_2_68 -6.041613073085129e1
 u_1_68 dth_3_68 4.1756906423784735e-5
 u_1_68 dda_3_68 -6.041613073085129e1
 u_1_69 COST 1e0
 u_1_69 dth_2_69 4.1756906423784735e-5
 u_1_69 dda_2_69 -6.041613073085129e1
 u_1_69 dth_3_69 4.1756906423784735e-5
 u_1_69 dda_3_69 -6.041613073085129e1
 u_1_70 COST 1e0
 u_1_70 dth_2_70 4.1756906423784735e-5
 u_1_70 dda_2_70 -6.041613073085129e1
 u_1_70 dth_3_70 4.1756906423784735e-5
 u_1_70 dda_3_70 -6.041613073085129e1
 u_1_71 COST 1e0
 u_1_71 dth_2_71 4.1756906423784735e-5
 u_1_71 dda_2_71 -6.041613073085129e1
 u_1_71 dth_3_71 4.1756906423784735e-5
 u_1_71 dda_3_71 -6.041613073085129e1
 u_1_72 COST 1e0
 u_1_72 dth_2_72 4.1756906423784735e-5
 u_1_72 dda_2_72 -6.041613073085129e1
 u_1_72 dth_3_72 4.1756906423784735e-5
 u_1_72 dda_3_72 -6.041613073085129e1
 u_1_73 COST 1e0
 u_1_73 dth_2_73 4.1756906423784735e-5
 u_1_73 dda_2_73 -6.041613073085129e1
 u_1_73 dth_3_73 4.1756906423784735e-5
 u_1_73 dda_3_73 -6.041613073085129e1
 u_1_74 COST 1e0
 u_1_74 dth_2_74 4.1756906423784735e-5
 u_1_74 dda_2_74 -6.041613073085129e1
 u_1_74 dth_3_74 4.1756906423784735e-5
 u_1_74 dda_3_74 -6.041613073085129e1
 u_1_75 COST 1e0
 u_1_75 dth_2_75 4.1756906423784735e-5
 u_1_75 dda_2_75 -6.041613073085129e1
 u_1_75 dth_3_75 4.1756906423784735e-5
 u_1_75 dda_3_75 -6.041613073085129e1
 u_1_76 COST 1e0
 u_1_76 dth_2_76 4.1756906423784735e-5
 u_1_76 dda_2_76 -6.041613073085129e1
 u_1_76 dth_3_76 4.1756906423784735e-5
 u_1_76 dda_3_76 -6.041613073085129e1
 u_1_77 COST 1e0
 u_1_77 dth_2_77 4.1756906423784735e-5
 u_1_77 dda_2_77 -6.041613073085129e1
 u_1_77 dth_3_77 4.1756906423784735e-5
 u_1_77 dda_3_77 -6.041613073085129e1
 u_1_78 COST 1e0
 u_1_78 dth_2_78 4.1756906423784735e-5
 u_1_78 dda_2_78 -6.041613073085129e1
 u_1_78 dth_3_78 4.1756906423784735e-5
 u_1_78 dda_3_78 -6.041613073085129e1
 u_1_79 COST 1e0
 u_1_79 dth_2_79 4.1756906423784735e-5
 u_1_79 dda_2_79 -6.041613073085129e1
 u_1_79 dth_3_79 4.1756906423784735e-5
 u_1_79 dda_3_79 -6.041613073085129e1
 u_1_80 COST 1e0
 u_1_80 dth_2_80 4.1756906423784735e-5
 u_1_80 dda_2_80 -6.041613073085129e1
 u_1_80 dth_3_80 4.1756906423784735e-5
 u_1_80 dda_3_80 -6.041613073085129e1
 u_1_81 COST 1e0
 u_1_81 dth_2_81 4.1756906423784735e-5
 u_1_81 dda_2_81 -6.041613073085129e1
 u_1_81 dth_3_81 4.1756906423784735e-5
 u_1_81 dda_3_81 -6.041613073085129e1
 u_1_82 COST 1e0
 u_1_82 dth_2_82 4.1756906423784735e-5
 u_1_82 dda_2_82 -6.041613073085129e1
 u_1_82 dth_3_82 4.1756906423784735e-5
 u_1_82 dda_3_82 -6.041613073085129e1
 u_1_83 COST 1e0
 u_1_83 dth_2_83 4.1756906423784735e-5
 u_1_83 dda_2_83 -6.041613073085129e1
 u_1_83 dth_3_83 4.1756906423784735e-5
 u_1_83 dda_3_83 -6.041613073085129e1
 u_1_84 COST 1e0
 u_1_84 dth_2_84 4.1756906423784735e-5
 u_1_84 dda_2_84 -6.041613073085129e1
 u_1_84 dth_3_84 4.1756906423784735e-5
 u_1_84 dda_3_84 -6.041613073085129e1
 u_1_85 COST 1e0
 u_1_85 dth_2_85 4.1756906423784735e-5
 u_1_85 dda_2_85 -6.041613073085129e1
 u_1_85 dth_3_85 4.1756906423784735e-5
 u_1_85 dda_3_85 -6.041613073085129e1
 u_1_86 COST 1e0
 u_1_86 dth_2_86 4.1756906423784735e-5
 u_1_86 dda_2_86 -6.041613073085129e1
 u_1_86 dth_3_86 4.1756906423784735e-5
 u_1_86 dda_3_86 -6.041613073085129e1
 u_1_87 COST 1e0
 u_1_87 dth_2_87 4.1756906423784735e-5
 u_1_87 dda_2_87 -6.041613073085129e1
 u_1_87 dth_3_87 4.1756906423784735e-5
 u_1_87 dda_3_87 -6.041613073085129e1
 u_1_88 COST 1e0
 u_1_88 dth_2_88 4.1756906423784735e-5
 u_1_88 dda_2_88 -6.041613073085129e1
 u_1_88 dth_3_88 4.1756906423784735e-5
 u_1_88 dda_3_88 -6.041613073085129e1
 u_1_89 COST 1e0
 u_1_89 dth_2_89 4.1756906423784735e-5
 u_1_89 dda_2_89 -6.041613073085129e1
 u_1_89 dth_3_89 4.1756906423784735e-5
 u_1_89 dda_3_89 -6.041613073085129e1
 u_1_90 COST 1e0
 u_1_90 dth_2_90 4.1756906423784735e-5
 u_1_90 dda_2_90 -6.041613073085129e1
 u_1_90 dth_3_90 4.1756906423784735e-5
 u_1_90 dda_3_90 -6.041613073085129e1
 u_1_91 COST 1e0
 u_1_91 dth_2_91 4.1756906423784735e-5
 u_1_91 dda_2_91 -6.041613073085129e1
 u_1_91 dth_3_91 4.1756906423784735e-5
 u_1_91 dda_3_91 -6.041613073085129e1
 u_1_92 COST 1e0
 u_1_92 dth_2_92 4.1756906423784735e-5
 u_1_92 dda_2_92 -6.041613073085129e1
 u_1_92 dth_3_92 4.1756906423784735e-5
 u_1_92 dda_3_92 -6.041613073085129e1
 u_1_93 COST 1e0
 u_1_93 dth_2_93 4.1756906423784735e-5
 u_1_93 dda_2_93 -6.041613073085129e1
 u_1_93 dth_3_93 4.1756906423784735e-5
 u_1_93 dda_3_93 -6.041613073085129e1
 u_1_94 COST 1e0
 u_1_94 dth_2_94 4.1756906423784735e-5
 u_1_94 dda_2_94 -6.041613073085129e1
 u_1_94 dth_3_94 4.1756906423784735e-5
 u_1_94 dda_3_94 -6.041613073085129e1
 u_1_95 COST 1e0
 u_1_95 dth_2_95 4.1756906423784735e-5
 u_1_95 dda_2_95 -6.041613073085129e1
 u_1_95 dth_3_95 4.1756906423784735e-5
 u_1_95 dda_3_95 -6.041613073085129e1
 u_1_96 COST 1e0
 u_1_96 dth_2_96 4.1756906423784735e-5
 u_1_96 dda_2_96 -6.041613073085129e1
 u_1_96 dth_3_96 4.1756906423784735e-5
 u_1_96 dda_3_96 -6.041613073085129e1
 u_1_97 COST 1e0
 u_1_97 dth_2_97 4.1756906423784735e-5
 u_1_97 dda_2_97 -6.041613073085129e1
 u_1_97 dth_3_97 4.1756906423784735e-5
 u_1_97 dda_3_97 -6.041613073085129e1
 u_1_98 COST 1e0
 u_1_98 dth_2_98 4.1756906423784735e-5
 u_1_98 dda_2_98 -6.041613073085129e1
 u_1_98 dth_3_98 4.1756906423784735e-5
 u_1_98 dda_3_98 -6.041613073085129e1
 u_1_99 COST 1e0
 u_1_99 dth_2_99 4.1756906423784735e-5
 u_1_99 dda_2_99 -6.041613073085129e1
 u_1_99 dth_3_99 4.1756906423784735e-5
 u_1_99 dda_3_99 -6.041613073085129e1
 u_1_100 COST 1e0
 u_1_100 dth_2_100 4.1756906423784735e-5
 u_1_100 dda_2_100 -6.041613073085129e1
 u_1_100 dth_3_100 4.1756906423784735e-5
 u_1_100 dda_3_100 -6.041613073085129e1
 u_1_101 COST 1e0
 u_1_101 dth_2_101 4.1756906423784735e-5
 u_1_101 dda_2_101 -6.041613073085129e1
 u_1_101 dth_3_101 4.1756906423784735e-5
 u_1_101 dda_3_101 -6.041613073085129e1
 u_1_102 COST 1e0
 u_1_102 dth_2_102 4.1756906423784735e-5
 u_1_102 dda_2_102 -6.041613073085129e1
 u_1_102 dth_3_102 4.1756906423784735e-5
 u_1_102 dda_3_102 -6.041613073085129e1
 u_1_103 COST 1e0
 u_1_103 dth_2_103 4.1756906423784735e-5
 u_1_103 dda_2_103 -6.041613073085129e1
 u_1_103 dth_3_103 4.1756906423784735e-5
 u_1_103 dda_3_103 -6.041613073085129e1
 u_1_104 COST 1e0
 u_1_104 dth_2_104 4.1756906423784735e-5
 u_1_104 dda_2_104 -6.041613073085129e1
 u_1_104 dth_3_104 4.1756906423784735e-5
 u_1_104 dda_3_104 -6.041613073085129e1
 u_1_105 COST 1e0
 u_1_105 dth_2_105 4.1756906423784735e-5
 u_1_105 dda_2_105 -6.041613073085129e1
 u_1_105 dth_3_105 4.1756906423784735e-5
 u_1_105 dda_3_105 -6.041613073085129e1
 u_1_106 COST 1e0
 u_1_106 dth_2_106 4.1756906423784735e-5
 u_1_106 dda_2_106 -6.041613073085129e1
 u_1_106 dth_3_106 4.1756906423784735e-5
 u_1_106 dda_3_106 -6.041613073085129e1
 u_1_107 COST 1e0
 u_1_107 dth_2_107 4.1756906423784735e-5
 u_1_107 dda_2_107 -6.041613073085129e1
 u_1_107 dth_3_107 4.1756906423784735e-5
 u_1_107 dda_3_107 -6.041613073085129e1
 u_1_108 COST 1e0
 u_1_108 dth_2_108 4.1756906423784735e-5
 u_1_108 dda_2_108 -6.041613073085129e1
 u_1_108 dth_3_108 4.1756906423784735e-5
 u_1_108 dda_3_108 -6.041613073085129e1
 u_1_109 COST 1e0
 u_1_109 dth_2_109 4.1756906423784735e-5
 u_1_109 dda_2_109 -6.041613073085129e1
 u_1_109 dth_3_109 4.1756906423784735e-5
 u_1_109 dda_3_109 -6.041613073085129e1
 u_1_110 COST 1e0
 u_1_110 dth_2_110 4.1756906423784735e-5
 u_1_110 dda_2_110 -6.041613073085129e1
 u_1_110 dth_3_110 4.1756906423784735e-5
 u_1_110 dda_3_110 -6.041613073085129e1
 u_1_111 COST 1e0
 u_1_111 dth_2_111 4.1756906423784735e-5
 u_1_111 dda_2_111 -6.041613073085129e1
 u_1_111 dth_3_111 4.1756906423784735e-5
 u_1_111 dda_3_111 -6.041613073085129e1
 u_1_112 COST 1e0
 u_1_112 dth_2_112 4.1756906423784735e-5
 u_1_112 dda_2_112 -6.041613073085129e1
 u_1_112 dth_3_112 4.1756906423784735e-5
 u_1_112 dda_3_112 -6.041613073085129e1
 u_1_113 COST 1e0
 u_1_113 dth_2_113 4.1756906423784735e-5
 u_1_113 dda_2_113 -6.041613073085129e1
 u_1_113 dth_3_113 4.1756906423784735e-5
 u_1_113 dda_3_113 -6.041613073085129e1
 u_1_114 COST 1e0
 u_1_114 dth_2_114 4.1756906423784735e-5
 u_1_114 dda_2_114 -6.041613073085129e1
 u_1_114 dth_3_114 4.1756906423784735e-5
 u_1_114 dda_3_114 -6.041613073085129e1
 u_1_115 COST 1e0
 u_1_115 dth_2_115 4.1756906423784735e-5
 u_1_115 dda_2_115 -6.041613073085129e1
 u_1_115 dth_3_115 4.1756906423784735e-5
 u_1_115 dda_3_115 -6.041613073085129e1
 u_1_116 COST 1e0
 u_1_116 dth_2_116 4.1756906423784735e-5
 u_1_116 dda_2_116 -6.041613073085129e1
 u_1_116 dth_3_116 4.1756906423784735e-5
 u_1_116 dda_3_116 -6.041613073085129e1
 u_1_117 COST 1e0
 u_1_117 dth_2_117 4.1756906423784735e-5
 u_1_117 dda_2_117 -6.041613073085129e1
 u_1_117 dth_3_117 4.1756906423784735e-5
 u_1_117 dda_3_117 -6.041613073085129e1
 u_1_118 COST 1e0
 u_1_118 dth_2_118 4.1756906423784735e-5
 u_1_118 dda_2_118 -6.041613073085129e1
 u_1_118 dth_3_118 4.1756906423784735e-5
 u_1_118 dda_3_118 -6.041613073085129e1
 u_1_119 COST 1e0
 u_1_119 dth_2_119 4.1756906423784735e-5
 u_1_119 dda_2_119 -6.041613073085129e1
 u_1_119 dth_3_119 4.1756906423784735e-5
 u_1_119 dda_3_119 -6.041613073085129e1
 u_1_120 COST 1e0
 u_1_120 dth_2_120 4.1756906423784735e-5
 u_1_120 dda_2_120 -6.041613073085129e1
 u_1_120 dth_3_120 4.1756906423784735e-5
 u_1_120 dda_3_120 -6.041613073085129e1
 u_1_121 COST 1e0
 u_1_121 dth_2_121 4.1756906423784735e-5
 u_1_121 dda_2_121 -6.041613073085129e1
 u_1_121 dth_3_121 4.1756906423784735e-5
 u_1_121 dda_3_121 -6.041613073085129e1
 u_1_122 COST 1e0
 u_1_122 dth_2_122 4.1756906423784735e-5
 u_1_122 dda_2_122 -6.041613073085129e1
 u_1_122 dth_3_122 4.1756906423784735e-5
 u_1_122 dda_3_122 -6.041613073085129e1
 u_1_123 COST 1e0
 u_1_123 dth_2_123 4.1756906423784735e-5
 u_1_123 dda_2_123 -6.041613073085129e1
 u_1_123 dth_3_123 4.1756906423784735e-5
 u_1_123 dda_3_123 -6.041613073085129e1
 u_1_124 COST 1e0
 u_1_124 dth_2_124 4.1756906423784735e-5
 u_1_124 dda_2_124 -6.041613073085129e1
 u_1_124 dth_3_124 4.1756906423784735e-5
 u_1_124 dda_3_124 -6.041613073085129e1
 u_1_125 COST 1e0
 u_1_125 dth_2_125 4.1756906423784735e-5
 u_1_125 dda_2_125 -6.041613073085129e1
 u_1_125 dth_3_125 4.1756906423784735e-5
 u_1_125 dda_3_125 -6.041613073085129e1
 u_1_126 COST 1e0
 u_1_126 dth_2_126 4.1756906423784735e-5
 u_1_126 dda_2_126 -6.041613073085129e1
 u_1_126 dth_3_126 4.1756906423784735e-5
 u_1_126 dda_3_126 -6.041613073085129e1
 u_1_127 COST 1e0
 u_1_127 dth_2_127 4.1756906423784735e-5
 u_1_127 dda_2_127 -6.041613073085129e1
 u_1_127 dth_3_127 4.1756906423784735e-5
 u_1_127 dda_3_127 -6.041613073085129e1
 u_1_128 COST 1e0
 u_1_128 dth_2_128 4.1756906423784735e-5
 u_1_128 dda_2_128 -6.041613073085129e1
 u_1_128 dth_3_128 4.1756906423784735e-5
 u_1_128 dda_3_128 -6.041613073085129e1
 u_1_129 COST 1e0
 u_1_129 dth_2_129 4.1756906423784735e-5
 u_1_129 dda_2_129 -6.041613073085129e1
 u_1_129 dth_3_129 4.1756906423784735e-5
 u_1_129 dda_3_129 -6.041613073085129e1
 u_1_130 COST 1e0
 u_1_130 dth_2_130 4.1756906423784735e-5
 u_1_130 dda_2_130 -6.041613073085129e1
 u_1_130 dth_3_130 4.1756906423784735e-5
 u_1_130 dda_3_130 -6.041613073085129e1
 u_1_131 COST 1e0
 u_1_131 dth_2_131 4.1756906423784735e-5
 u_1_131 dda_2_131 -6.041613073085129e1
 u_1_131 dth_3_131 4.1756906423784735e-5
 u_1_131 dda_3_131 -6.041613073085129e1
 u_1_132 COST 1e0
 u_1_132 dth_2_132 4.1756906423784735e-5
 u_1_132 dda_2_132 -6.041613073085129e1
 u_1_132 dth_3_132 4.1756906423784735e-5
 u_1_132 dda_3_132 -6.041613073085129e1
 u_1_133 COST 1e0
 u_1_133 dth_2_133 4.1756906423784735e-5
 u_1_133 dda_2_133 -6.041613073085129e1
 u_1_133 dth_3_133 4.1756906423784735e-5
 u_1_133 dda_3_133 -6.041613073085129e1
 u_1_134 COST 1e0
 u_1_134 dth_2_134 4.1756906423784735e-5
 u_1_134 dda_2_134 -6.041613073085129e1
 u_1_134 dth_3_134 4.1756906423784735e-5
 u_1_134 dda_3_134 -6.041613073085129e1
 u_1_135 COST 1e0
 u_1_135 dth_2_135 4.1756906423784735e-5
 u_1_135 dda_2_135 -6.041613073085129e1
 u_1_135 dth_3_135 4.1756906423784735e-5
 u_1_135 dda_3_135 -6.041613073085129e1
 u_1_136 COST 1e0
 u_1_136 dth_2_136 4.1756906423784735e-5
 u_1_136 dda_2_136 -6.041613073085129e1
 u_1_136 dth_3_136 4.1756906423784735e-5
 u_1_136 dda_3_136 -6.041613073085129e1
 u_1_137 COST 1e0
 u_1_137 dth_2_137 4.1756906423784735e-5
 u_1_137 dda_2_137 -6.041613073085129e1
 u_1_137 dth_3_137 4.1756906423784735e-5
 u_1_137 dda_3_137 -6.041613073085129e1
 u_1_138 COST 1e0
 u_1_138 dth_2_138 4.1756906423784735e-5
 u_1_138 dda_2_138 -6.041613073085129e1
 u_1_138 dth_3_138 4.1756906423784735e-5
 u_1_138 dda_3_138 -6.041613073085129e1
 u_1_139 COST 1e0
 u_1_139 dth_2_139 4.1756906423784735e-5
 u_1_139 dda_2_139 -6.041613073085129e1
 u_1_139 dth_3_139 4.1756906423784735e-5
 u_1_139 dda_3_139 -6.041613073085129e1
 u_1_140 COST 1e0
 u_1_140 dth_2_140 4.1756906423784735e-5
 u_1_140 dda_2_140 -6.041613073085129e1
 u_1_140 dth_3_140 4.1756906423784735e-5
 u_1_140 dda_3_140 -6.041613073085129e1
 u_1_141 COST 1e0
 u_1_141 dth_2_141 4.1756906423784735e-5
 u_1_141 dda_2_141 -6.041613073085129e1
 u_1_141 dth_3_141 4.1756906423784735e-5
 u_1_141 dda_3_141 -6.041613073085129e1
 u_1_142 COST 1e0
 u_1_142 dth_2_142 4.1756906423784735e-5
 u_1_142 dda_2_142 -6.041613073085129e1
 u_1_142 dth_3_142 4.1756906423784735e-5
 u_1_142 dda_3_142 -6.041613073085129e1
 u_1_143 COST 1e0
 u_1_143 dth_2_143 4.1756906423784735e-5
 u_1_143 dda_2_143 -6.041613073085129e1
 u_1_143 dth_3_143 4.1756906423784735e-5
 u_1_143 dda_3_143 -6.041613073085129e1
 u_1_144 COST 1e0
 u_1_144 dth_2_144 4.1756906423784735e-5
 u_1_144 dda_2_144 -6.041613073085129e1
 u_1_144 dth_3_144 4.1756906423784735e-5
 u_1_144 dda_3_144 -6.041613073085129e1
 u_1_145 COST 1e0
 u_1_145 dth_2_145 4.1756906423784735e-5
 u_1_145 dda_2_145 -6.041613073085129e1
 u_1_145 dth_3_145 4.1756906423784735e-5
 u_1_145 dda_3_145 -6.041613073085129e1
 u_1_146 COST 1e0
 u_1_146 dth_2_146 4.1756906423784735e-5
 u_1_146 dda_2_146 -6.041613073085129e1
 u_1_146 dth_3_146 4.1756906423784735e-5
 u_1_146 dda_3_146 -6.041613073085129e1
 u_1_147 COST 1e0
 u_1_147 dth_2_147 4.1756906423784735e-5
 u_1_147 dda_2_147 -6.041613073085129e1
 u_1_147 dth_3_147 4.1756906423784735e-5
 u_1_147 dda_3_147 -6.041613073085129e1
 u_1_148 COST 1e0
 u_1_148 dth_2_148 4.1756906423784735e-5
 u_1_148 dda_2_148 -6.041613073085129e1
 u_1_148 dth_3_148 4.1756906423784735e-5
 u_1_148 dda_3_148 -6.041613073085129e1
 u_1_149 COST 1e0
 u_1_149 dth_2_149 4.1756906423784735e-5
 u_1_149 dda_2_149 -6.041613073085129e1
 u_1_149 dth_3_149 4.1756906423784735e-5
 u_1_149 dda_3_149 -6.041613073085129e1
 u_1_150 COST 1e0
 u_1_150 dth_2_150 4.1756906423784735e-5
 u_1_150 dda_2_150 -6.041613073085129e1
 u_1_150 dth_3_150 4.1756906423784735e-5
 u_1_150 dda_3_150 -6.041613073085129e1
 u_1_151 COST 1e0
 u_1_151 dth_2_151 4.1756906423784735e-5
 u_1_151 dda_2_151 -6.041613073085129e1
 u_1_151 dth_3_151 4.1756906423784735e-5
 u_1_151 dda_3_151 -6.041613073085129e1
 u_1_152 COST 1e0
 u_1_152 dth_2_152 4.1756906423784735e-5
 u_1_152 dda_2_152 -6.041613073085129e1
 u_1_152 dth_3_152 4.1756906423784735e-5
 u_1_152 dda_3_152 -6.041613073085129e1
 u_1_153 COST 1e0
 u_1_153 dth_2_153 4.1756906423784735e-5
 u_1_153 dda_2_153 -6.041613073085129e1
 u_1_153 dth_3_153 4.1756906423784735e-5
 u_1_153 dda_3_153 -6.041613073085129e1
 u_1_154 COST 1e0
 u_1_154 dth_2_154 4.1756906423784735e-5
 u_1_154 dda_2_154 -6.041613073085129e1
 u_1_154 dth_3_154 4.1756906423784735e-5
 u_1_154 dda_3_154 -6.041613073085129e1
 u_1_155 COST 1e0
 u_1_155 dth_2_155 4.1756906423784735e-5
 u_1_155 dda_2_155 -6.041613073085129e1
 u_1_155 dth_3_155 4.1756906423784735e-5
 u_1_155 dda_3_155 -6.041613073085129e1
 u_1_156 COST 1e0
 u_1_156 dth_2_156 4.1756906423784735e-5
 u_1_156 dda_2_156 -6.041613073085129e1
 u_1_156 dth_3_156 4.1756906423784735e-5
 u_1_156 dda_3_156 -6.041613073085129e1
 u_1_157 COST 1e0
 u_1_157 dth_2_157 4.1756906423784735e-5
 u_1_157 dda_2_157 -6.041613073085129e1
 u_1_157 dth_3_157 4.1756906423784735e-5
 u_1_157 dda_3_157 -6.041613073085129e1
 u_1_158 COST 1e0
 u_1_158 dth_2_158 4.1756906423784735e-5
 u_1_158 dda_2_158 -6.041613073085129e1
 u_1_158 dth_3_158 4.1756906423784735e-5
 u_1_158 dda_3_158 -6.041613073085129e1
 u_1_159 COST 1e0
 u_1_159 dth_2_159 4.1756906423784735e-5
 u_1_159 dda_2_159 -6.041613073085129e1
 u_1_159 dth_3_159 4.1756906423784735e-5
 u_1_159 dda_3_159 -6.041613073085129e1
 u_1_160 COST 1e0
 u_1_160 dth_2_160 4.1756906423784735e-5
 u_1_160 dda_2_160 -6.041613073085129e1
 u_1_160 dth_3_160 4.1756906423784735e-5
 u_1_160 dda_3_160 -6.041613073085129e1
 u_1_161 COST 1e0
 u_1_161 dth_2_161 4.1756906423784735e-5
 u_1_161 dda_2_161 -6.041613073085129e1
 u_1_161 dth_3_161 4.1756906423784735e-5
 u_1_161 dda_3_161 -6.041613073085129e1
 u_1_162 COST 1e0
 u_1_162 dth_2_162 4.1756906423784735e-5
 u_1_162 dda_2_162 -6.041613073085129e1
 u_1_162 dth_3_162 4.1756906423784735e-5
 u_1_162 dda_3_162 -6.041613073085129e1
 u_1_163 COST 1e0
 u_1_163 dth_2_163 4.1756906423784735e-5
 u_1_163 dda_2_163 -6.041613073085129e1
 u_1_163 dth_3_163 4.1756906423784735e-5
 u_1_163 dda_3_163 -6.041613073085129e1
 u_1_164 COST 1e0
 u_1_164 dth_2_164 4.1756906423784735e-5
 u_1_164 dda_2_164 -6.041613073085129e1
 u_1_164 dth_3_164 4.1756906423784735e-5
 u_1_164 dda_3_164 -6.041613073085129e1
 u_1_165 COST 1e0
 u_1_165 dth_2_165 4.1756906423784735e-5
 u_1_165 dda_2_165 -6.041613073085129e1
 u_1_165 dth_3_165 4.1756906423784735e-5
 u_1_165 dda_3_165 -6.041613073085129e1
 u_1_166 COST 1e0
 u_1_166 dth_2_166 4.1756906423784735e-5
 u_1_166 dda_2_166 -6.041613073085129e1
 u_1_166 dth_3_166 4.1756906423784735e-5
 u_1_166 dda_3_166 -6.041613073085129e1
 u_1_167 COST 1e0
 u_1_167 dth_2_167 4.1756906423784735e-5
 u_1_167 dda_2_167 -6.041613073085129e1
 u_1_167 dth_3_167 4.1756906423784735e-5
 u_1_167 dda_3_167 -6.041613073085129e1
 u_1_168 COST 1e0
 u_1_168 dth_2_168 4.1756906423784735e-5
 u_1_168 dda_2_168 -6.041613073085129e1
 u_1_168 dth_3_168 4.1756906423784735e-5
 u_1_168 dda_3_168 -6.041613073085129e1
 u_1_169 COST 1e0
 u_1_169 dth_2_169 4.1756906423784735e-5
 u_1_169 dda_2_169 -6.041613073085129e1
 u_1_169 dth_3_169 4.1756906423784735e-5
 u_1_169 dda_3_169 -6.041613073085129e1
 u_1_170 COST 1e0
 u_1_170 dth_2_170 4.1756906423784735e-5
 u_1_170 dda_2_170 -6.041613073085129e1
 u_1_170 dth_3_170 4.1756906423784735e-5
 u_1_170 dda_3_170 -6.041613073085129e1
 u_1_171 COST 1e0
 u_1_171 dth_2_171 4.1756906423784735e-5
 u_1_171 dda_2_171 -6.041613073085129e1
 u_1_171 dth_3_171 4.1756906423784735e-5
 u_1_171 dda_3_171 -6.041613073085129e1
 u_1_172 COST 1e0
 u_1_172 dth_2_172 4.1756906423784735e-5
 u_1_172 dda_2_172 -6.041613073085129e1
 u_1_172 dth_3_172 4.1756906423784735e-5
 u_1_172 dda_3_172 -6.041613073085129e1
 u_1_173 COST 1e0
 u_1_173 dth_2_173 4.1756906423784735e-5
 u_1_173 dda_2_173 -6.041613073085129e1
 u_1_173 dth_3_173 4.1756906423784735e-5
 u_1_173 dda_3_173 -6.041613073085129e1
 u_1_174 COST 1e0
 u_1_174 dth_2_174 4.1756906423784735e-5
 u_1_174 dda_2_174 -6.041613073085129e1
 u_1_174 dth_3_174 4.1756906423784735e-5
 u_1_174 dda_3_174 -6.041613073085129e1
 u_1_175 COST 1e0
 u_1_175 dth_2_175 4.1756906423784735e-5
 u_1_175 dda_2_175 -6.041613073085129e1
 u_1_175 dth_3_175 4.1756906423784735e-5
 u_1_175 dda_3_175 -6.041613073085129e1
 u_1_176 COST 1e0
 u_1_176 dth_2_176 4.1756906423784735e-5
 u_1_176 dda_2_176 -6.041613073085129e1
 u_1_176 dth_3_176 4.1756906423784735e-5
 u_1_176 dda_3_176 -6.041613073085129e1
 u_1_177 COST 1e0
 u_1_177 dth_2_177 4.1756906423784735e-5
 u_1_177 dda_2_177 -6.041613073085129e1
 u_1_177 dth_3_177 4.1756906423784735e-5
 u_1_177 dda_3_177 -6.041613073085129e1
 u_1_178 COST 1e0
 u_1_178 dth_2_178 4.1756906423784735e-5
 u_1_178 dda_2_178 -6.041613073085129e1
 u_1_178 dth_3_178 4.1756906423784735e-5
 u_1_178 dda_3_178 -6.041613073085129e1
 u_1_179 COST 1e0
 u_1_179 dth_2_179 4.1756906423784735e-5
 u_1_179 dda_2_179 -6.041613073085129e1
 u_1_179 dth_3_179 4.1756906423784735e-5
 u_1_179 dda_3_179 -6.041613073085129e1
 u_1_180 COST 1e0
 u_1_180 dth_2_180 4.1756906423784735e-5
 u_1_180 dda_2_180 -6.041613073085129e1
 u_1_180 dth_3_180 4.1756906423784735e-5
 u_1_180 dda_3_180 -6.041613073085129e1
 u_1_181 COST 1e0
 u_1_181 dth_2_181 4.1756906423784735e-5
 u_1_181 dda_2_181 -6.041613073085129e1
 u_1_181 dth_3_181 4.1756906423784735e-5
 u_1_181 dda_3_181 -6.041613073085129e1
 u_1_182 COST 1e0
 u_1_182 dth_2_182 4.1756906423784735e-5
 u_1_182 dda_2_182 -6.041613073085129e1
 u_1_182 dth_3_182 4.1756906423784735e-5
 u_1_182 dda_3_182 -6.041613073085129e1
 u_1_183 COST 1e0
 u_1_183 dth_2_183 4.1756906423784735e-5
 u_1_183 dda_2_183 -6.041613073085129e1
 u_1_183 dth_3_183 4.1756906423784735e-5
 u_1_183 dda_3_183 -6.041613073085129e1
 u_1_184 COST 1e0
 u_1_184 dth_2_184 4.1756906423784735e-5
 u_1_184 dda_2_184 -6.041613073085129e1
 u_1_184 dth_3_184 4.1756906423784735e-5
 u_1_184 dda_3_184 -6.041613073085129e1
 u_1_185 COST 1e0
 u_1_185 dth_2_185 4.1756906423784735e-5
 u_1_185 dda_2_185 -6.041613073085129e1
 u_1_185 dth_3_185 4.1756906423784735e-5
 u_1_185 dda_3_185 -6.041613073085129e1
 u_1_186 COST 1e0
 u_1_186 dth_2_186 4.1756906423784735e-5
 u_1_186 dda_2_186 -6.041613073085129e1
 u_1_186 dth_3_186 4.1756906423784735e-5
 u_1_186 dda_3_186 -6.041613073085129e1
 u_1_187 COST 1e0
 u_1_187 dth_2_187 4.1756906423784735e-5
 u_1_187 dda_2_187 -6.041613073085129e1
 u_1_187 dth_3_187 4.1756906423784735e-5
 u_1_187 dda_3_187 -6.041613073085129e1
 u_1_188 COST 1e0
 u_1_188 dth_2_188 4.1756906423784735e-5
 u_1_188 dda_2_188 -6.041613073085129e1
 u_1_188 dth_3_188 4.1756906423784735e-5
 u_1_188 dda_3_188 -6.041613073085129e1
 u_1_189 COST 1e0
 u_1_189 dth_2_189 4.1756906423784735e-5
 u_1_189 dda_2_189 -6.041613073085129e1
 u_1_189 dth_3_189 4.1756906423784735e-5
 u_1_189 dda_3_189 -6.041613073085129e1
 u_1_190 COST 1e0
 u_1_190 dth_2_190 4.1756906423784735e-5
 u_1_190 dda_2_190 -6.041613073085129e1
 u_1_190 dth_3_190 4.1756906423784735e-5
 u_1_190 dda_3_190 -6.041613073085129e1
 u_1_191 COST 1e0
 u_1_191 dth_2_191 4.1756906423784735e-5
 u_1_191 dda_2_191 -6.041613073085129e1
 u_1_191 dth_3_191 4.1756906423784735e-5
 u_1_191 dda_3_191 -6.041613073085129e1
 u_1_192 COST 1e0
 u_1_192 dth_2_192 4.1756906423784735e-5
 u_1_192 dda_2_192 -6.041613073085129e1
 u_1_192 dth_3_192 4.1756906423784735e-5
 u_1_192 dda_3_192 -6.041613073085129e1
 u_1_193 COST 1e0
 u_1_193 dth_2_193 4.1756906423784735e-5
 u_1_193 dda_2_193 -6.041613073085129e1
 u_1_193 dth_3_193 4.1756906423784735e-5
 u_1_193 dda_3_193 -6.041613073085129e1
 u_1_194 COST 1e0
 u_1_194 dth_2_194 4.1756906423784735e-5
 u_1_194 dda_2_194 -6.041613073085129e1
 u_1_194 dth_3_194 4.1756906423784735e-5
 u_1_194 dda_3_194 -6.041613073085129e1
 u_1_195 COST 1e0
 u_1_195 dth_2_195 4.1756906423784735e-5
 u_1_195 dda_2_195 -6.041613073085129e1
 u_1_195 dth_3_195 4.1756906423784735e-5
 u_1_195 dda_3_195 -6.041613073085129e1
 u_1_196 COST 1e0
 u_1_196 dth_2_196 4.1756906423784735e-5
 u_1_196 dda_2_196 -6.041613073085129e1
 u_1_196 dth_3_196 4.1756906423784735e-5
 u_1_196 dda_3_196 -6.041613073085129e1
 u_1_197 COST 1e0
 u_1_197 dth_2_197 4.1756906423784735e-5
 u_1_197 dda_2_197 -6.041613073085129e1
 u_1_197 dth_3_197 4.1756906423784735e-5
 u_1_197 dda_3_197 -6.041613073085129e1
 u_1_198 COST 1e0
 u_1_198 dth_2_198 4.1756906423784735e-5
 u_1_198 dda_2_198 -6.041613073085129e1
 u_1_198 dth_3_198 4.1756906423784735e-5
 u_1_198 dda_3_198 -6.041613073085129e1
 u_1_199 COST 1e0
 u_1_199 dth_2_199 4.1756906423784735e-5
 u_1_199 dda_2_199 -6.041613073085129e1
 u_1_199 dth_3_199 4.1756906423784735e-5
 u_1_199 dda_3_199 -6.041613073085129e1
 u_1_200 COST 1e0
 u_1_200 dth_2_200 4.1756906423784735e-5
 u_1_200 dda_2_200 -6.041613073085129e1
 u_1_200 dth_3_200 4.1756906423784735e-5
 u_1_200 dda_3_200 -6.041613073085129e1
 u_1_201 COST 1e0
 u_1_201 dth_2_201 4.1756906423784735e-5
 u_1_201 dda_2_201 -6.041613073085129e1
 u_1_201 dth_3_201 4.1756906423784735e-5
 u_1_201 dda_3_201 -6.041613073085129e1
 u_1_202 COST 1e0
 u_1_202 dth_2_202 4.1756906423784735e-5
 u_1_202 dda_2_202 -6.041613073085129e1
 u_1_202 dth_3_202 4.1756906423784735e-5
 u_1_202 dda_3_202 -6.041613073085129e1
 u_1_203 COST 1e0
 u_1_203 dth_2_203 4.1756906423784735e-5
 u_1_203 dda_2_203 -6.041613073085129e1
 u_1_203 dth_3_203 4.1756906423784735e-5
 u_1_203 dda_3_203 -6.041613073085129e1
 u_1_204 COST 1e0
 u_1_204 dth_2_204 4.1756906423784735e-5
 u_1_204 dda_2_204 -6.041613073085129e1
 u_1_204 dth_3_204 4.1756906423784735e-5
 u_1_204 dda_3_204 -6.041613073085129e1
 u_1_205 COST 1e0
 u_1_205 dth_2_205 4.1756906423784735e-5
 u_1_205 dda_2_205 -6.041613073085129e1
 u_1_205 dth_3_205 4.1756906423784735e-5
 u_1_205 dda_3_205 -6.041613073085129e1
 u_1_206 COST 1e0
 u_1_206 dth_2_206 4.1756906423784735e-5
 u_1_206 dda_2_206 -6.041613073085129e1
 u_1_206 dth_3_206 4.1756906423784735e-5
 u_1_206 dda_3_206 -6.041613073085129e1
 u_1_207 COST 1e0
 u_1_207 dth_2_207 4.1756906423784735e-5
 u_1_207 dda_2_207 -6.041613073085129e1
 u_1_207 dth_3_207 4.1756906423784735e-5
 u_1_207 dda_3_207 -6.041613073085129e1
 u_1_208 COST 1e0
 u_1_208 dth_2_208 4.1756906423784735e-5
 u_1_208 dda_2_208 -6.041613073085129e1
 u_1_208 dth_3_208 4.1756906423784735e-5
 u_1_208 dda_3_208 -6.041613073085129e1
 u_1_209 COST 1e0
 u_1_209 dth_2_209 4.1756906423784735e-5
 u_1_209 dda_2_209 -6.041613073085129e1
 u_1_209 dth_3_209 4.1756906423784735e-5
 u_1_209 dda_3_209 -6.041613073085129e1
 u_1_210 COST 1e0
 u_1_210 dth_2_210 4.1756906423784735e-5
 u_1_210 dda_2_210 -6.041613073085129e1
 u_1_210 dth_3_210 4.1756906423784735e-5
 u_1_210 dda_3_210 -6.041613073085129e1
 u_1_211 COST 1e0
 u_1_211 dth_2_211 4.1756906423784735e-5
 u_1_211 dda_2_211 -6.041613073085129e1
 u_1_211 dth_3_211 4.1756906423784735e-5
 u_1_211 dda_3_211 -6.041613073085129e1
 u_1_212 COST 1e0
 u_1_212 dth_2_212 4.1756906423784735e-5
 u_1_212 dda_2_212 -6.041613073085129e1
 u_1_212 dth_3_212 4.1756906423784735e-5
 u_1_212 dda_3_212 -6.041613073085129e1
 u_1_213 COST 1e0
 u_1_213 dth_2_213 4.1756906423784735e-5
 u_1_213 dda_2_213 -6.041613073085129e1
 u_1_213 dth_3_213 4.1756906423784735e-5
 u_1_213 dda_3_213 -6.041613073085129e1
 u_1_214 COST 1e0
 u_1_214 dth_2_214 4.1756906423784735e-5
 u_1_214 dda_2_214 -6.041613073085129e1
 u_1_214 dth_3_214 4.1756906423784735e-5
 u_1_214 dda_3_214 -6.041613073085129e1
 u_1_215 COST 1e0
 u_1_215 dth_2_215 4.1756906423784735e-5
 u_1_215 dda_2_215 -6.041613073085129e1
 u_1_215 dth_3_215 4.1756906423784735e-5
 u_1_215 dda_3_215 -6.041613073085129e1
 u_1_216 COST 1e0
 u_1_216 dth_2_216 4.1756906423784735e-5
 u_1_216 dda_2_216 -6.041613073085129e1
 u_1_216 dth_3_216 4.1756906423784735e-5
 u_1_216 dda_3_216 -6.041613073085129e1
 u_1_217 COST 1e0
 u_1_217 dth_2_217 4.1756906423784735e-5
 u_1_217 dda_2_217 -6.041613073085129e1
 u_1_217 dth_3_217 4.1756906423784735e-5
 u_1_217 dda_3_217 -6.041613073085129e1
 u_1_218 COST 1e0
 u_1_218 dth_2_218 4.1756906423784735e-5
 u_1_218 dda_2_218 -6.041613073085129e1
 u_1_218 dth_3_218 4.1756906423784735e-5
 u_1_218 dda_3_218 -6.041613073085129e1
 u_1_219 COST 1e0
 u_1_219 dth_2_219 4.1756906423784735e-5
 u_1_219 dda_2_219 -6.041613073085129e1
 u_1_219 dth_3_219 4.1756906423784735e-5
 u_1_219 dda_3_219 -6.041613073085129e1
 u_1_220 COST 1e0
 u_1_220 dth_2_220 4.1756906423784735e-5
 u_1_220 dda_2_220 -6.041613073085129e1
 u_1_220 dth_3_220 4.1756906423784735e-5
 u_1_220 dda_3_220 -6.041613073085129e1
 u_1_221 COST 1e0
 u_1_221 dth_2_221 4.1756906423784735e-5
 u_1_221 dda_2_221 -6.041613073085129e1
 u_1_221 dth_3_221 4.1756906423784735e-5
 u_1_221 dda_3_221 -6.041613073085129e1
 u_1_222 COST 1e0
 u_1_222 dth_2_222 4.1756906423784735e-5
 u_1_222 dda_2_222 -6.041613073085129e1
 u_1_222 dth_3_222 4.1756906423784735e-5
 u_1_222 dda_3_222 -6.041613073085129e1
 u_1_223 COST 1e0
 u_1_223 dth_2_223 4.1756906423784735e-5
 u_1_223 dda_2_223 -6.041613073085129e1
 u_1_223 dth_3_223 4.1756906423784735e-5
 u_1_223 dda_3_223 -6.041613073085129e1
 u_1_224 COST 1e0
 u_1_224 dth_2_224 4.1756906423784735e-5
 u_1_224 dda_2_224 -6.041613073085129e1
 u_1_224 dth_3_224 4.1756906423784735e-5
 u_1_224 dda_3_224 -6.041613073085129e1
 u_1_225 COST 1e0
 u_1_225 dth_2_225 4.1756906423784735e-5
 u_1_225 dda_2_225 -6.041613073085129e1
 u_1_225 dth_3_225 4.1756906423784735e-5
 u_1_225 dda_3_225 -6.041613073085129e1
 u_1_226 COST 1e0
 u_1_226 dth_2_226 4.1756906423784735e-5
 u_1_226 dda_2_226 -6.041613073085129e1
 u_1_226 dth_3_226 4.1756906423784735e-5
 u_1_226 dda_3_226 -6.041613073085129e1
 u_1_227 COST 1e0
 u_1_227 dth_2_227 4.1756906423784735e-5
 u_1_227 dda_2_227 -6.041613073085129e1
 u_1_227 dth_3_227 4.1756906423784735e-5
 u_1_227 dda_3_227 -6.041613073085129e1
 u_1_228 COST 1e0
 u_1_228 dth_2_228 4.1756906423784735e-5
 u_1_228 dda_2_228 -6.041613073085129e1
 u_1_228 dth_3_228 4.1756906423784735e-5
 u_1_228 dda_3_228 -6.041613073085129e1
 u_1_229 COST 1e0
 u_1_229 dth_2_229 4.1756906423784735e-5
 u_1_229 dda_2_229 -6.041613073085129e1
 u_1_229 dth_3_229 4.1756906423784735e-5
 u_1_229 dda_3_229 -6.041613073085129e1
 u_1_230 COST 1e0
 u_1_230 dth_2_230 4.1756906423784735e-5
 u_1_230 dda_2_230 -6.041613073085129e1
 u_1_230 dth_3_230 4.1756906423784735e-5
 u_1_230 dda_3_230 -6.041613073085129e1
 u_1_231 COST 1e0
 u_1_231 dth_2_231 4.1756906423784735e-5
 u_1_231 dda_2_231 -6.041613073085129e1
 u_1_231 dth_3_231 4.1756906423784735e-5
 u_1_231 dda_3_231 -6.041613073085129e1
 u_1_232 COST 1e0
 u_1_232 dth_2_232 4.1756906423784735e-5
 u_1_232 dda_2_232 -6.041613073085129e1
 u_1_232 dth_3_232 4.1756906423784735e-5
 u_1_232 dda_3_232 -6.041613073085129e1
 u_1_233 COST 1e0
 u_1_233 dth_2_233 4.1756906423784735e-5
 u_1_233 dda_2_233 -6.041613073085129e1
 u_1_233 dth_3_233 4.1756906423784735e-5
 u_1_233 dda_3_233 -6.041613073085129e1
 u_1_234 COST 1e0
 u_1_234 dth_2_234 4.1756906423784735e-5
 u_1_234 dda_2_234 -6.041613073085129e1
 u_1_234 dth_3_234 4.1756906423784735e-5
 u_1_234 dda_3_234 -6.041613073085129e1
 u_1_235 COST 1e0
 u_1_235 dth_2_235 4.1756906423784735e-5
 u_1_235 dda_2_235 -6.041613073085129e1
 u_1_235 dth_3_235 4.1756906423784735e-5
 u_1_235 dda_3_235 -6.041613073085129e1
 u_1_236 COST 1e0
 u_1_236 dth_2_236 4.1756906423784735e-5
 u_1_236 dda_2_236 -6.041613073085129e1
 u_1_236 dth_3_236 4.1756906423784735e-5
 u_1_236 dda_3_236 -6.041613073085129e1
 u_1_237 COST 1e0
 u_1_237 dth_2_237 4.1756906423784735e-5
 u_1_237 dda_2_237 -6.041613073085129e1
 u_1_237 dth_3_237 4.1756906423784735e-5
 u_1_237 dda_3_237 -6.041613073085129e1
 u_1_238 COST 1e0
 u_1_238 dth_2_238 4.1756906423784735e-5
 u_1_238 dda_2_238 -6.041613073085129e1
 u_1_238 dth_3_238 4.1756906423784735e-5
 u_1_238 dda_3_238 -6.041613073085129e1
 u_1_239 COST 1e0
 u_1_239 dth_2_239 4.1756906423784735e-5
 u_1_239 dda_2_239 -6.041613073085129e1
 u_1_239 dth_3_239 4.1756906423784735e-5
 u_1_239 dda_3_239 -6.041613073085129e1
 u_1_240 COST 1e0
 u_1_240 dth_2_240 4.1756906423784735e-5
 u_1_240 dda_2_240 -6.041613073085129e1
 u_1_240 dth_3_240 4.1756906423784735e-5
 u_1_240 dda_3_240 -6.041613073085129e1
 u_1_241 COST 1e0
 u_1_241 dth_2_241 4.1756906423784735e-5
 u_1_241 dda_2_241 -6.041613073085129e1
 u_1_241 dth_3_241 4.1756906423784735e-5
 u_1_241 dda_3_241 -6.041613073085129e1
 u_1_242 COST 1e0
 u_1_242 dth_2_242 4.1756906423784735e-5
 u_1_242 dda_2_242 -6.041613073085129e1
 u_1_242 dth_3_242 4.1756906423784735e-5
 u_1_242 dda_3_242 -6.041613073085129e1
 u_1_243 COST 1e0
 u_1_243 dth_2_243 4.1756906423784735e-5
 u_1_243 dda_2_243 -6.041613073085129e1
 u_1_243 dth_3_243 4.1756906423784735e-5
 u_1_243 dda_3_243 -6.041613073085129e1
 u_1_244 COST 1e0
 u_1_244 dth_2_244 4.1756906423784735e-5
 u_1_244 dda_2_244 -6.041613073085129e1
 u_1_244 dth_3_244 4.1756906423784735e-5
 u_1_244 dda_3_244 -6.041613073085129e1
 u_1_245 COST 1e0
 u_1_245 dth_2_245 4.1756906423784735e-5
 u_1_245 dda_2_245 -6.041613073085129e1
 u_1_245 dth_3_245 4.1756906423784735e-5
 u_1_245 dda_3_245 -6.041613073085129e1
 u_1_246 COST 1e0
 u_1_246 dth_2_246 4.1756906423784735e-5
 u_1_246 dda_2_246 -6.041613073085129e1
 u_1_246 dth_3_246 4.1756906423784735e-5
 u_1_246 dda_3_246 -6.041613073085129e1
 u_1_247 COST 1e0
 u_1_247 dth_2_247 4.1756906423784735e-5
 u_1_247 dda_2_247 -6.041613073085129e1
 u_1_247 dth_3_247 4.1756906423784735e-5
 u_1_247 dda_3_247 -6.041613073085129e1
 u_1_248 COST 1e0
 u_1_248 dth_2_248 4.1756906423784735e-5
 u_1_248 dda_2_248 -6.041613073085129e1
 u_1_248 dth_3_248 4.1756906423784735e-5
 u_1_248 dda_3_248 -6.041613073085129e1
 u_1_249 COST 1e0
 u_1_249 dth_2_249 4.1756906423784735e-5
 u_1_249 dda_2_249 -6.041613073085129e1
 u_1_249 dth_3_249 4.1756906423784735e-5
 u_1_249 dda_3_249 -6.041613073085129e1
 u_1_250 COST 1e0
 u_1_250 dth_2_250 4.1756906423784735e-5
 u_1_250 dda_2_250 -6.041613073085129e1
 u_1_250 dth_3_250 4.1756906423784735e-5
 u_1_250 dda_3_250 -6.041613073085129e1
 u_1_251 COST 1e0
 u_1_251 dth_2_251 4.1756906423784735e-5
 u_1_251 dda_2_251 -6.041613073085129e1
 u_1_251 dth_3_251 4.1756906423784735e-5
 u_1_251 dda_3_251 -6.041613073085129e1
 u_1_252 COST 1e0
 u_1_252 dth_2_252 4.1756906423784735e-5
 u_1_252 dda_2_252 -6.041613073085129e1
 u_1_252 dth_3_252 4.1756906423784735e-5
 u_1_252 dda_3_252 -6.041613073085129e1
 u_1_253 COST 1e0
 u_1_253 dth_2_253 4.1756906423784735e-5
 u_1_253 dda_2_253 -6.041613073085129e1
 u_1_253 dth_3_253 4.1756906423784735e-5
 u_1_253 dda_3_253 -6.041613073085129e1
 u_1_254 COST 1e0
 u_1_254 dth_2_254 4.1756906423784735e-5
 u_1_254 dda_2_254 -6.041613073085129e1
 u_1_254 dth_3_254 4.1756906423784735e-5
 u_1_254 dda_3_254 -6.041613073085129e1
 u_1_255 COST 1e0
 u_1_255 dth_2_255 4.1756906423784735e-5
 u_1_255 dda_2_255 -6.041613073085129e1
 u_1_255 dth_3_255 4.1756906423784735e-5
 u_1_255 dda_3_255 -6.041613073085129e1
 u_1_256 COST 1e0
 u_1_256 dth_2_256 4.1756906423784735e-5
 u_1_256 dda_2_256 -6.041613073085129e1
 u_1_256 dth_3_256 4.1756906423784735e-5
 u_1_256 dda_3_256 -6.041613073085129e1
 u_1_257 COST 1e0
 u_1_257 dth_2_257 4.1756906423784735e-5
 u_1_257 dda_2_257 -6.041613073085129e1
 u_1_257 dth_3_257 4.1756906423784735e-5
 u_1_257 dda_3_257 -6.041613073085129e1
 u_1_258 COST 1e0
 u_1_258 dth_2_258 4.1756906423784735e-5
 u_1_258 dda_2_258 -6.041613073085129e1
 u_1_258 dth_3_258 4.1756906423784735e-5
 u_1_258 dda_3_258 -6.041613073085129e1
 u_1_259 COST 1e0
 u_1_259 dth_2_259 4.1756906423784735e-5
 u_1_259 dda_2_259 -6.041613073085129e1
 u_1_259 dth_3_259 4.1756906423784735e-5
 u_1_259 dda_3_259 -6.041613073085129e1
 u_1_260 COST 1e0
 u_1_260 dth_2_260 4.1756906423784735e-5
 u_1_260 dda_2_260 -6.041613073085129e1
 u_1_260 dth_3_260 4.1756906423784735e-5
 u_1_260 dda_3_260 -6.041613073085129e1
 u_1_261 COST 1e0
 u_1_261 dth_2_261 4.1756906423784735e-5
 u_1_261 dda_2_261 -6.041613073085129e1
 u_1_261 dth_3_261 4.1756906423784735e-5
 u_1_261 dda_3_261 -6.041613073085129e1
 u_1_262 COST 1e0
 u_1_262 dth_2_262 4.1756906423784735e-5
 u_1_262 dda_2_262 -6.041613073085129e1
 u_1_262 dth_3_262 4.1756906423784735e-5
 u_1_262 dda_3_262 -6.041613073085129e1
 u_1_263 COST 1e0
 u_1_263 dth_2_263 4.1756906423784735e-5
 u_1_263 dda_2_263 -6.041613073085129e1
 u_1_263 dth_3_263 4.1756906423784735e-5
 u_1_263 dda_3_263 -6.041613073085129e1
 u_1_264 COST 1e0
 u_1_264 dth_2_264 4.1756906423784735e-5
 u_1_264 dda_2_264 -6.041613073085129e1
 u_1_264 dth_3_264 4.1756906423784735e-5
 u_1_264 dda_3_264 -6.041613073085129e1
 u_1_265 COST 1e0
 u_1_265 dth_2_265 4.1756906423784735e-5
 u_1_265 dda_2_265 -6.041613073085129e1
 u_1_265 dth_3_265 4.1756906423784735e-5
 u_1_265 dda_3_265 -6.041613073085129e1
 u_1_266 COST 1e0
 u_1_266 dth_2_266 4.1756906423784735e-5
 u_1_266 dda_2_266 -6.041613073085129e1
 u_1_266 dth_3_266 4.1756906423784735e-5
 u_1_266 dda_3_266 -6.041613073085129e1
 u_1_267 COST 1e0
 u_1_267 dth_2_267 4.1756906423784735e-5
 u_1_267 dda_2_267 -6.041613073085129e1
 u_1_267 dth_3_267 4.1756906423784735e-5
 u_1_267 dda_3_267 -6.041613073085129e1
 u_1_268 COST 1e0
 u_1_268 dth_2_268 4.1756906423784735e-5
 u_1_268 dda_2_268 -6.041613073085129e1
 u_1_268 dth_3_268 4.1756906423784735e-5
 u_1_268 dda_3_268 -6.041613073085129e1
 u_1_269 COST 1e0
 u_1_269 dth_2_269 4.1756906423784735e-5
 u_1_269 dda_2_269 -6.041613073085129e1
 u_1_269 dth_3_269 4.1756906423784735e-5
 u_1_269 dda_3_269 -6.041613073085129e1
 u_1_270 COST 1e0
 u_1_270 dth_2_270 4.1756906423784735e-5
 u_1_270 dda_2_270 -6.041613073085129e1
 u_1_270 dth_3_270 4.1756906423784735e-5
 u_1_270 dda_3_270 -6.041613073085129e1
 u_1_271 COST 1e0
 u_1_271 dth_2_271 4.1756906423784735e-5
 u_1_271 dda_2_271 -6.041613073085129e1
 u_1_271 dth_3_271 4.1756906423784735e-5
 u_1_271 dda_3_271 -6.041613073085129e1
 u_1_272 COST 1e0
 u_1_272 dth_2_272 4.1756906423784735e-5
 u_1_272 dda_2_272 -6.041613073085129e1
 u_1_272 dth_3_272 4.1756906423784735e-5
 u_1_272 dda_3_272 -6.041613073085129e1
 u_1_273 COST 1e0
 u_1_273 dth_2_273 4.1756906423784735e-5
 u_1_273 dda_2_273 -6.041613073085129e1
 u_1_273 dth_3_273 4.1756906423784735e-5
 u_1_273 dda_3_273 -6.041613073085129e1
 u_1_274 COST 1e0
 u_1_274 dth_2_274 4.1756906423784735e-5
 u_1_274 dda_2_274 -6.041613073085129e1
 u_1_274 dth_3_274 4.1756906423784735e-5
 u_1_274 dda_3_274 -6.041613073085129e1
 u_1_275 COST 1e0
 u_1_275 dth_2_275 4.1756906423784735e-5
 u_1_275 dda_2_275 -6.041613073085129e1
 u_1_275 dth_3_275 4.1756906423784735e-5
 u_1_275 dda_3_275 -6.041613073085129e1
 u_1_276 COST 1e0
 u_1_276 dth_2_276 4.1756906423784735e-5
 u_1_276 dda_2_276 -6.041613073085129e1
 u_1_276 dth_3_276 4.1756906423784735e-5
 u_1_276 dda_3_276 -6.041613073085129e1
 u_1_277 COST 1e0
 u_1_277 dth_2_277 4.1756906423784735e-5
 u_1_277 dda_2_277 -6.041613073085129e1
 u_1_277 dth_3_277 4.1756906423784735e-5
 u_1_277 dda_3_277 -6.041613073085129e1
 u_1_278 COST 1e0
 u_1_278 dth_2_278 4.1756906423784735e-5
 u_1_278 dda_2_278 -6.041613073085129e1
 u_1_278 dth_3_278 4.1756906423784735e-5
 u_1_278 dda_3_278 -6.041613073085129e1
 u_1_279 COST 1e0
 u_1_279 dth_2_279 4.1756906423784735e-5
 u_1_279 dda_2_279 -6.041613073085129e1
 u_1_279 dth_3_279 4.1756906423784735e-5
 u_1_279 dda_3_279 -6.041613073085129e1
 u_1_280 COST 1e0
 u_1_280 dth_2_280 4.1756906423784735e-5
 u_1_280 dda_2_280 -6.041613073085129e1
 u_1_280 dth_3_280 4.1756906423784735e-5
 u_1_280 dda_3_280 -6.041613073085129e1
 u_1_281 COST 1e0
 u_1_281 dth_2_281 4.1756906423784735e-5
 u_1_281 dda_2_281 -6.041613073085129e1
 u_1_281 dth_3_281 4.1756906423784735e-5
 u_1_281 dda_3_281 -6.041613073085129e1
 u_1_282 COST 1e0
 u_1_282 dth_2_282 4.1756906423784735e-5
 u_1_282 dda_2_282 -6.041613073085129e1
 u_1_282 dth_3_282 4.1756906423784735e-5
 u_1_282 dda_3_282 -6.041613073085129e1
 u_1_283 COST 1e0
 u_1_283 dth_2_283 4.1756906423784735e-5
 u_1_283 dda_2_283 -6.041613073085129e1
 u_1_283 dth_3_283 4.1756906423784735e-5
 u_1_283 dda_3_283 -6.041613073085129e1
 u_1_284 COST 1e0
 u_1_284 dth_2_284 4.1756906423784735e-5
 u_1_284 dda_2_284 -6.041613073085129e1
 u_1_284 dth_3_284 4.1756906423784735e-5
 u_1_284 dda_3_284 -6.041613073085129e1
 u_1_285 COST 1e0
 u_1_285 dth_2_285 4.1756906423784735e-5
 u_1_285 dda_2_285 -6.041613073085129e1
 u_1_285 dth_3_285 4.1756906423784735e-5
 u_1_285 dda_3_285 -6.041613073085129e1
 u_1_286 COST 1e0
 u_1_286 dth_2_286 4.1756906423784735e-5
 u_1_286 dda_2_286 -6.041613073085129e1
 u_1_286 dth_3_286 4.1756906423784735e-5
 u_1_286 dda_3_286 -6.041613073085129e1
 u_1_287 COST 1e0
 u_1_287 dth_2_287 4.1756906423784735e-5
 u_1_287 dda_2_287 -6.041613073085129e1
 u_1_287 dth_3_287 4.1756906423784735e-5
 u_1_287 dda_3_287 -6.041613073085129e1
 u_1_288 COST 1e0
 u_1_288 dth_2_288 4.1756906423784735e-5
 u_1_288 dda_2_288 -6.041613073085129e1
 u_1_288 dth_3_288 4.1756906423784735e-5
 u_1_288 dda_3_288 -6.041613073085129e1
 u_1_289 COST 1e0
 u_1_289 dth_2_289 4.1756906423784735e-5
 u_1_289 dda_2_289 -6.041613073085129e1
 u_1_289 dth_3_289 4.1756906423784735e-5
 u_1_289 dda_3_289 -6.041613073085129e1
 u_1_290 COST 1e0
 u_1_290 dth_2_290 4.1756906423784735e-5
 u_1_290 dda_2_290 -6.041613073085129e1
 u_1_290 dth_3_290 4.1756906423784735e-5
 u_1_290 dda_3_290 -6.041613073085129e1
 u_1_291 COST 1e0
 u_1_291 dth_2_291 4.1756906423784735e-5
 u_1_291 dda_2_291 -6.041613073085129e1
 u_1_291 dth_3_291 4.1756906423784735e-5
 u_1_291 dda_3_291 -6.041613073085129e1
 u_1_292 COST 1e0
 u_1_292 dth_2_292 4.1756906423784735e-5
 u_1_292 dda_2_292 -6.041613073085129e1
 u_1_292 dth_3_292 4.1756906423784735e-5
 u_1_292 dda_3_292 -6.041613073085129e1
 u_1_293 COST 1e0
 u_1_293 dth_2_293 4.1756906423784735e-5
 u_1_293 dda_2_293 -6.041613073085129e1
 u_1_293 dth_3_293 4.1756906423784735e-5
 u_1_293 dda_3_293 -6.041613073085129e1
 u_1_294 COST 1e0
 u_1_294 dth_2_294 4.1756906423784735e-5
 u_1_294 dda_2_294 -6.041613073085129e1
 u_1_294 dth_3_294 4.1756906423784735e-5
 u_1_294 dda_3_294 -6.041613073085129e1
 u_1_295 COST 1e0
 u_1_295 dth_2_295 4.1756906423784735e-5
 u_1_295 dda_2_295 -6.041613073085129e1
 u_1_295 dth_3_295 4.1756906423784735e-5
 u_1_295 dda_3_295 -6.041613073085129e1
 u_1_296 COST 1e0
 u_1_296 dth_2_296 4.1756906423784735e-5
 u_1_296 dda_2_296 -6.041613073085129e1
 u_1_296 dth_3_296 4.1756906423784735e-5
 u_1_296 dda_3_296 -6.041613073085129e1
 u_1_297 COST 1e0
 u_1_297 dth_2_297 4.1756906423784735e-5
 u_1_297 dda_2_297 -6.041613073085129e1
 u_1_297 dth_3_297 4.1756906423784735e-5
 u_1_297 dda_3_297 -6.041613073085129e1
 u_1_298 COST 1e0
 u_1_298 dth_2_298 4.1756906423784735e-5
 u_1_298 dda_2_298 -6.041613073085129e1
 u_1_298 dth_3_298 4.1756906423784735e-5
 u_1_298 dda_3_298 -6.041613073085129e1
 u_1_299 COST 1e0
 u_1_299 dth_2_299 4.1756906423784735e-5
 u_1_299 dda_2_299 -6.041613073085129e1
 u_1_299 dth_3_299 4.1756906423784735e-5
 u_1_299 dda_3_299 -6.041613073085129e1
 u_1_300 COST 1e0
 u_1_300 dth_2_300 4.1756906423784735e-5
 u_1_300 dda_2_300 -6.041613073085129e1
 u_1_300 dth_3_300 4.1756906423784735e-5
 u_1_300 dda_3_300 -6.041613073085129e1
 u_1_301 COST 1e0
 u_1_301 dth_2_301 4.1756906423784735e-5
 u_1_301 dda_2_301 -6.041613073085129e1
 u_1_301 dth_3_301 4.1756906423784735e-5
 u_1_301 dda_3_301 -6.041613073085129e1
 u_1_302 COST 1e0
 u_1_302 dth_2_302 4.1756906423784735e-5
 u_1_302 dda_2_302 -6.041613073085129e1
 u_1_302 dth_3_302 4.1756906423784735e-5
 u_1_302 dda_3_302 -6.041613073085129e1
 u_1_303 COST 1e0
 u_1_303 dth_2_303 4.1756906423784735e-5
 u_1_303 dda_2_303 -6.041613073085129e1
 u_1_303 dth_3_303 4.1756906423784735e-5
 u_1_303 dda_3_303 -6.041613073085129e1
 u_1_304 COST 1e0
 u_1_304 dth_2_304 4.1756906423784735e-5
 u_1_304 dda_2_304 -6.041613073085129e1
 u_1_304 dth_3_304 4.1756906423784735e-5
 u_1_304 dda_3_304 -6.041613073085129e1
 u_1_305 COST 1e0
 u_1_305 dth_2_305 4.1756906423784735e-5
 u_1_305 dda_2_305 -6.041613073085129e1
 u_1_305 dth_3_305 4.1756906423784735e-5
 u_1_305 dda_3_305 -6.041613073085129e1
 u_1_306 COST 1e0
 u_1_306 dth_2_306 4.1756906423784735e-5
 u_1_306 dda_2_306 -6.041613073085129e1
 u_1_306 dth_3_306 4.1756906423784735e-5
 u_1_306 dda_3_306 -6.041613073085129e1
 u_1_307 COST 1e0
 u_1_307 dth_2_307 4.1756906423784735e-5
 u_1_307 dda_2_307 -6.041613073085129e1
 u_1_307 dth_3_307 4.1756906423784735e-5
 u_1_307 dda_3_307 -6.041613073085129e1
 u_1_308 COST 1e0
 u_1_308 dth_2_308 4.1756906423784735e-5
 u_1_308 dda_2_308 -6.041613073085129e1
 u_1_308 dth_3_308 4.1756906423784735e-5
 u_1_308 dda_3_308 -6.041613073085129e1
 u_1_309 COST 1e0
 u_1_309 dth_2_309 4.1756906423784735e-5
 u_1_309 dda_2_309 -6.041613073085129e1
 u_1_309 dth_3_309 4.1756906423784735e-5
 u_1_309 dda_3_309 -6.041613073085129e1
 u_1_310 COST 1e0
 u_1_310 dth_2_310 4.1756906423784735e-5
 u_1_310 dda_2_310 -6.041613073085129e1
 u_1_310 dth_3_310 4.1756906423784735e-5
 u_1_310 dda_3_310 -6.041613073085129e1
 u_1_311 COST 1e0
 u_1_311 dth_2_311 4.1756906423784735e-5
 u_1_311 dda_2_311 -6.041613073085129e1
 u_1_311 dth_3_311 4.1756906423784735e-5
 u_1_311 dda_3_311 -6.041613073085129e1
 u_1_312 COST 1e0
 u_1_312 dth_2_312 4.1756906423784735e-5
 u_1_312 dda_2_312 -6.041613073085129e1
 u_1_312 dth_3_312 4.1756906423784735e-5
 u_1_312 dda_3_312 -6.041613073085129e1
 u_1_313 COST 1e0
 u_1_313 dth_2_313 4.1756906423784735e-5
 u_1_313 dda_2_313 -6.041613073085129e1
 u_1_313 dth_3_313 4.1756906423784735e-5
 u_1_313 dda_3_313 -6.041613073085129e1
 u_1_314 COST 1e0
 u_1_314 dth_2_314 4.1756906423784735e-5
 u_1_314 dda_2_314 -6.041613073085129e1
 u_1_314 dth_3_314 4.1756906423784735e-5
 u_1_314 dda_3_314 -6.041613073085129e1
 u_1_315 COST 1e0
 u_1_315 dth_2_315 4.1756906423784735e-5
 u_1_315 dda_2_315 -6.041613073085129e1
 u_1_315 dth_3_315 4.1756906423784735e-5
 u_1_315 dda_3_315 -6.041613073085129e1
 u_1_316 COST 1e0
 u_1_316 dth_2_316 4.1756906423784735e-5
 u_1_316 dda_2_316 -6.041613073085129e1
 u_1_316 dth_3_316 4.1756906423784735e-5
 u_1_316 dda_3_316 -6.041613073085129e1
 u_1_317 COST 1e0
 u_1_317 dth_2_317 4.1756906423784735e-5
 u_1_317 dda_2_317 -6.041613073085129e1
 u_1_317 dth_3_317 4.1756906423784735e-5
 u_1_317 dda_3_317 -6.041613073085129e1
 u_1_318 COST 1e0
 u_1_318 dth_2_318 4.1756906423784735e-5
 u_1_318 dda_2_318 -6.041613073085129e1
 u_1_318 dth_3_318 4.1756906423784735e-5
 u_1_318 dda_3_318 -6.041613073085129e1
 u_1_319 COST 1e0
 u_1_319 dth_2_319 4.1756906423784735e-5
 u_1_319 dda_2_319 -6.041613073085129e1
 u_1_319 dth_3_319 4.1756906423784735e-5
 u_1_319 dda_3_319 -6.041613073085129e1
 u_1_320 COST 1e0
 u_1_320 dth_2_320 4.1756906423784735e-5
 u_1_320 dda_2_320 -6.041613073085129e1
 u_1_320 dth_3_320 4.1756906423784735e-5
 u_1_320 dda_3_320 -6.041613073085129e1
 u_1_321 COST 1e0
 u_1_321 dth_2_321 4.1756906423784735e-5
 u_1_321 dda_2_321 -6.041613073085129e1
 u_1_321 dth_3_321 4.1756906423784735e-5
 u_1_321 dda_3_321 -6.041613073085129e1
 u_1_322 COST 1e0
 u_1_322 dth_2_322 4.1756906423784735e-5
 u_1_322 dda_2_322 -6.041613073085129e1
 u_1_322 dth_3_322 4.1756906423784735e-5
 u_1_322 dda_3_322 -6.041613073085129e1
 u_1_323 COST 1e0
 u_1_323 dth_2_323 4.1756906423784735e-5
 u_1_323 dda_2_323 -6.041613073085129e1
 u_1_323 dth_3_323 4.1756906423784735e-5
 u_1_323 dda_3_323 -6.041613073085129e1
 u_1_324 COST 1e0
 u_1_324 dth_2_324 4.1756906423784735e-5
 u_1_324 dda_2_324 -6.041613073085129e1
 u_1_324 dth_3_324 4.1756906423784735e-5
 u_1_324 dda_3_324 -6.041613073085129e1
 u_1_325 COST 1e0
 u_1_325 dth_2_325 4.1756906423784735e-5
 u_1_325 dda_2_325 -6.041613073085129e1
 u_1_325 dth_3_325 4.1756906423784735e-5
 u_1_325 dda_3_325 -6.041613073085129e1
 u_1_326 COST 1e0
 u_1_326 dth_2_326 4.1756906423784735e-5
 u_1_326 dda_2_326 -6.041613073085129e1
 u_1_326 dth_3_326 4.1756906423784735e-5
 u_1_326 dda_3_326 -6.041613073085129e1
 u_1_327 COST 1e0
 u_1_327 dth_2_327 4.1756906423784735e-5
 u_1_327 dda_2_327 -6.041613073085129e1
 u_1_327 dth_3_327 4.1756906423784735e-5
 u_1_327 dda_3_327 -6.041613073085129e1
 u_1_328 COST 1e0
 u_1_328 dth_2_328 4.1756906423784735e-5
 u_1_328 dda_2_328 -6.041613073085129e1
 u_1_328 dth_3_328 4.1756906423784735e-5
 u_1_328 dda_3_328 -6.041613073085129e1
 u_1_329 COST 1e0
 u_1_329 dth_2_329 4.1756906423784735e-5
 u_1_329 dda_2_329 -6.041613073085129e1
 u_1_329 dth_3_329 4.1756906423784735e-5
 u_1_329 dda_3_329 -6.041613073085129e1
 u_1_330 COST 1e0
 u_1_330 dth_2_330 4.1756906423784735e-5
 u_1_330 dda_2_330 -6.041613073085129e1
 u_1_330 dth_3_330 4.1756906423784735e-5
 u_1_330 dda_3_330 -6.041613073085129e1
 u_1_331 COST 1e0
 u_1_331 dth_2_331 4.1756906423784735e-5
 u_1_331 dda_2_331 -6.041613073085129e1
 u_1_331 dth_3_331 4.1756906423784735e-5
 u_1_331 dda_3_331 -6.041613073085129e1
 u_1_332 COST 1e0
 u_1_332 dth_2_332 4.1756906423784735e-5
 u_1_332 dda_2_332 -6.041613073085129e1
 u_1_332 dth_3_332 4.1756906423784735e-5
 u_1_332 dda_3_332 -6.041613073085129e1
 u_1_333 COST 1e0
 u_1_333 dth_2_333 4.1756906423784735e-5
 u_1_333 dda_2_333 -6.041613073085129e1
 u_1_333 dth_3_333 4.1756906423784735e-5
 u_1_333 dda_3_333 -6.041613073085129e1
 u_1_334 COST 1e0
 u_1_334 dth_2_334 4.1756906423784735e-5
 u_1_334 dda_2_334 -6.041613073085129e1
 u_1_334 dth_3_334 4.1756906423784735e-5
 u_1_334 dda_3_334 -6.041613073085129e1
 u_1_335 COST 1e0
 u_1_335 dth_2_335 4.1756906423784735e-5
 u_1_335 dda_2_335 -6.041613073085129e1
 u_1_335 dth_3_335 4.1756906423784735e-5
 u_1_335 dda_3_335 -6.041613073085129e1
 u_1_336 COST 1e0
 u_1_336 dth_2_336 4.1756906423784735e-5
 u_1_336 dda_2_336 -6.041613073085129e1
 u_1_336 dth_3_336 4.1756906423784735e-5
 u_1_336 dda_3_336 -6.041613073085129e1
 u_1_337 COST 1e0
 u_1_337 dth_2_337 4.1756906423784735e-5
 u_1_337 dda_2_337 -6.041613073085129e1
 u_1_337 dth_3_337 4.1756906423784735e-5
 u_1_337 dda_3_337 -6.041613073085129e1
 u_1_338 COST 1e0
 u_1_338 dth_2_338 4.1756906423784735e-5
 u_1_338 dda_2_338 -6.041613073085129e1
 u_1_338 dth_3_338 4.1756906423784735e-5
 u_1_338 dda_3_338 -6.041613073085129e1
 u_1_339 COST 1e0
 u_1_339 dth_2_339 4.1756906423784735e-5
 u_1_339 dda_2_339 -6.041613073085129e1
 u_1_339 dth_3_339 4.1756906423784735e-5
 u_1_339 dda_3_339 -6.041613073085129e1
 u_1_340 COST 1e0
 u_1_340 dth_2_340 4.1756906423784735e-5
 u_1_340 dda_2_340 -6.041613073085129e1
 u_1_340 dth_3_340 4.1756906423784735e-5
 u_1_340 dda_3_340 -6.041613073085129e1
 u_1_341 COST 1e0
 u_1_341 dth_2_341 4.1756906423784735e-5
 u_1_341 dda_2_341 -6.041613073085129e1
 u_1_341 dth_3_341 4.1756906423784735e-5
 u_1_341 dda_3_341 -6.041613073085129e1
 u_1_342 COST 1e0
 u_1_342 dth_2_342 4.1756906423784735e-5
 u_1_342 dda_2_342 -6.041613073085129e1
 u_1_342 dth_3_342 4.1756906423784735e-5
 u_1_342 dda_3_342 -6.041613073085129e1
 u_1_343 COST 1e0
 u_1_343 dth_2_343 4.1756906423784735e-5
 u_1_343 dda_2_343 -6.041613073085129e1
 u_1_343 dth_3_343 4.1756906423784735e-5
 u_1_343 dda_3_343 -6.041613073085129e1
 u_1_344 COST 1e0
 u_1_344 dth_2_344 4.1756906423784735e-5
 u_1_344 dda_2_344 -6.041613073085129e1
 u_1_344 dth_3_344 4.1756906423784735e-5
 u_1_344 dda_3_344 -6.041613073085129e1
 u_1_345 COST 1e0
 u_1_345 dth_2_345 4.1756906423784735e-5
 u_1_345 dda_2_345 -6.041613073085129e1
 u_1_345 dth_3_345 4.1756906423784735e-5
 u_1_345 dda_3_345 -6.041613073085129e1
 u_1_346 COST 1e0
 u_1_346 dth_2_346 4.1756906423784735e-5
 u_1_346 dda_2_346 -6.041613073085129e1
 u_1_346 dth_3_346 4.1756906423784735e-5
 u_1_346 dda_3_346 -6.041613073085129e1
 u_1_347 COST 1e0
 u_1_347 dth_2_347 4.1756906423784735e-5
 u_1_347 dda_2_347 -6.041613073085129e1
 u_1_347 dth_3_347 4.1756906423784735e-5
 u_1_347 dda_3_347 -6.041613073085129e1
 u_1_348 COST 1e0
 u_1_348 dth_2_348 4.1756906423784735e-5
 u_1_348 dda_2_348 -6.041613073085129e1
 u_1_348 dth_3_348 4.1756906423784735e-5
 u_1_348 dda_3_348 -6.041613073085129e1
 u_1_349 COST 1e0
 u_1_349 dth_2_349 4.1756906423784735e-5
 u_1_349 dda_2_349 -6.041613073085129e1
 u_1_349 dth_3_349 4.1756906423784735e-5
 u_1_349 dda_3_349 -6.041613073085129e1
 u_1_350 COST 1e0
 u_1_350 dth_2_350 4.1756906423784735e-5
 u_1_350 dda_2_350 -6.041613073085129e1
 u_1_350 dth_3_350 4.1756906423784735e-5
 u_1_350 dda_3_350 -6.041613073085129e1
 u_1_351 COST 1e0
 u_1_351 dth_2_351 4.1756906423784735e-5
 u_1_351 dda_2_351 -6.041613073085129e1
 u_1_351 dth_3_351 4.1756906423784735e-5
 u_1_351 dda_3_351 -6.041613073085129e1
 u_1_352 COST 1e0
 u_1_352 dth_2_352 4.1756906423784735e-5
 u_1_352 dda_2_352 -6.041613073085129e1
 u_1_352 dth_3_352 4.1756906423784735e-5
 u_1_352 dda_3_352 -6.041613073085129e1
 u_1_353 COST 1e0
 u_1_353 dth_2_353 4.1756906423784735e-5
 u_1_353 dda_2_353 -6.041613073085129e1
 u_1_353 dth_3_353 4.1756906423784735e-5
 u_1_353 dda_3_353 -6.041613073085129e1
 u_1_354 COST 1e0
 u_1_354 dth_2_354 4.1756906423784735e-5
 u_1_354 dda_2_354 -6.041613073085129e1
 u_1_354 dth_3_354 4.1756906423784735e-5
 u_1_354 dda_3_354 -6.041613073085129e1
 u_1_355 COST 1e0
 u_1_355 dth_2_355 4.1756906423784735e-5
 u_1_355 dda_2_355 -6.041613073085129e1
 u_1_355 dth_3_355 4.1756906423784735e-5
 u_1_355 dda_3_355 -6.041613073085129e1
 u_1_356 COST 1e0
 u_1_356 dth_2_356 4.1756906423784735e-5
 u_1_356 dda_2_356 -6.041613073085129e1
 u_1_356 dth_3_356 4.1756906423784735e-5
 u_1_356 dda_3_356 -6.041613073085129e1
 u_1_357 COST 1e0
 u_1_357 dth_2_357 4.1756906423784735e-5
 u_1_357 dda_2_357 -6.041613073085129e1
 u_1_357 dth_3_357 4.1756906423784735e-5
 u_1_357 dda_3_357 -6.041613073085129e1
 u_1_358 COST 1e0
 u_1_358 dth_2_358 4.1756906423784735e-5
 u_1_358 dda_2_358 -6.041613073085129e1
 u_1_358 dth_3_358 4.1756906423784735e-5
 u_1_358 dda_3_358 -6.041613073085129e1
 u_1_359 COST 1e0
 u_1_359 dth_2_359 4.1756906423784735e-5
 u_1_359 dda_2_359 -6.041613073085129e1
 u_1_359 dth_3_359 4.1756906423784735e-5
 u_1_359 dda_3_359 -6.041613073085129e1
 u_1_360 COST 1e0
 u_1_360 dth_2_360 4.1756906423784735e-5
 u_1_360 dda_2_360 -6.041613073085129e1
 u_1_360 dth_3_360 4.1756906423784735e-5
 u_1_360 dda_3_360 -6.041613073085129e1
 u_1_361 COST 1e0
 u_1_361 dth_2_361 4.1756906423784735e-5
 u_1_361 dda_2_361 -6.041613073085129e1
 u_1_361 dth_3_361 4.1756906423784735e-5
 u_1_361 dda_3_361 -6.041613073085129e1
 u_1_362 COST 1e0
 u_1_362 dth_2_362 4.1756906423784735e-5
 u_1_362 dda_2_362 -6.041613073085129e1
 u_1_362 dth_3_362 4.1756906423784735e-5
 u_1_362 dda_3_362 -6.041613073085129e1
 u_1_363 COST 1e0
 u_1_363 dth_2_363 4.1756906423784735e-5
 u_1_363 dda_2_363 -6.041613073085129e1
 u_1_363 dth_3_363 4.1756906423784735e-5
 u_1_363 dda_3_363 -6.041613073085129e1
 u_1_364 COST 1e0
 u_1_364 dth_2_364 4.1756906423784735e-5
 u_1_364 dda_2_364 -6.041613073085129e1
 u_1_364 dth_3_364 4.1756906423784735e-5
 u_1_364 dda_3_364 -6.041613073085129e1
 u_1_365 COST 1e0
 u_1_365 dth_2_365 4.1756906423784735e-5
 u_1_365 dda_2_365 -6.041613073085129e1
 u_1_365 dth_3_365 4.1756906423784735e-5
 u_1_365 dda_3_365 -6.041613073085129e1
 u_1_366 COST 1e0
 u_1_366 dth_2_366 4.1756906423784735e-5
 u_1_366 dda_2_366 -6.041613073085129e1
 u_1_366 dth_3_366 4.1756906423784735e-5
 u_1_366 dda_3_366 -6.041613073085129e1
 u_1_367 COST 1e0
 u_1_367 dth_2_367 4.1756906423784735e-5
 u_1_367 dda_2_367 -6.041613073085129e1
 u_1_367 dth_3_367 4.1756906423784735e-5
 u_1_367 dda_3_367 -6.041613073085129e1
 u_1_368 COST 1e0
 u_1_368 dth_2_368 4.1756906423784735e-5
 u_1_368 dda_2_368 -6.041613073085129e1
 u_1_368 dth_3_368 4.1756906423784735e-5
 u_1_368 dda_3_368 -6.041613073085129e1
 u_1_369 COST 1e0
 u_1_369 dth_2_369 4.1756906423784735e-5
 u_1_369 dda_2_369 -6.041613073085129e1
 u_1_369 dth_3_369 4.1756906423784735e-5
 u_1_369 dda_3_369 -6.041613073085129e1
 u_1_370 COST 1e0
 u_1_370 dth_2_370 4.1756906423784735e-5
 u_1_370 dda_2_370 -6.041613073085129e1
 u_1_370 dth_3_370 4.1756906423784735e-5
 u_1_370 dda_3_370 -6.041613073085129e1
 u_1_371 COST 1e0
 u_1_371 dth_2_371 4.1756906423784735e-5
 u_1_371 dda_2_371 -6.041613073085129e1
 u_1_371 dth_3_371 4.1756906423784735e-5
 u_1_371 dda_3_371 -6.041613073085129e1
 u_1_372 COST 1e0
 u_1_372 dth_2_372 4.1756906423784735e-5
 u_1_372 dda_2_372 -6.041613073085129e1
 u_1_372 dth_3_372 4.1756906423784735e-5
 u_1_372 dda_3_372 -6.041613073085129e1
 u_1_373 COST 1e0
 u_1_373 dth_2_373 4.1756906423784735e-5
 u_1_373 dda_2_373 -6.041613073085129e1
 u_1_373 dth_3_373 4.1756906423784735e-5
 u_1_373 dda_3_373 -6.041613073085129e1
 u_1_374 COST 1e0
 u_1_374 dth_2_374 4.1756906423784735e-5
 u_1_374 dda_2_374 -6.041613073085129e1
 u_1_374 dth_3_374 4.1756906423784735e-5
 u_1_374 dda_3_374 -6.041613073085129e1
 u_1_375 COST 1e0
 u_1_375 dth_2_375 4.1756906423784735e-5
 u_1_375 dda_2_375 -6.041613073085129e1
 u_1_375 dth_3_375 4.1756906423784735e-5
 u_1_375 dda_3_375 -6.041613073085129e1
 u_1_376 COST 1e0
 u_1_376 dth_2_376 4.1756906423784735e-5
 u_1_376 dda_2_376 -6.041613073085129e1
 u_1_376 dth_3_376 4.1756906423784735e-5
 u_1_376 dda_3_376 -6.041613073085129e1
 u_1_377 COST 1e0
 u_1_377 dth_2_377 4.1756906423784735e-5
 u_1_377 dda_2_377 -6.041613073085129e1
 u_1_377 dth_3_377 4.1756906423784735e-5
 u_1_377 dda_3_377 -6.041613073085129e1
 u_1_378 COST 1e0
 u_1_378 dth_2_378 4.1756906423784735e-5
 u_1_378 dda_2_378 -6.041613073085129e1
 u_1_378 dth_3_378 4.1756906423784735e-5
 u_1_378 dda_3_378 -6.041613073085129e1
 u_1_379 COST 1e0
 u_1_379 dth_2_379 4.1756906423784735e-5
 u_1_379 dda_2_379 -6.041613073085129e1
 u_1_379 dth_3_379 4.1756906423784735e-5
 u_1_379 dda_3_379 -6.041613073085129e1
 u_1_380 COST 1e0
 u_1_380 dth_2_380 4.1756906423784735e-5
 u_1_380 dda_2_380 -6.041613073085129e1
 u_1_380 dth_3_380 4.1756906423784735e-5
 u_1_380 dda_3_380 -6.041613073085129e1
 u_1_381 COST 1e0
 u_1_381 dth_2_381 4.1756906423784735e-5
 u_1_381 dda_2_381 -6.041613073085129e1
 u_1_381 dth_3_381 4.1756906423784735e-5
 u_1_381 dda_3_381 -6.041613073085129e1
 u_1_382 COST 1e0
 u_1_382 dth_2_382 4.1756906423784735e-5
 u_1_382 dda_2_382 -6.041613073085129e1
 u_1_382 dth_3_382 4.1756906423784735e-5
 u_1_382 dda_3_382 -6.041613073085129e1
 u_1_383 COST 1e0
 u_1_383 dth_2_383 4.1756906423784735e-5
 u_1_383 dda_2_383 -6.041613073085129e1
 u_1_383 dth_3_383 4.1756906423784735e-5
 u_1_383 dda_3_383 -6.041613073085129e1
 u_1_384 COST 1e0
 u_1_384 dth_2_384 4.1756906423784735e-5
 u_1_384 dda_2_384 -6.041613073085129e1
 u_1_384 dth_3_384 4.1756906423784735e-5
 u_1_384 dda_3_384 -6.041613073085129e1
 u_1_385 COST 1e0
 u_1_385 dth_2_385 4.1756906423784735e-5
 u_1_385 dda_2_385 -6.041613073085129e1
 u_1_385 dth_3_385 4.1756906423784735e-5
 u_1_385 dda_3_385 -6.041613073085129e1
 u_1_386 COST 1e0
 u_1_386 dth_2_386 4.1756906423784735e-5
 u_1_386 dda_2_386 -6.041613073085129e1
 u_1_386 dth_3_386 4.1756906423784735e-5
 u_1_386 dda_3_386 -6.041613073085129e1
 u_1_387 COST 1e0
 u_1_387 dth_2_387 4.1756906423784735e-5
 u_1_387 dda_2_387 -6.041613073085129e1
 u_1_387 dth_3_387 4.1756906423784735e-5
 u_1_387 dda_3_387 -6.041613073085129e1
 u_1_388 COST 1e0
 u_1_388 dth_2_388 4.1756906423784735e-5
 u_1_388 dda_2_388 -6.041613073085129e1
 u_1_388 dth_3_388 4.1756906423784735e-5
 u_1_388 dda_3_388 -6.041613073085129e1
 u_1_389 COST 1e0
 u_1_389 dth_2_389 4.1756906423784735e-5
 u_1_389 dda_2_389 -6.041613073085129e1
 u_1_389 dth_3_389 4.1756906423784735e-5
 u_1_389 dda_3_389 -6.041613073085129e1
 u_1_390 COST 1e0
 u_1_390 dth_2_390 4.1756906423784735e-5
 u_1_390 dda_2_390 -6.041613073085129e1
 u_1_390 dth_3_390 4.1756906423784735e-5
 u_1_390 dda_3_390 -6.041613073085129e1
 u_1_391 COST 1e0
 u_1_391 dth_2_391 4.1756906423784735e-5
 u_1_391 dda_2_391 -6.041613073085129e1
 u_1_391 dth_3_391 4.1756906423784735e-5
 u_1_391 dda_3_391 -6.041613073085129e1
 u_1_392 COST 1e0
 u_1_392 dth_2_392 4.1756906423784735e-5
 u_1_392 dda_2_392 -6.041613073085129e1
 u_1_392 dth_3_392 4.1756906423784735e-5
 u_1_392 dda_3_392 -6.041613073085129e1
 u_1_393 COST 1e0
 u_1_393 dth_2_393 4.1756906423784735e-5
 u_1_393 dda_2_393 -6.041613073085129e1
 u_1_393 dth_3_393 4.1756906423784735e-5
 u_1_393 dda_3_393 -6.041613073085129e1
 u_1_394 COST 1e0
 u_1_394 dth_2_394 4.1756906423784735e-5
 u_1_394 dda_2_394 -6.041613073085129e1
 u_1_394 dth_3_394 4.1756906423784735e-5
 u_1_394 dda_3_394 -6.041613073085129e1
 u_1_395 COST 1e0
 u_1_395 dth_2_395 4.1756906423784735e-5
 u_1_395 dda_2_395 -6.041613073085129e1
 u_1_395 dth_3_395 4.1756906423784735e-5
 u_1_395 dda_3_395 -6.041613073085129e1
 u_1_396 COST 1e0
 u_1_396 dth_2_396 4.1756906423784735e-5
 u_1_396 dda_2_396 -6.041613073085129e1
 u_1_396 dth_3_396 4.1756906423784735e-5
 u_1_396 dda_3_396 -6.041613073085129e1
 u_1_397 COST 1e0
 u_1_397 dth_2_397 4.1756906423784735e-5
 u_1_397 dda_2_397 -6.041613073085129e1
 u_1_397 dth_3_397 4.1756906423784735e-5
 u_1_397 dda_3_397 -6.041613073085129e1
 u_1_398 COST 1e0
 u_1_398 dth_2_398 4.1756906423784735e-5
 u_1_398 dda_2_398 -6.041613073085129e1
 u_1_398 dth_3_398 4.1756906423784735e-5
 u_1_398 dda_3_398 -6.041613073085129e1
 u_1_399 COST 1e0
 u_1_399 dth_2_399 4.1756906423784735e-5
 u_1_399 dda_2_399 -6.041613073085129e1
 u_1_399 dth_3_399 4.1756906423784735e-5
 u_1_399 dda_3_399 -6.041613073085129e1
 u_1_400 COST 1e0
 u_1_400 dth_2_400 4.1756906423784735e-5
 u_1_400 dda_2_400 -6.041613073085129e1
 u_1_400 dth_3_400 4.1756906423784735e-5
 u_1_400 dda_3_400 -6.041613073085129e1
 u_1_401 COST 1e0
 u_1_401 dth_2_401 4.1756906423784735e-5
 u_1_401 dda_2_401 -6.041613073085129e1
 u_1_401 dth_3_401 4.1756906423784735e-5
 u_1_401 dda_3_401 -6.041613073085129e1
 u_1_402 COST 1e0
 u_1_402 dth_2_402 4.1756906423784735e-5
 u_1_402 dda_2_402 -6.041613073085129e1
 u_1_402 dth_3_402 4.1756906423784735e-5
 u_1_402 dda_3_402 -6.041613073085129e1
 u_1_403 COST 1e0
 u_1_403 dth_2_403 4.1756906423784735e-5
 u_1_403 dda_2_403 -6.041613073085129e1
 u_1_403 dth_3_403 4.1756906423784735e-5
 u_1_403 dda_3_403 -6.041613073085129e1
 u_1_404 COST 1e0
 u_1_404 dth_2_404 4.1756906423784735e-5
 u_1_404 dda_2_404 -6.041613073085129e1
 u_1_404 dth_3_404 4.1756906423784735e-5
 u_1_404 dda_3_404 -6.041613073085129e1
 u_1_405 COST 1e0
 u_1_405 dth_2_405 4.1756906423784735e-5
 u_1_405 dda_2_405 -6.041613073085129e1
 u_1_405 dth_3_405 4.1756906423784735e-5
 u_1_405 dda_3_405 -6.041613073085129e1
 u_1_406 COST 1e0
 u_1_406 dth_2_406 4.1756906423784735e-5
 u_1_406 dda_2_406 -6.041613073085129e1
 u_1_406 dth_3_406 4.1756906423784735e-5
 u_1_406 dda_3_406 -6.041613073085129e1
 u_1_407 COST 1e0
 u_1_407 dth_2_407 4.1756906423784735e-5
 u_1_407 dda_2_407 -6.041613073085129e1
 u_1_407 dth_3_407 4.1756906423784735e-5
 u_1_407 dda_3_407 -6.041613073085129e1
 u_1_408 COST 1e0
 u_1_408 dth_2_408 4.1756906423784735e-5
 u_1_408 dda_2_408 -6.041613073085129e1
 u_1_408 dth_3_408 4.1756906423784735e-5
 u_1_408 dda_3_408 -6.041613073085129e1
 u_1_409 COST 1e0
 u_1_409 dth_2_409 4.1756906423784735e-5
 u_1_409 dda_2_409 -6.041613073085129e1
 u_1_409 dth_3_409 4.1756906423784735e-5
 u_1_409 dda_3_409 -6.041613073085129e1
 u_1_410 COST 1e0
 u_1_410 dth_2_410 4.1756906423784735e-5
 u_1_410 dda_2_410 -6.041613073085129e1
 u_1_410 dth_3_410 4.1756906423784735e-5
 u_1_410 dda_3_410 -6.041613073085129e1
 u_1_411 COST 1e0
 u_1_411 dth_2_411 4.1756906423784735e-5
 u_1_411 dda_2_411 -6.041613073085129e1
 u_1_411 dth_3_411 4.1756906423784735e-5
 u_1_411 dda_3_411 -6.041613073085129e1
 u_1_412 COST 1e0
 u_1_412 dth_2_412 4.1756906423784735e-5
 u_1_412 dda_2_412 -6.041613073085129e1
 u_1_412 dth_3_412 4.1756906423784735e-5
 u_1_412 dda_3_412 -6.041613073085129e1
 u_1_413 COST 1e0
 u_1_413 dth_2_413 4.1756906423784735e-5
 u_1_413 dda_2_413 -6.041613073085129e1
 u_1_413 dth_3_413 4.1756906423784735e-5
 u_1_413 dda_3_413 -6.041613073085129e1
 u_1_414 COST 1e0
 u_1_414 dth_2_414 4.1756906423784735e-5
 u_1_414 dda_2_414 -6.041613073085129e1
 u_1_414 dth_3_414 4.1756906423784735e-5
 u_1_414 dda_3_414 -6.041613073085129e1
 u_1_415 COST 1e0
 u_1_415 dth_2_415 4.1756906423784735e-5
 u_1_415 dda_2_415 -6.041613073085129e1
 u_1_415 dth_3_415 4.1756906423784735e-5
 u_1_415 dda_3_415 -6.041613073085129e1
 u_1_416 COST 1e0
 u_1_416 dth_2_416 4.1756906423784735e-5
 u_1_416 dda_2_416 -6.041613073085129e1
 u_1_416 dth_3_416 4.1756906423784735e-5
 u_1_416 dda_3_416 -6.041613073085129e1
 u_1_417 COST 1e0
 u_1_417 dth_2_417 4.1756906423784735e-5
 u_1_417 dda_2_417 -6.041613073085129e1
 u_1_417 dth_3_417 4.1756906423784735e-5
 u_1_417 dda_3_417 -6.041613073085129e1
 u_1_418 COST 1e0
 u_1_418 dth_2_418 4.1756906423784735e-5
 u_1_418 dda_2_418 -6.041613073085129e1
 u_1_418 dth_3_418 4.1756906423784735e-5
 u_1_418 dda_3_418 -6.041613073085129e1
 u_1_419 COST 1e0
 u_1_419 dth_2_419 4.1756906423784735e-5
 u_1_419 dda_2_419 -6.041613073085129e1
 u_1_419 dth_3_419 4.1756906423784735e-5
 u_1_419 dda_3_419 -6.041613073085129e1
 u_1_420 COST 1e0
 u_1_420 dth_2_420 4.1756906423784735e-5
 u_1_420 dda_2_420 -6.041613073085129e1
 u_1_420 dth_3_420 4.1756906423784735e-5
 u_1_420 dda_3_420 -6.041613073085129e1
 u_1_421 COST 1e0
 u_1_421 dth_2_421 4.1756906423784735e-5
 u_1_421 dda_2_421 -6.041613073085129e1
 u_1_421 dth_3_421 4.1756906423784735e-5
 u_1_421 dda_3_421 -6.041613073085129e1
 u_1_422 COST 1e0
 u_1_422 dth_2_422 4.1756906423784735e-5
 u_1_422 dda_2_422 -6.041613073085129e1
 u_1_422 dth_3_422 4.1756906423784735e-5
 u_1_422 dda_3_422 -6.041613073085129e1
 u_1_423 COST 1e0
 u_1_423 dth_2_423 4.1756906423784735e-5
 u_1_423 dda_2_423 -6.041613073085129e1
 u_1_423 dth_3_423 4.1756906423784735e-5
 u_1_423 dda_3_423 -6.041613073085129e1
 u_1_424 COST 1e0
 u_1_424 dth_2_424 4.1756906423784735e-5
 u_1_424 dda_2_424 -6.041613073085129e1
 u_1_424 dth_3_424 4.1756906423784735e-5
 u_1_424 dda_3_424 -6.041613073085129e1
 u_1_425 COST 1e0
 u_1_425 dth_2_425 4.1756906423784735e-5
 u_1_425 dda_2_425 -6.041613073085129e1
 u_1_425 dth_3_425 4.1756906423784735e-5
 u_1_425 dda_3_425 -6.041613073085129e1
 u_1_426 COST 1e0
 u_1_426 dth_2_426 4.1756906423784735e-5
 u_1_426 dda_2_426 -6.041613073085129e1
 u_1_426 dth_3_426 4.1756906423784735e-5
 u_1_426 dda_3_426 -6.041613073085129e1
 u_1_427 COST 1e0
 u_1_427 dth_2_427 4.1756906423784735e-5
 u_1_427 dda_2_427 -6.041613073085129e1
 u_1_427 dth_3_427 4.1756906423784735e-5
 u_1_427 dda_3_427 -6.041613073085129e1
 u_1_428 COST 1e0
 u_1_428 dth_2_428 4.1756906423784735e-5
 u_1_428 dda_2_428 -6.041613073085129e1
 u_1_428 dth_3_428 4.1756906423784735e-5
 u_1_428 dda_3_428 -6.041613073085129e1
 u_1_429 COST 1e0
 u_1_429 dth_2_429 4.1756906423784735e-5
 u_1_429 dda_2_429 -6.041613073085129e1
 u_1_429 dth_3_429 4.1756906423784735e-5
 u_1_429 dda_3_429 -6.041613073085129e1
 u_1_430 COST 1e0
 u_1_430 dth_2_430 4.1756906423784735e-5
 u_1_430 dda_2_430 -6.041613073085129e1
 u_1_430 dth_3_430 4.1756906423784735e-5
 u_1_430 dda_3_430 -6.041613073085129e1
 u_1_431 COST 1e0
 u_1_431 dth_2_431 4.1756906423784735e-5
 u_1_431 dda_2_431 -6.041613073085129e1
 u_1_431 dth_3_431 4.1756906423784735e-5
 u_1_431 dda_3_431 -6.041613073085129e1
 u_1_432 COST 1e0
 u_1_432 dth_2_432 4.1756906423784735e-5
 u_1_432 dda_2_432 -6.041613073085129e1
 u_1_432 dth_3_432 4.1756906423784735e-5
 u_1_432 dda_3_432 -6.041613073085129e1
 u_1_433 COST 1e0
 u_1_433 dth_2_433 4.1756906423784735e-5
 u_1_433 dda_2_433 -6.041613073085129e1
 u_1_433 dth_3_433 4.1756906423784735e-5
 u_1_433 dda_3_433 -6.041613073085129e1
 u_1_434 COST 1e0
 u_1_434 dth_2_434 4.1756906423784735e-5
 u_1_434 dda_2_434 -6.041613073085129e1
 u_1_434 dth_3_434 4.1756906423784735e-5
 u_1_434 dda_3_434 -6.041613073085129e1
 u_1_435 COST 1e0
 u_1_435 dth_2_435 4.1756906423784735e-5
 u_1_435 dda_2_435 -6.041613073085129e1
 u_1_435 dth_3_435 4.1756906423784735e-5
 u_1_435 dda_3_435 -6.041613073085129e1
 u_1_436 COST 1e0
 u_1_436 dth_2_436 4.1756906423784735e-5
 u_1_436 dda_2_436 -6.041613073085129e1
 u_1_436 dth_3_436 4.1756906423784735e-5
 u_1_436 dda_3_436 -6.041613073085129e1
 u_1_437 COST 1e0
 u_1_437 dth_2_437 4.1756906423784735e-5
 u_1_437 dda_2_437 -6.041613073085129e1
 u_1_437 dth_3_437 4.1756906423784735e-5
 u_1_437 dda_3_437 -6.041613073085129e1
 u_1_438 COST 1e0
 u_1_438 dth_2_438 4.1756906423784735e-5
 u_1_438 dda_2_438 -6.041613073085129e1
 u_1_438 dth_3_438 4.1756906423784735e-5
 u_1_438 dda_3_438 -6.041613073085129e1
 u_1_439 COST 1e0
 u_1_439 dth_2_439 4.1756906423784735e-5
 u_1_439 dda_2_439 -6.041613073085129e1
 u_1_439 dth_3_439 4.1756906423784735e-5
 u_1_439 dda_3_439 -6.041613073085129e1
 u_1_440 COST 1e0
 u_1_440 dth_2_440 4.1756906423784735e-5
 u_1_440 dda_2_440 -6.041613073085129e1
 u_1_440 dth_3_440 4.1756906423784735e-5
 u_1_440 dda_3_440 -6.041613073085129e1
 u_1_441 COST 1e0
 u_1_441 dth_2_441 4.1756906423784735e-5
 u_1_441 dda_2_441 -6.041613073085129e1
 u_1_441 dth_3_441 4.1756906423784735e-5
 u_1_441 dda_3_441 -6.041613073085129e1
 u_1_442 COST 1e0
 u_1_442 dth_2_442 4.1756906423784735e-5
 u_1_442 dda_2_442 -6.041613073085129e1
 u_1_442 dth_3_442 4.1756906423784735e-5
 u_1_442 dda_3_442 -6.041613073085129e1
 u_1_443 COST 1e0
 u_1_443 dth_2_443 4.1756906423784735e-5
 u_1_443 dda_2_443 -6.041613073085129e1
 u_1_443 dth_3_443 4.1756906423784735e-5
 u_1_443 dda_3_443 -6.041613073085129e1
 u_1_444 COST 1e0
 u_1_444 dth_2_444 4.1756906423784735e-5
 u_1_444 dda_2_444 -6.041613073085129e1
 u_1_444 dth_3_444 4.1756906423784735e-5
 u_1_444 dda_3_444 -6.041613073085129e1
 u_1_445 COST 1e0
 u_1_445 dth_2_445 4.1756906423784735e-5
 u_1_445 dda_2_445 -6.041613073085129e1
 u_1_445 dth_3_445 4.1756906423784735e-5
 u_1_445 dda_3_445 -6.041613073085129e1
 u_1_446 COST 1e0
 u_1_446 dth_2_446 4.1756906423784735e-5
 u_1_446 dda_2_446 -6.041613073085129e1
 u_1_446 dth_3_446 4.1756906423784735e-5
 u_1_446 dda_3_446 -6.041613073085129e1
 u_1_447 COST 1e0
 u_1_447 dth_2_447 4.1756906423784735e-5
 u_1_447 dda_2_447 -6.041613073085129e1
 u_1_447 dth_3_447 4.1756906423784735e-5
 u_1_447 dda_3_447 -6.041613073085129e1
 u_1_448 COST 1e0
 u_1_448 dth_2_448 4.1756906423784735e-5
 u_1_448 dda_2_448 -6.041613073085129e1
 u_1_448 dth_3_448 4.1756906423784735e-5
 u_1_448 dda_3_448 -6.041613073085129e1
 u_1_449 COST 1e0
 u_1_449 dth_2_449 4.1756906423784735e-5
 u_1_449 dda_2_449 -6.041613073085129e1
 u_1_449 dth_3_449 4.1756906423784735e-5
 u_1_449 dda_3_449 -6.041613073085129e1
 u_1_450 COST 1e0
 u_1_450 dth_2_450 4.1756906423784735e-5
 u_1_450 dda_2_450 -6.041613073085129e1
 u_1_450 dth_3_450 4.1756906423784735e-5
 u_1_450 dda_3_450 -6.041613073085129e1
 u_1_451 COST 1e0
 u_1_451 dth_2_451 4.1756906423784735e-5
 u_1_451 dda_2_451 -6.041613073085129e1
 u_1_451 dth_3_451 4.1756906423784735e-5
 u_1_451 dda_3_451 -6.041613073085129e1
 u_1_452 COST 1e0
 u_1_452 dth_2_452 4.1756906423784735e-5
 u_1_452 dda_2_452 -6.041613073085129e1
 u_1_452 dth_3_452 4.1756906423784735e-5
 u_1_452 dda_3_452 -6.041613073085129e1
 u_1_453 COST 1e0
 u_1_453 dth_2_453 4.1756906423784735e-5
 u_1_453 dda_2_453 -6.041613073085129e1
 u_1_453 dth_3_453 4.1756906423784735e-5
 u_1_453 dda_3_453 -6.041613073085129e1
 u_1_454 COST 1e0
 u_1_454 dth_2_454 4.1756906423784735e-5
 u_1_454 dda_2_454 -6.041613073085129e1
 u_1_454 dth_3_454 4.1756906423784735e-5
 u_1_454 dda_3_454 -6.041613073085129e1
 u_1_455 COST 1e0
 u_1_455 dth_2_455 4.1756906423784735e-5
 u_1_455 dda_2_455 -6.041613073085129e1
 u_1_455 dth_3_455 4.1756906423784735e-5
 u_1_455 dda_3_455 -6.041613073085129e1
 u_1_456 COST 1e0
 u_1_456 dth_2_456 4.1756906423784735e-5
 u_1_456 dda_2_456 -6.041613073085129e1
 u_1_456 dth_3_456 4.1756906423784735e-5
 u_1_456 dda_3_456 -6.041613073085129e1
 u_1_457 COST 1e0
 u_1_457 dth_2_457 4.1756906423784735e-5
 u_1_457 dda_2_457 -6.041613073085129e1
 u_1_457 dth_3_457 4.1756906423784735e-5
 u_1_457 dda_3_457 -6.041613073085129e1
 u_1_458 COST 1e0
 u_1_458 dth_2_458 4.1756906423784735e-5
 u_1_458 dda_2_458 -6.041613073085129e1
 u_1_458 dth_3_458 4.1756906423784735e-5
 u_1_458 dda_3_458 -6.041613073085129e1
 u_1_459 COST 1e0
 u_1_459 dth_2_459 4.1756906423784735e-5
 u_1_459 dda_2_459 -6.041613073085129e1
 u_1_459 dth_3_459 4.1756906423784735e-5
 u_1_459 dda_3_459 -6.041613073085129e1
 u_1_460 COST 1e0
 u_1_460 dth_2_460 4.1756906423784735e-5
 u_1_460 dda_2_460 -6.041613073085129e1
 u_1_460 dth_3_460 4.1756906423784735e-5
 u_1_460 dda_3_460 -6.041613073085129e1
 u_1_461 COST 1e0
 u_1_461 dth_2_461 4.1756906423784735e-5
 u_1_461 dda_2_461 -6.041613073085129e1
 u_1_461 dth_3_461 4.1756906423784735e-5
 u_1_461 dda_3_461 -6.041613073085129e1
 u_1_462 COST 1e0
 u_1_462 dth_2_462 4.1756906423784735e-5
 u_1_462 dda_2_462 -6.041613073085129e1
 u_1_462 dth_3_462 4.1756906423784735e-5
 u_1_462 dda_3_462 -6.041613073085129e1
 u_1_463 COST 1e0
 u_1_463 dth_2_463 4.1756906423784735e-5
 u_1_463 dda_2_463 -6.041613073085129e1
 u_1_463 dth_3_463 4.1756906423784735e-5
 u_1_463 dda_3_463 -6.041613073085129e1
 u_1_464 COST 1e0
 u_1_464 dth_2_464 4.1756906423784735e-5
 u_1_464 dda_2_464 -6.041613073085129e1
 u_1_464 dth_3_464 4.1756906423784735e-5
 u_1_464 dda_3_464 -6.041613073085129e1
 u_1_465 COST 1e0
 u_1_465 dth_2_465 4.1756906423784735e-5
 u_1_465 dda_2_465 -6.041613073085129e1
 u_1_465 dth_3_465 4.1756906423784735e-5
 u_1_465 dda_3_465 -6.041613073085129e1
 u_1_466 COST 1e0
 u_1_466 dth_2_466 4.1756906423784735e-5
 u_1_466 dda_2_466 -6.041613073085129e1
 u_1_466 dth_3_466 4.1756906423784735e-5
 u_1_466 dda_3_466 -6.041613073085129e1
 u_1_467 COST 1e0
 u_1_467 dth_2_467 4.1756906423784735e-5
 u_1_467 dda_2_467 -6.041613073085129e1
 u_1_467 dth_3_467 4.1756906423784735e-5
 u_1_467 dda_3_467 -6.041613073085129e1
 u_1_468 COST 1e0
 u_1_468 dth_2_468 4.1756906423784735e-5
 u_1_468 dda_2_468 -6.041613073085129e1
 u_1_468 dth_3_468 4.1756906423784735e-5
 u_1_468 dda_3_468 -6.041613073085129e1
 u_1_469 COST 1e0
 u_1_469 dth_2_469 4.1756906423784735e-5
 u_1_469 dda_2_469 -6.041613073085129e1
 u_1_469 dth_3_469 4.1756906423784735e-5
 u_1_469 dda_3_469 -6.041613073085129e1
 u_1_470 COST 1e0
 u_1_470 dth_2_470 4.1756906423784735e-5
 u_1_470 dda_2_470 -6.041613073085129e1
 u_1_470 dth_3_470 4.1756906423784735e-5
 u_1_470 dda_3_470 -6.041613073085129e1
 u_1_471 COST 1e0
 u_1_471 dth_2_471 4.1756906423784735e-5
 u_1_471 dda_2_471 -6.041613073085129e1
 u_1_471 dth_3_471 4.1756906423784735e-5
 u_1_471 dda_3_471 -6.041613073085129e1
 u_1_472 COST 1e0
 u_1_472 dth_2_472 4.1756906423784735e-5
 u_1_472 dda_2_472 -6.041613073085129e1
 u_1_472 dth_3_472 4.1756906423784735e-5
 u_1_472 dda_3_472 -6.041613073085129e1
 u_1_473 COST 1e0
 u_1_473 dth_2_473 4.1756906423784735e-5
 u_1_473 dda_2_473 -6.041613073085129e1
 u_1_473 dth_3_473 4.1756906423784735e-5
 u_1_473 dda_3_473 -6.041613073085129e1
 u_1_474 COST 1e0
 u_1_474 dth_2_474 4.1756906423784735e-5
 u_1_474 dda_2_474 -6.041613073085129e1
 u_1_474 dth_3_474 4.1756906423784735e-5
 u_1_474 dda_3_474 -6.041613073085129e1
 u_1_475 COST 1e0
 u_1_475 dth_2_475 4.1756906423784735e-5
 u_1_475 dda_2_475 -6.041613073085129e1
 u_1_475 dth_3_475 4.1756906423784735e-5
 u_1_475 dda_3_475 -6.041613073085129e1
 u_1_476 COST 1e0
 u_1_476 dth_2_476 4.1756906423784735e-5
 u_1_476 dda_2_476 -6.041613073085129e1
 u_1_476 dth_3_476 4.1756906423784735e-5
 u_1_476 dda_3_476 -6.041613073085129e1
 u_1_477 COST 1e0
 u_1_477 dth_2_477 4.1756906423784735e-5
 u_1_477 dda_2_477 -6.041613073085129e1
 u_1_477 dth_3_477 4.1756906423784735e-5
 u_1_477 dda_3_477 -6.041613073085129e1
 u_1_478 COST 1e0
 u_1_478 dth_2_478 4.1756906423784735e-5
 u_1_478 dda_2_478 -6.041613073085129e1
 u_1_478 dth_3_478 4.1756906423784735e-5
 u_1_478 dda_3_478 -6.041613073085129e1
 u_1_479 COST 1e0
 u_1_479 dth_2_479 4.1756906423784735e-5
 u_1_479 dda_2_479 -6.041613073085129e1
 u_1_479 dth_3_479 4.1756906423784735e-5
 u_1_479 dda_3_479 -6.041613073085129e1
 u_1_480 COST 1e0
 u_1_480 dth_2_480 4.1756906423784735e-5
 u_1_480 dda_2_480 -6.041613073085129e1
 u_1_480 dth_3_480 4.1756906423784735e-5
 u_1_480 dda_3_480 -6.041613073085129e1
 u_1_481 COST 1e0
 u_1_481 dth_2_481 4.1756906423784735e-5
 u_1_481 dda_2_481 -6.041613073085129e1
 u_1_481 dth_3_481 4.1756906423784735e-5
 u_1_481 dda_3_481 -6.041613073085129e1
 u_1_482 COST 1e0
 u_1_482 dth_2_482 4.1756906423784735e-5
 u_1_482 dda_2_482 -6.041613073085129e1
 u_1_482 dth_3_482 4.1756906423784735e-5
 u_1_482 dda_3_482 -6.041613073085129e1
 u_1_483 COST 1e0
 u_1_483 dth_2_483 4.1756906423784735e-5
 u_1_483 dda_2_483 -6.041613073085129e1
 u_1_483 dth_3_483 4.1756906423784735e-5
 u_1_483 dda_3_483 -6.041613073085129e1
 u_1_484 COST 1e0
 u_1_484 dth_2_484 4.1756906423784735e-5
 u_1_484 dda_2_484 -6.041613073085129e1
 u_1_484 dth_3_484 4.1756906423784735e-5
 u_1_484 dda_3_484 -6.041613073085129e1
 u_1_485 COST 1e0
 u_1_485 dth_2_485 4.1756906423784735e-5
 u_1_485 dda_2_485 -6.041613073085129e1
 u_1_485 dth_3_485 4.1756906423784735e-5
 u_1_485 dda_3_485 -6.041613073085129e1
 u_1_486 COST 1e0
 u_1_486 dth_2_486 4.1756906423784735e-5
 u_1_486 dda_2_486 -6.041613073085129e1
 u_1_486 dth_3_486 4.1756906423784735e-5
 u_1_486 dda_3_486 -6.041613073085129e1
 u_1_487 COST 1e0
 u_1_487 dth_2_487 4.1756906423784735e-5
 u_1_487 dda_2_487 -6.041613073085129e1
 u_1_487 dth_3_487 4.1756906423784735e-5
 u_1_487 dda_3_487 -6.041613073085129e1
 u_1_488 COST 1e0
 u_1_488 dth_2_488 4.1756906423784735e-5
 u_1_488 dda_2_488 -6.041613073085129e1
 u_1_488 dth_3_488 4.1756906423784735e-5
 u_1_488 dda_3_488 -6.041613073085129e1
 u_1_489 COST 1e0
 u_1_489 dth_2_489 4.1756906423784735e-5
 u_1_489 dda_2_489 -6.041613073085129e1
 u_1_489 dth_3_489 4.1756906423784735e-5
 u_1_489 dda_3_489 -6.041613073085129e1
 u_1_490 COST 1e0
 u_1_490 dth_2_490 4.1756906423784735e-5
 u_1_490 dda_2_490 -6.041613073085129e1
 u_1_490 dth_3_490 4.1756906423784735e-5
 u_1_490 dda_3_490 -6.041613073085129e1
 u_1_491 COST 1e0
 u_1_491 dth_2_491 4.1756906423784735e-5
 u_1_491 dda_2_491 -6.041613073085129e1
 u_1_491 dth_3_491 4.1756906423784735e-5
 u_1_491 dda_3_491 -6.041613073085129e1
 u_1_492 COST 1e0
 u_1_492 dth_2_492 4.1756906423784735e-5
 u_1_492 dda_2_492 -6.041613073085129e1
 u_1_492 dth_3_492 4.1756906423784735e-5
 u_1_492 dda_3_492 -6.041613073085129e1
 u_1_493 COST 1e0
 u_1_493 dth_2_493 4.1756906423784735e-5
 u_1_493 dda_2_493 -6.041613073085129e1
 u_1_493 dth_3_493 4.1756906423784735e-5
 u_1_493 dda_3_493 -6.041613073085129e1
 u_1_494 COST 1e0
 u_1_494 dth_2_494 4.1756906423784735e-5
 u_1_494 dda_2_494 -6.041613073085129e1
 u_1_494 dth_3_494 4.1756906423784735e-5
 u_1_494 dda_3_494 -6.041613073085129e1
 u_1_495 COST 1e0
 u_1_495 dth_2_495 4.1756906423784735e-5
 u_1_495 dda_2_495 -6.041613073085129e1
 u_1_495 dth_3_495 4.1756906423784735e-5
 u_1_495 dda_3_495 -6.041613073085129e1
 u_1_496 COST 1e0
 u_1_496 dth_2_496 4.1756906423784735e-5
 u_1_496 dda_2_496 -6.041613073085129e1
 u_1_496 dth_3_496 4.1756906423784735e-5
 u_1_496 dda_3_496 -6.041613073085129e1
 u_1_497 COST 1e0
 u_1_497 dth_2_497 4.1756906423784735e-5
 u_1_497 dda_2_497 -6.041613073085129e1
 u_1_497 dth_3_497 4.1756906423784735e-5
 u_1_497 dda_3_497 -6.041613073085129e1
 u_1_498 COST 1e0
 u_1_498 dth_2_498 4.1756906423784735e-5
 u_1_498 dda_2_498 -6.041613073085129e1
 u_1_498 dth_3_498 4.1756906423784735e-5
 u_1_498 dda_3_498 -6.041613073085129e1
 u_1_499 COST 1e0
 u_1_499 dth_2_499 4.1756906423784735e-5
 u_1_499 dda_2_499 -6.041613073085129e1
 u_1_499 dth_3_499 4.1756906423784735e-5
 u_1_499 dda_3_499 -6.041613073085129e1
 u_1_500 COST 1e0
 u_1_500 dth_2_500 4.1756906423784735e-5
 u_1_500 dda_2_500 -6.041613073085129e1
 u_1_500 dth_3_500 4.1756906423784735e-5
 u_1_500 dda_3_500 -6.041613073085129e1
 u_1_501 COST 1e0
 u_1_501 dth_2_501 4.1756906423784735e-5
 u_1_501 dda_2_501 -6.041613073085129e1
 u_1_501 dth_3_501 4.1756906423784735e-5
 u_1_501 dda_3_501 -6.041613073085129e1
 u_1_502 COST 1e0
 u_1_502 dth_2_502 4.1756906423784735e-5
 u_1_502 dda_2_502 -6.041613073085129e1
 u_1_502 dth_3_502 4.1756906423784735e-5
 u_1_502 dda_3_502 -6.041613073085129e1
 u_1_503 COST 1e0
 u_1_503 dth_2_503 4.1756906423784735e-5
 u_1_503 dda_2_503 -6.041613073085129e1
 u_1_503 dth_3_503 4.1756906423784735e-5
 u_1_503 dda_3_503 -6.041613073085129e1
 u_1_504 COST 1e0
 u_1_504 dth_2_504 4.1756906423784735e-5
 u_1_504 dda_2_504 -6.041613073085129e1
 u_1_504 dth_3_504 4.1756906423784735e-5
 u_1_504 dda_3_504 -6.041613073085129e1
 u_1_505 COST 1e0
 u_1_505 dth_2_505 4.1756906423784735e-5
 u_1_505 dda_2_505 -6.041613073085129e1
 u_1_505 dth_3_505 4.1756906423784735e-5
 u_1_505 dda_3_505 -6.041613073085129e1
 u_1_506 COST 1e0
 u_1_506 dth_2_506 4.1756906423784735e-5
 u_1_506 dda_2_506 -6.041613073085129e1
 u_1_506 dth_3_506 4.1756906423784735e-5
 u_1_506 dda_3_506 -6.041613073085129e1
 u_1_507 COST 1e0
 u_1_507 dth_2_507 4.1756906423784735e-5
 u_1_507 dda_2_507 -6.041613073085129e1
 u_1_507 dth_3_507 4.1756906423784735e-5
 u_1_507 dda_3_507 -6.041613073085129e1
 u_1_508 COST 1e0
 u_1_508 dth_2_508 4.1756906423784735e-5
 u_1_508 dda_2_508 -6.041613073085129e1
 u_1_508 dth_3_508 4.1756906423784735e-5
 u_1_508 dda_3_508 -6.041613073085129e1
 u_1_509 COST 1e0
 u_1_509 dth_2_509 4.1756906423784735e-5
 u_1_509 dda_2_509 -6.041613073085129e1
 u_1_509 dth_3_509 4.1756906423784735e-5
 u_1_509 dda_3_509 -6.041613073085129e1
 u_1_510 COST 1e0
 u_1_510 dth_2_510 4.1756906423784735e-5
 u_1_510 dda_2_510 -6.041613073085129e1
 u_1_510 dth_3_510 4.1756906423784735e-5
 u_1_510 dda_3_510 -6.041613073085129e1
 u_1_511 COST 1e0
 u_1_511 dth_2_511 4.1756906423784735e-5
 u_1_511 dda_2_511 -6.041613073085129e1
 u_1_511 dth_3_511 4.1756906423784735e-5
 u_1_511 dda_3_511 -6.041613073085129e1
 u_1_512 COST 1e0
 u_1_512 dth_2_512 4.1756906423784735e-5
 u_1_512 dda_2_512 -6.041613073085129e1
 u_1_512 dth_3_512 4.1756906423784735e-5
 u_1_512 dda_3_512 -6.041613073085129e1
 u_1_513 COST 1e0
 u_1_513 dth_2_513 4.1756906423784735e-5
 u_1_513 dda_2_513 -6.041613073085129e1
 u_1_513 dth_3_513 4.1756906423784735e-5
 u_1_513 dda_3_513 -6.041613073085129e1
 u_1_514 COST 1e0
 u_1_514 dth_2_514 4.1756906423784735e-5
 u_1_514 dda_2_514 -6.041613073085129e1
 u_1_514 dth_3_514 4.1756906423784735e-5
 u_1_514 dda_3_514 -6.041613073085129e1
 u_1_515 COST 1e0
 u_1_515 dth_2_515 4.1756906423784735e-5
 u_1_515 dda_2_515 -6.041613073085129e1
 u_1_515 dth_3_515 4.1756906423784735e-5
 u_1_515 dda_3_515 -6.041613073085129e1
 u_1_516 COST 1e0
 u_1_516 dth_2_516 4.1756906423784735e-5
 u_1_516 dda_2_516 -6.041613073085129e1
 u_1_516 dth_3_516 4.1756906423784735e-5
 u_1_516 dda_3_516 -6.041613073085129e1
 u_1_517 COST 1e0
 u_1_517 dth_2_517 4.1756906423784735e-5
 u_1_517 dda_2_517 -6.041613073085129e1
 u_1_517 dth_3_517 4.1756906423784735e-5
 u_1_517 dda_3_517 -6.041613073085129e1
 u_1_518 COST 1e0
 u_1_518 dth_2_518 4.1756906423784735e-5
 u_1_518 dda_2_518 -6.041613073085129e1
 u_1_518 dth_3_518 4.1756906423784735e-5
 u_1_518 dda_3_518 -6.041613073085129e1
 u_1_519 COST 1e0
 u_1_519 dth_2_519 4.1756906423784735e-5
 u_1_519 dda_2_519 -6.041613073085129e1
 u_1_519 dth_3_519 4.1756906423784735e-5
 u_1_519 dda_3_519 -6.041613073085129e1
 u_1_520 COST 1e0
 u_1_520 dth_2_520 4.1756906423784735e-5
 u_1_520 dda_2_520 -6.041613073085129e1
 u_1_520 dth_3_520 4.1756906423784735e-5
 u_1_520 dda_3_520 -6.041613073085129e1
 u_1_521 COST 1e0
 u_1_521 dth_2_521 4.1756906423784735e-5
 u_1_521 dda_2_521 -6.041613073085129e1
 u_1_521 dth_3_521 4.1756906423784735e-5
 u_1_521 dda_3_521 -6.041613073085129e1
 u_1_522 COST 1e0
 u_1_522 dth_2_522 4.1756906423784735e-5
 u_1_522 dda_2_522 -6.041613073085129e1
 u_1_522 dth_3_522 4.1756906423784735e-5
 u_1_522 dda_3_522 -6.041613073085129e1
 u_1_523 COST 1e0
 u_1_523 dth_2_523 4.1756906423784735e-5
 u_1_523 dda_2_523 -6.041613073085129e1
 u_1_523 dth_3_523 4.1756906423784735e-5
 u_1_523 dda_3_523 -6.041613073085129e1
 u_1_524 COST 1e0
 u_1_524 dth_2_524 4.1756906423784735e-5
 u_1_524 dda_2_524 -6.041613073085129e1
 u_1_524 dth_3_524 4.1756906423784735e-5
 u_1_524 dda_3_524 -6.041613073085129e1
 u_1_525 COST 1e0
 u_1_525 dth_2_525 4.1756906423784735e-5
 u_1_525 dda_2_525 -6.041613073085129e1
 u_1_525 dth_3_525 4.1756906423784735e-5
 u_1_525 dda_3_525 -6.041613073085129e1
 u_1_526 COST 1e0
 u_1_526 dth_2_526 4.1756906423784735e-5
 u_1_526 dda_2_526 -6.041613073085129e1
 u_1_526 dth_3_526 4.1756906423784735e-5
 u_1_526 dda_3_526 -6.041613073085129e1
 u_1_527 COST 1e0
 u_1_527 dth_2_527 4.1756906423784735e-5
 u_1_527 dda_2_527 -6.041613073085129e1
 u_1_527 dth_3_527 4.1756906423784735e-5
 u_1_527 dda_3_527 -6.041613073085129e1
 u_1_528 COST 1e0
 u_1_528 dth_2_528 4.1756906423784735e-5
 u_1_528 dda_2_528 -6.041613073085129e1
 u_1_528 dth_3_528 4.1756906423784735e-5
 u_1_528 dda_3_528 -6.041613073085129e1
 u_1_529 COST 1e0
 u_1_529 dth_2_529 4.1756906423784735e-5
 u_1_529 dda_2_529 -6.041613073085129e1
 u_1_529 dth_3_529 4.1756906423784735e-5
 u_1_529 dda_3_529 -6.041613073085129e1
 u_1_530 COST 1e0
 u_1_530 dth_2_530 4.1756906423784735e-5
 u_1_530 dda_2_530 -6.041613073085129e1
 u_1_530 dth_3_530 4.1756906423784735e-5
 u_1_530 dda_3_530 -6.041613073085129e1
 u_1_531 COST 1e0
 u_1_531 dth_2_531 4.1756906423784735e-5
 u_1_531 dda_2_531 -6.041613073085129e1
 u_1_531 dth_3_531 4.1756906423784735e-5
 u_1_531 dda_3_531 -6.041613073085129e1
 u_1_532 COST 1e0
 u_1_532 dth_2_532 4.1756906423784735e-5
 u_1_532 dda_2_532 -6.041613073085129e1
 u_1_532 dth_3_532 4.1756906423784735e-5
 u_1_532 dda_3_532 -6.041613073085129e1
 u_1_533 COST 1e0
 u_1_533 dth_2_533 4.1756906423784735e-5
 u_1_533 dda_2_533 -6.041613073085129e1
 u_1_533 dth_3_533 4.1756906423784735e-5
 u_1_533 dda_3_533 -6.041613073085129e1
 u_1_534 COST 1e0
 u_1_534 dth_2_534 4.1756906423784735e-5
 u_1_534 dda_2_534 -6.041613073085129e1
 u_1_534 dth_3_534 4.1756906423784735e-5
 u_1_534 dda_3_534 -6.041613073085129e1
 u_1_535 COST 1e0
 u_1_535 dth_2_535 4.1756906423784735e-5
 u_1_535 dda_2_535 -6.041613073085129e1
 u_1_535 dth_3_535 4.1756906423784735e-5
 u_1_535 dda_3_535 -6.041613073085129e1
 u_1_536 COST 1e0
 u_1_536 dth_2_536 4.1756906423784735e-5
 u_1_536 dda_2_536 -6.041613073085129e1
 u_1_536 dth_3_536 4.1756906423784735e-5
 u_1_536 dda_3_536 -6.041613073085129e1
 u_1_537 COST 1e0
 u_1_537 dth_2_537 4.1756906423784735e-5
 u_1_537 dda_2_537 -6.041613073085129e1
 u_1_537 dth_3_537 4.1756906423784735e-5
 u_1_537 dda_3_537 -6.041613073085129e1
 u_1_538 COST 1e0
 u_1_538 dth_2_538 4.1756906423784735e-5
 u_1_538 dda_2_538 -6.041613073085129e1
 u_1_538 dth_3_538 4.1756906423784735e-5
 u_1_538 dda_3_538 -6.041613073085129e1
 u_1_539 COST 1e0
 u_1_539 dth_2_539 4.1756906423784735e-5
 u_1_539 dda_2_539 -6.041613073085129e1
 u_1_539 dth_3_539 4.1756906423784735e-5
 u_1_539 dda_3_539 -6.041613073085129e1
 u_1_540 COST 1e0
 u_1_540 dth_2_540 4.1756906423784735e-5
 u_1_540 dda_2_540 -6.041613073085129e1
 u_1_540 dth_3_540 4.1756906423784735e-5
 u_1_540 dda_3_540 -6.041613073085129e1
 u_1_541 COST 1e0
 u_1_541 dth_2_541 4.1756906423784735e-5
 u_1_541 dda_2_541 -6.041613073085129e1
 u_1_541 dth_3_541 4.1756906423784735e-5
 u_1_541 dda_3_541 -6.041613073085129e1
 u_1_542 COST 1e0
 u_1_542 dth_2_542 4.1756906423784735e-5
 u_1_542 dda_2_542 -6.041613073085129e1
 u_1_542 dth_3_542 4.1756906423784735e-5
 u_1_542 dda_3_542 -6.041613073085129e1
 u_1_543 COST 1e0
 u_1_543 dth_2_543 4.1756906423784735e-5
 u_1_543 dda_2_543 -6.041613073085129e1
 u_1_543 dth_3_543 4.1756906423784735e-5
 u_1_543 dda_3_543 -6.041613073085129e1
 u_1_544 COST 1e0
 u_1_544 dth_2_544 4.1756906423784735e-5
 u_1_544 dda_2_544 -6.041613073085129e1
 u_1_544 dth_3_544 4.1756906423784735e-5
 u_1_544 dda_3_544 -6.041613073085129e1
 u_1_545 COST 1e0
 u_1_545 dth_2_545 4.1756906423784735e-5
 u_1_545 dda_2_545 -6.041613073085129e1
 u_1_545 dth_3_545 4.1756906423784735e-5
 u_1_545 dda_3_545 -6.041613073085129e1
 u_1_546 COST 1e0
 u_1_546 dth_2_546 4.1756906423784735e-5
 u_1_546 dda_2_546 -6.041613073085129e1
 u_1_546 dth_3_546 4.1756906423784735e-5
 u_1_546 dda_3_546 -6.041613073085129e1
 u_1_547 COST 1e0
 u_1_547 dth_2_547 4.1756906423784735e-5
 u_1_547 dda_2_547 -6.041613073085129e1
 u_1_547 dth_3_547 4.1756906423784735e-5
 u_1_547 dda_3_547 -6.041613073085129e1
 u_1_548 COST 1e0
 u_1_548 dth_2_548 4.1756906423784735e-5
 u_1_548 dda_2_548 -6.041613073085129e1
 u_1_548 dth_3_548 4.1756906423784735e-5
 u_1_548 dda_3_548 -6.041613073085129e1
 u_1_549 COST 1e0
 u_1_549 dth_2_549 4.1756906423784735e-5
 u_1_549 dda_2_549 -6.041613073085129e1
 u_1_549 dth_3_549 4.1756906423784735e-5
 u_1_549 dda_3_549 -6.041613073085129e1
 u_1_550 COST 1e0
 u_1_550 dth_2_550 4.1756906423784735e-5
 u_1_550 dda_2_550 -6.041613073085129e1
 u_1_550 dth_3_550 4.1756906423784735e-5
 u_1_550 dda_3_550 -6.041613073085129e1
 u_1_551 COST 1e0
 u_1_551 dth_2_551 4.1756906423784735e-5
 u_1_551 dda_2_551 -6.041613073085129e1
 u_1_551 dth_3_551 4.1756906423784735e-5
 u_1_551 dda_3_551 -6.041613073085129e1
 u_1_552 COST 1e0
 u_1_552 dth_2_552 4.1756906423784735e-5
 u_1_552 dda_2_552 -6.041613073085129e1
 u_1_552 dth_3_552 4.1756906423784735e-5
 u_1_552 dda_3_552 -6.041613073085129e1
 u_1_553 COST 1e0
 u_1_553 dth_2_553 4.1756906423784735e-5
 u_1_553 dda_2_553 -6.041613073085129e1
 u_1_553 dth_3_553 4.1756906423784735e-5
 u_1_553 dda_3_553 -6.041613073085129e1
 u_1_554 COST 1e0
 u_1_554 dth_2_554 4.1756906423784735e-5
 u_1_554 dda_2_554 -6.041613073085129e1
 u_1_554 dth_3_554 4.1756906423784735e-5
 u_1_554 dda_3_554 -6.041613073085129e1
 u_1_555 COST 1e0
 u_1_555 dth_2_555 4.1756906423784735e-5
 u_1_555 dda_2_555 -6.041613073085129e1
 u_1_555 dth_3_555 4.1756906423784735e-5
 u_1_555 dda_3_555 -6.041613073085129e1
 u_1_556 COST 1e0
 u_1_556 dth_2_556 4.1756906423784735e-5
 u_1_556 dda_2_556 -6.041613073085129e1
 u_1_556 dth_3_556 4.1756906423784735e-5
 u_1_556 dda_3_556 -6.041613073085129e1
 u_1_557 COST 1e0
 u_1_557 dth_2_557 4.1756906423784735e-5
 u_1_557 dda_2_557 -6.041613073085129e1
 u_1_557 dth_3_557 4.1756906423784735e-5
 u_1_557 dda_3_557 -6.041613073085129e1
 u_1_558 COST 1e0
 u_1_558 dth_2_558 4.1756906423784735e-5
 u_1_558 dda_2_558 -6.041613073085129e1
 u_1_558 dth_3_558 4.1756906423784735e-5
 u_1_558 dda_3_558 -6.041613073085129e1
 u_1_559 COST 1e0
 u_1_559 dth_2_559 4.1756906423784735e-5
 u_1_559 dda_2_559 -6.041613073085129e1
 u_1_559 dth_3_559 4.1756906423784735e-5
 u_1_559 dda_3_559 -6.041613073085129e1
 u_1_560 COST 1e0
 u_1_560 dth_2_560 4.1756906423784735e-5
 u_1_560 dda_2_560 -6.041613073085129e1
 u_1_560 dth_3_560 4.1756906423784735e-5
 u_1_560 dda_3_560 -6.041613073085129e1
 u_1_561 COST 1e0
 u_1_561 dth_2_561 4.1756906423784735e-5
 u_1_561 dda_2_561 -6.041613073085129e1
 u_1_561 dth_3_561 4.1756906423784735e-5
 u_1_561 dda_3_561 -6.041613073085129e1
 u_1_562 COST 1e0
 u_1_562 dth_2_562 4.1756906423784735e-5
 u_1_562 dda_2_562 -6.041613073085129e1
 u_1_562 dth_3_562 4.1756906423784735e-5
 u_1_562 dda_3_562 -6.041613073085129e1
 u_1_563 COST 1e0
 u_1_563 dth_2_563 4.1756906423784735e-5
 u_1_563 dda_2_563 -6.041613073085129e1
 u_1_563 dth_3_563 4.1756906423784735e-5
 u_1_563 dda_3_563 -6.041613073085129e1
 u_1_564 COST 1e0
 u_1_564 dth_2_564 4.1756906423784735e-5
 u_1_564 dda_2_564 -6.041613073085129e1
 u_1_564 dth_3_564 4.1756906423784735e-5
 u_1_564 dda_3_564 -6.041613073085129e1
 u_1_565 COST 1e0
 u_1_565 dth_2_565 4.1756906423784735e-5
 u_1_565 dda_2_565 -6.041613073085129e1
 u_1_565 dth_3_565 4.1756906423784735e-5
 u_1_565 dda_3_565 -6.041613073085129e1
 u_1_566 COST 1e0
 u_1_566 dth_2_566 4.1756906423784735e-5
 u_1_566 dda_2_566 -6.041613073085129e1
 u_1_566 dth_3_566 4.1756906423784735e-5
 u_1_566 dda_3_566 -6.041613073085129e1
 u_1_567 COST 1e0
 u_1_567 dth_2_567 4.1756906423784735e-5
 u_1_567 dda_2_567 -6.041613073085129e1
 u_1_567 dth_3_567 4.1756906423784735e-5
 u_1_567 dda_3_567 -6.041613073085129e1
 u_1_568 COST 1e0
 u_1_568 dth_2_568 4.1756906423784735e-5
 u_1_568 dda_2_568 -6.041613073085129e1
 u_1_568 dth_3_568 4.1756906423784735e-5
 u_1_568 dda_3_568 -6.041613073085129e1
 u_1_569 COST 1e0
 u_1_569 dth_2_569 4.1756906423784735e-5
 u_1_569 dda_2_569 -6.041613073085129e1
 u_1_569 dth_3_569 4.1756906423784735e-5
 u_1_569 dda_3_569 -6.041613073085129e1
 u_1_570 COST 1e0
 u_1_570 dth_2_570 4.1756906423784735e-5
 u_1_570 dda_2_570 -6.041613073085129e1
 u_1_570 dth_3_570 4.1756906423784735e-5
 u_1_570 dda_3_570 -6.041613073085129e1
 u_1_571 COST 1e0
 u_1_571 dth_2_571 4.1756906423784735e-5
 u_1_571 dda_2_571 -6.041613073085129e1
 u_1_571 dth_3_571 4.1756906423784735e-5
 u_1_571 dda_3_571 -6.041613073085129e1
 u_1_572 COST 1e0
 u_1_572 dth_2_572 4.1756906423784735e-5
 u_1_572 dda_2_572 -6.041613073085129e1
 u_1_572 dth_3_572 4.1756906423784735e-5
 u_1_572 dda_3_572 -6.041613073085129e1
 u_1_573 COST 1e0
 u_1_573 dth_2_573 4.1756906423784735e-5
 u_1_573 dda_2_573 -6.041613073085129e1
 u_1_573 dth_3_573 4.1756906423784735e-5
 u_1_573 dda_3_573 -6.041613073085129e1
 u_1_574 COST 1e0
 u_1_574 dth_2_574 4.1756906423784735e-5
 u_1_574 dda_2_574 -6.041613073085129e1
 u_1_574 dth_3_574 4.1756906423784735e-5
 u_1_574 dda_3_574 -6.041613073085129e1
 u_1_575 COST 1e0
 u_1_575 dth_2_575 4.1756906423784735e-5
 u_1_575 dda_2_575 -6.041613073085129e1
 u_1_575 dth_3_575 4.1756906423784735e-5
 u_1_575 dda_3_575 -6.041613073085129e1
 u_1_576 COST 1e0
 u_1_576 dth_2_576 4.1756906423784735e-5
 u_1_576 dda_2_576 -6.041613073085129e1
 u_1_576 dth_3_576 4.1756906423784735e-5
 u_1_576 dda_3_576 -6.041613073085129e1
 u_1_577 COST 1e0
 u_1_577 dth_2_577 4.1756906423784735e-5
 u_1_577 dda_2_577 -6.041613073085129e1
 u_1_577 dth_3_577 4.1756906423784735e-5
 u_1_577 dda_3_577 -6.041613073085129e1
 u_1_578 COST 1e0
 u_1_578 dth_2_578 4.1756906423784735e-5
 u_1_578 dda_2_578 -6.041613073085129e1
 u_1_578 dth_3_578 4.1756906423784735e-5
 u_1_578 dda_3_578 -6.041613073085129e1
 u_1_579 COST 1e0
 u_1_579 dth_2_579 4.1756906423784735e-5
 u_1_579 dda_2_579 -6.041613073085129e1
 u_1_579 dth_3_579 4.1756906423784735e-5
 u_1_579 dda_3_579 -6.041613073085129e1
 u_1_580 COST 1e0
 u_1_580 dth_2_580 4.1756906423784735e-5
 u_1_580 dda_2_580 -6.041613073085129e1
 u_1_580 dth_3_580 4.1756906423784735e-5
 u_1_580 dda_3_580 -6.041613073085129e1
 u_1_581 COST 1e0
 u_1_581 dth_2_581 4.1756906423784735e-5
 u_1_581 dda_2_581 -6.041613073085129e1
 u_1_581 dth_3_581 4.1756906423784735e-5
 u_1_581 dda_3_581 -6.041613073085129e1
 u_1_582 COST 1e0
 u_1_582 dth_2_582 4.1756906423784735e-5
 u_1_582 dda_2_582 -6.041613073085129e1
 u_1_582 dth_3_582 4.1756906423784735e-5
 u_1_582 dda_3_582 -6.041613073085129e1
 u_1_583 COST 1e0
 u_1_583 dth_2_583 4.1756906423784735e-5
 u_1_583 dda_2_583 -6.041613073085129e1
 u_1_583 dth_3_583 4.1756906423784735e-5
 u_1_583 dda_3_583 -6.041613073085129e1
 u_1_584 COST 1e0
 u_1_584 dth_2_584 4.1756906423784735e-5
 u_1_584 dda_2_584 -6.041613073085129e1
 u_1_584 dth_3_584 4.1756906423784735e-5
 u_1_584 dda_3_584 -6.041613073085129e1
 u_1_585 COST 1e0
 u_1_585 dth_2_585 4.1756906423784735e-5
 u_1_585 dda_2_585 -6.041613073085129e1
 u_1_585 dth_3_585 4.1756906423784735e-5
 u_1_585 dda_3_585 -6.041613073085129e1
 u_1_586 COST 1e0
 u_1_586 dth_2_586 4.1756906423784735e-5
 u_1_586 dda_2_586 -6.041613073085129e1
 u_1_586 dth_3_586 4.1756906423784735e-5
 u_1_586 dda_3_586 -6.041613073085129e1
 u_1_587 COST 1e0
 u_1_587 dth_2_587 4.1756906423784735e-5
 u_1_587 dda_2_587 -6.041613073085129e1
 u_1_587 dth_3_587 4.1756906423784735e-5
 u_1_587 dda_3_587 -6.041613073085129e1
 u_1_588 COST 1e0
 u_1_588 dth_2_588 4.1756906423784735e-5
 u_1_588 dda_2_588 -6.041613073085129e1
 u_1_588 dth_3_588 4.1756906423784735e-5
 u_1_588 dda_3_588 -6.041613073085129e1
 u_1_589 COST 1e0
 u_1_589 dth_2_589 4.1756906423784735e-5
 u_1_589 dda_2_589 -6.041613073085129e1
 u_1_589 dth_3_589 4.1756906423784735e-5
 u_1_589 dda_3_589 -6.041613073085129e1
 u_1_590 COST 1e0
 u_1_590 dth_2_590 4.1756906423784735e-5
 u_1_590 dda_2_590 -6.041613073085129e1
 u_1_590 dth_3_590 4.1756906423784735e-5
 u_1_590 dda_3_590 -6.041613073085129e1
 u_1_591 COST 1e0
 u_1_591 dth_2_591 4.1756906423784735e-5
 u_1_591 dda_2_591 -6.041613073085129e1
 u_1_591 dth_3_591 4.1756906423784735e-5
 u_1_591 dda_3_591 -6.041613073085129e1
 u_1_592 COST 1e0
 u_1_592 dth_2_592 4.1756906423784735e-5
 u_1_592 dda_2_592 -6.041613073085129e1
 u_1_592 dth_3_592 4.1756906423784735e-5
 u_1_592 dda_3_592 -6.041613073085129e1
 u_1_593 COST 1e0
 u_1_593 dth_2_593 4.1756906423784735e-5
 u_1_593 dda_2_593 -6.041613073085129e1
 u_1_593 dth_3_593 4.1756906423784735e-5
 u_1_593 dda_3_593 -6.041613073085129e1
 u_1_594 COST 1e0
 u_1_594 dth_2_594 4.1756906423784735e-5
 u_1_594 dda_2_594 -6.041613073085129e1
 u_1_594 dth_3_594 4.1756906423784735e-5
 u_1_594 dda_3_594 -6.041613073085129e1
 u_1_595 COST 1e0
 u_1_595 dth_2_595 4.1756906423784735e-5
 u_1_595 dda_2_595 -6.041613073085129e1
 u_1_595 dth_3_595 4.1756906423784735e-5
 u_1_595 dda_3_595 -6.041613073085129e1
 u_1_596 COST 1e0
 u_1_596 dth_2_596 4.1756906423784735e-5
 u_1_596 dda_2_596 -6.041613073085129e1
 u_1_596 dth_3_596 4.1756906423784735e-5
 u_1_596 dda_3_596 -6.041613073085129e1
 u_1_597 COST 1e0
 u_1_597 dth_2_597 4.1756906423784735e-5
 u_1_597 dda_2_597 -6.041613073085129e1
 u_1_597 dth_3_597 4.1756906423784735e-5
 u_1_597 dda_3_597 -6.041613073085129e1
 u_1_598 COST 1e0
 u_1_598 dth_2_598 4.1756906423784735e-5
 u_1_598 dda_2_598 -6.041613073085129e1
 u_1_598 dth_3_598 4.1756906423784735e-5
 u_1_598 dda_3_598 -6.041613073085129e1
 u_1_599 COST 1e0
 u_1_599 dth_2_599 4.1756906423784735e-5
 u_1_599 dda_2_599 -6.041613073085129e1
 u_1_599 dth_3_599 4.1756906423784735e-5
 u_1_599 dda_3_599 -6.041613073085129e1
 u_1_600 COST 1e0
 u_1_600 dth_2_600 4.1756906423784735e-5
 u_1_600 dda_2_600 -6.041613073085129e1
 u_1_600 dth_3_600 4.1756906423784735e-5
 u_1_600 dda_3_600 -6.041613073085129e1
 u_1_601 COST 1e0
 u_1_601 dth_2_601 4.1756906423784735e-5
 u_1_601 dda_2_601 -6.041613073085129e1
 u_1_601 dth_3_601 4.1756906423784735e-5
 u_1_601 dda_3_601 -6.041613073085129e1
 u_1_602 COST 1e0
 u_1_602 dth_2_602 4.1756906423784735e-5
 u_1_602 dda_2_602 -6.041613073085129e1
 u_1_602 dth_3_602 4.1756906423784735e-5
 u_1_602 dda_3_602 -6.041613073085129e1
 u_1_603 COST 1e0
 u_1_603 dth_2_603 4.1756906423784735e-5
 u_1_603 dda_2_603 -6.041613073085129e1
 u_1_603 dth_3_603 4.1756906423784735e-5
 u_1_603 dda_3_603 -6.041613073085129e1
 u_1_604 COST 1e0
 u_1_604 dth_2_604 4.1756906423784735e-5
 u_1_604 dda_2_604 -6.041613073085129e1
 u_1_604 dth_3_604 4.1756906423784735e-5
 u_1_604 dda_3_604 -6.041613073085129e1
 u_1_605 COST 1e0
 u_1_605 dth_2_605 4.1756906423784735e-5
 u_1_605 dda_2_605 -6.041613073085129e1
 u_1_605 dth_3_605 4.1756906423784735e-5
 u_1_605 dda_3_605 -6.041613073085129e1
 u_1_606 COST 1e0
 u_1_606 dth_2_606 4.1756906423784735e-5
 u_1_606 dda_2_606 -6.041613073085129e1
 u_1_606 dth_3_606 4.1756906423784735e-5
 u_1_606 dda_3_606 -6.041613073085129e1
 u_1_607 COST 1e0
 u_1_607 dth_2_607 4.1756906423784735e-5
 u_1_607 dda_2_607 -6.041613073085129e1
 u_1_607 dth_3_607 4.1756906423784735e-5
 u_1_607 dda_3_607 -6.041613073085129e1
 u_1_608 COST 1e0
 u_1_608 dth_2_608 4.1756906423784735e-5
 u_1_608 dda_2_608 -6.041613073085129e1
 u_1_608 dth_3_608 4.1756906423784735e-5
 u_1_608 dda_3_608 -6.041613073085129e1
 u_1_609 COST 1e0
 u_1_609 dth_2_609 4.1756906423784735e-5
 u_1_609 dda_2_609 -6.041613073085129e1
 u_1_609 dth_3_609 4.1756906423784735e-5
 u_1_609 dda_3_609 -6.041613073085129e1
 u_1_610 COST 1e0
 u_1_610 dth_2_610 4.1756906423784735e-5
 u_1_610 dda_2_610 -6.041613073085129e1
 u_1_610 dth_3_610 4.1756906423784735e-5
 u_1_610 dda_3_610 -6.041613073085129e1
 u_1_611 COST 1e0
 u_1_611 dth_2_611 4.1756906423784735e-5
 u_1_611 dda_2_611 -6.041613073085129e1
 u_1_611 dth_3_611 4.1756906423784735e-5
 u_1_611 dda_3_611 -6.041613073085129e1
 u_1_612 COST 1e0
 u_1_612 dth_2_612 4.1756906423784735e-5
 u_1_612 dda_2_612 -6.041613073085129e1
 u_1_612 dth_3_612 4.1756906423784735e-5
 u_1_612 dda_3_612 -6.041613073085129e1
 u_1_613 COST 1e0
 u_1_613 dth_2_613 4.1756906423784735e-5
 u_1_613 dda_2_613 -6.041613073085129e1
 u_1_613 dth_3_613 4.1756906423784735e-5
 u_1_613 dda_3_613 -6.041613073085129e1
 u_1_614 COST 1e0
 u_1_614 dth_2_614 4.1756906423784735e-5
 u_1_614 dda_2_614 -6.041613073085129e1
 u_1_614 dth_3_614 4.1756906423784735e-5
 u_1_614 dda_3_614 -6.041613073085129e1
 u_1_615 COST 1e0
 u_1_615 dth_2_615 4.1756906423784735e-5
 u_1_615 dda_2_615 -6.041613073085129e1
 u_1_615 dth_3_615 4.1756906423784735e-5
 u_1_615 dda_3_615 -6.041613073085129e1
 u_1_616 COST 1e0
 u_1_616 dth_2_616 4.1756906423784735e-5
 u_1_616 dda_2_616 -6.041613073085129e1
 u_1_616 dth_3_616 4.1756906423784735e-5
 u_1_616 dda_3_616 -6.041613073085129e1
 u_1_617 COST 1e0
 u_1_617 dth_2_617 4.1756906423784735e-5
 u_1_617 dda_2_617 -6.041613073085129e1
 u_1_617 dth_3_617 4.1756906423784735e-5
 u_1_617 dda_3_617 -6.041613073085129e1
 u_1_618 COST 1e0
 u_1_618 dth_2_618 4.1756906423784735e-5
 u_1_618 dda_2_618 -6.041613073085129e1
 u_1_618 dth_3_618 4.1756906423784735e-5
 u_1_618 dda_3_618 -6.041613073085129e1
 u_1_619 COST 1e0
 u_1_619 dth_2_619 4.1756906423784735e-5
 u_1_619 dda_2_619 -6.041613073085129e1
 u_1_619 dth_3_619 4.1756906423784735e-5
 u_1_619 dda_3_619 -6.041613073085129e1
 u_1_620 COST 1e0
 u_1_620 dth_2_620 4.1756906423784735e-5
 u_1_620 dda_2_620 -6.041613073085129e1
 u_1_620 dth_3_620 4.1756906423784735e-5
 u_1_620 dda_3_620 -6.041613073085129e1
 u_1_621 COST 1e0
 u_1_621 dth_2_621 4.1756906423784735e-5
 u_1_621 dda_2_621 -6.041613073085129e1
 u_1_621 dth_3_621 4.1756906423784735e-5
 u_1_621 dda_3_621 -6.041613073085129e1
 u_1_622 COST 1e0
 u_1_622 dth_2_622 4.1756906423784735e-5
 u_1_622 dda_2_622 -6.041613073085129e1
 u_1_622 dth_3_622 4.1756906423784735e-5
 u_1_622 dda_3_622 -6.041613073085129e1
 u_1_623 COST 1e0
 u_1_623 dth_2_623 4.1756906423784735e-5
 u_1_623 dda_2_623 -6.041613073085129e1
 u_1_623 dth_3_623 4.1756906423784735e-5
 u_1_623 dda_3_623 -6.041613073085129e1
 u_1_624 COST 1e0
 u_1_624 dth_2_624 4.1756906423784735e-5
 u_1_624 dda_2_624 -6.041613073085129e1
 u_1_624 dth_3_624 4.1756906423784735e-5
 u_1_624 dda_3_624 -6.041613073085129e1
 u_1_625 COST 1e0
 u_1_625 dth_2_625 4.1756906423784735e-5
 u_1_625 dda_2_625 -6.041613073085129e1
 u_1_625 dth_3_625 4.1756906423784735e-5
 u_1_625 dda_3_625 -6.041613073085129e1
 u_1_626 COST 1e0
 u_1_626 dth_2_626 4.1756906423784735e-5
 u_1_626 dda_2_626 -6.041613073085129e1
 u_1_626 dth_3_626 4.1756906423784735e-5
 u_1_626 dda_3_626 -6.041613073085129e1
 u_1_627 COST 1e0
 u_1_627 dth_2_627 4.1756906423784735e-5
 u_1_627 dda_2_627 -6.041613073085129e1
 u_1_627 dth_3_627 4.1756906423784735e-5
 u_1_627 dda_3_627 -6.041613073085129e1
 u_1_628 COST 1e0
 u_1_628 dth_2_628 4.1756906423784735e-5
 u_1_628 dda_2_628 -6.041613073085129e1
 u_1_628 dth_3_628 4.1756906423784735e-5
 u_1_628 dda_3_628 -6.041613073085129e1
 u_1_629 COST 1e0
 u_1_629 dth_2_629 4.1756906423784735e-5
 u_1_629 dda_2_629 -6.041613073085129e1
 u_1_629 dth_3_629 4.1756906423784735e-5
 u_1_629 dda_3_629 -6.041613073085129e1
 u_1_630 COST 1e0
 u_1_630 dth_2_630 4.1756906423784735e-5
 u_1_630 dda_2_630 -6.041613073085129e1
 u_1_630 dth_3_630 4.1756906423784735e-5
 u_1_630 dda_3_630 -6.041613073085129e1
 u_1_631 COST 1e0
 u_1_631 dth_2_631 4.1756906423784735e-5
 u_1_631 dda_2_631 -6.041613073085129e1
 u_1_631 dth_3_631 4.1756906423784735e-5
 u_1_631 dda_3_631 -6.041613073085129e1
 u_1_632 COST 1e0
 u_1_632 dth_2_632 4.1756906423784735e-5
 u_1_632 dda_2_632 -6.041613073085129e1
 u_1_632 dth_3_632 4.1756906423784735e-5
 u_1_632 dda_3_632 -6.041613073085129e1
 u_1_633 COST 1e0
 u_1_633 dth_2_633 4.1756906423784735e-5
 u_1_633 dda_2_633 -6.041613073085129e1
 u_1_633 dth_3_633 4.1756906423784735e-5
 u_1_633 dda_3_633 -6.041613073085129e1
 u_1_634 COST 1e0
 u_1_634 dth_2_634 4.1756906423784735e-5
 u_1_634 dda_2_634 -6.041613073085129e1
 u_1_634 dth_3_634 4.1756906423784735e-5
 u_1_634 dda_3_634 -6.041613073085129e1
 u_1_635 COST 1e0
 u_1_635 dth_2_635 4.1756906423784735e-5
 u_1_635 dda_2_635 -6.041613073085129e1
 u_1_635 dth_3_635 4.1756906423784735e-5
 u_1_635 dda_3_635 -6.041613073085129e1
 u_1_636 COST 1e0
 u_1_636 dth_2_636 4.1756906423784735e-5
 u_1_636 dda_2_636 -6.041613073085129e1
 u_1_636 dth_3_636 4.1756906423784735e-5
 u_1_636 dda_3_636 -6.041613073085129e1
 u_1_637 COST 1e0
 u_1_637 dth_2_637 4.1756906423784735e-5
 u_1_637 dda_2_637 -6.041613073085129e1
 u_1_637 dth_3_637 4.1756906423784735e-5
 u_1_637 dda_3_637 -6.041613073085129e1
 u_1_638 COST 1e0
 u_1_638 dth_2_638 4.1756906423784735e-5
 u_1_638 dda_2_638 -6.041613073085129e1
 u_1_638 dth_3_638 4.1756906423784735e-5
 u_1_638 dda_3_638 -6.041613073085129e1
 u_1_639 COST 1e0
 u_1_639 dth_2_639 4.1756906423784735e-5
 u_1_639 dda_2_639 -6.041613073085129e1
 u_1_639 dth_3_639 4.1756906423784735e-5
 u_1_639 dda_3_639 -6.041613073085129e1
 u_1_640 COST 1e0
 u_1_640 dth_2_640 4.1756906423784735e-5
 u_1_640 dda_2_640 -6.041613073085129e1
 u_1_640 dth_3_640 4.1756906423784735e-5
 u_1_640 dda_3_640 -6.041613073085129e1
 u_1_641 COST 1e0
 u_1_641 dth_2_641 4.1756906423784735e-5
 u_1_641 dda_2_641 -6.041613073085129e1
 u_1_641 dth_3_641 4.1756906423784735e-5
 u_1_641 dda_3_641 -6.041613073085129e1
 u_1_642 COST 1e0
 u_1_642 dth_2_642 4.1756906423784735e-5
 u_1_642 dda_2_642 -6.041613073085129e1
 u_1_642 dth_3_642 4.1756906423784735e-5
 u_1_642 dda_3_642 -6.041613073085129e1
 u_1_643 COST 1e0
 u_1_643 dth_2_643 4.1756906423784735e-5
 u_1_643 dda_2_643 -6.041613073085129e1
 u_1_643 dth_3_643 4.1756906423784735e-5
 u_1_643 dda_3_643 -6.041613073085129e1
 u_1_644 COST 1e0
 u_1_644 dth_2_644 4.1756906423784735e-5
 u_1_644 dda_2_644 -6.041613073085129e1
 u_1_644 dth_3_644 4.1756906423784735e-5
 u_1_644 dda_3_644 -6.041613073085129e1
 u_1_645 COST 1e0
 u_1_645 dth_2_645 4.1756906423784735e-5
 u_1_645 dda_2_645 -6.041613073085129e1
 u_1_645 dth_3_645 4.1756906423784735e-5
 u_1_645 dda_3_645 -6.041613073085129e1
 u_1_646 COST 1e0
 u_1_646 dth_2_646 4.1756906423784735e-5
 u_1_646 dda_2_646 -6.041613073085129e1
 u_1_646 dth_3_646 4.1756906423784735e-5
 u_1_646 dda_3_646 -6.041613073085129e1
 u_1_647 COST 1e0
 u_1_647 dth_2_647 4.1756906423784735e-5
 u_1_647 dda_2_647 -6.041613073085129e1
 u_1_647 dth_3_647 4.1756906423784735e-5
 u_1_647 dda_3_647 -6.041613073085129e1
 u_1_648 COST 1e0
 u_1_648 dth_2_648 4.1756906423784735e-5
 u_1_648 dda_2_648 -6.041613073085129e1
 u_1_648 dth_3_648 4.1756906423784735e-5
 u_1_648 dda_3_648 -6.041613073085129e1
 u_1_649 COST 1e0
 u_1_649 dth_2_649 4.1756906423784735e-5
 u_1_649 dda_2_649 -6.041613073085129e1
 u_1_649 dth_3_649 4.1756906423784735e-5
 u_1_649 dda_3_649 -6.041613073085129e1
 u_1_650 COST 1e0
 u_1_650 dth_2_650 4.1756906423784735e-5
 u_1_650 dda_2_650 -6.041613073085129e1
 u_1_650 dth_3_650 4.1756906423784735e-5
 u_1_650 dda_3_650 -6.041613073085129e1
 u_1_651 COST 1e0
 u_1_651 dth_2_651 4.1756906423784735e-5
 u_1_651 dda_2_651 -6.041613073085129e1
 u_1_651 dth_3_651 4.1756906423784735e-5
 u_1_651 dda_3_651 -6.041613073085129e1
 u_1_652 COST 1e0
 u_1_652 dth_2_652 4.1756906423784735e-5
 u_1_652 dda_2_652 -6.041613073085129e1
 u_1_652 dth_3_652 4.1756906423784735e-5
 u_1_652 dda_3_652 -6.041613073085129e1
 u_1_653 COST 1e0
 u_1_653 dth_2_653 4.1756906423784735e-5
 u_1_653 dda_2_653 -6.041613073085129e1
 u_1_653 dth_3_653 4.1756906423784735e-5
 u_1_653 dda_3_653 -6.041613073085129e1
 u_1_654 COST 1e0
 u_1_654 dth_2_654 4.1756906423784735e-5
 u_1_654 dda_2_654 -6.041613073085129e1
 u_1_654 dth_3_654 4.1756906423784735e-5
 u_1_654 dda_3_654 -6.041613073085129e1
 u_1_655 COST 1e0
 u_1_655 dth_2_655 4.1756906423784735e-5
 u_1_655 dda_2_655 -6.041613073085129e1
 u_1_655 dth_3_655 4.1756906423784735e-5
 u_1_655 dda_3_655 -6.041613073085129e1
 u_1_656 COST 1e0
 u_1_656 dth_2_656 4.1756906423784735e-5
 u_1_656 dda_2_656 -6.041613073085129e1
 u_1_656 dth_3_656 4.1756906423784735e-5
 u_1_656 dda_3_656 -6.041613073085129e1
 u_1_657 COST 1e0
 u_1_657 dth_2_657 4.1756906423784735e-5
 u_1_657 dda_2_657 -6.041613073085129e1
 u_1_657 dth_3_657 4.1756906423784735e-5
 u_1_657 dda_3_657 -6.041613073085129e1
 u_1_658 COST 1e0
 u_1_658 dth_2_658 4.1756906423784735e-5
 u_1_658 dda_2_658 -6.041613073085129e1
 u_1_658 dth_3_658 4.1756906423784735e-5
 u_1_658 dda_3_658 -6.041613073085129e1
 u_1_659 COST 1e0
 u_1_659 dth_2_659 4.1756906423784735e-5
 u_1_659 dda_2_659 -6.041613073085129e1
 u_1_659 dth_3_659 4.1756906423784735e-5
 u_1_659 dda_3_659 -6.041613073085129e1
 u_1_660 COST 1e0
 u_1_660 dth_2_660 4.1756906423784735e-5
 u_1_660 dda_2_660 -6.041613073085129e1
 u_1_660 dth_3_660 4.1756906423784735e-5
 u_1_660 dda_3_660 -6.041613073085129e1
 u_1_661 COST 1e0
 u_1_661 dth_2_661 4.1756906423784735e-5
 u_1_661 dda_2_661 -6.041613073085129e1
 u_1_661 dth_3_661 4.1756906423784735e-5
 u_1_661 dda_3_661 -6.041613073085129e1
 u_1_662 COST 1e0
 u_1_662 dth_2_662 4.1756906423784735e-5
 u_1_662 dda_2_662 -6.041613073085129e1
 u_1_662 dth_3_662 4.1756906423784735e-5
 u_1_662 dda_3_662 -6.041613073085129e1
 u_1_663 COST 1e0
 u_1_663 dth_2_663 4.1756906423784735e-5
 u_1_663 dda_2_663 -6.041613073085129e1
 u_1_663 dth_3_663 4.1756906423784735e-5
 u_1_663 dda_3_663 -6.041613073085129e1
 u_1_664 COST 1e0
 u_1_664 dth_2_664 4.1756906423784735e-5
 u_1_664 dda_2_664 -6.041613073085129e1
 u_1_664 dth_3_664 4.1756906423784735e-5
 u_1_664 dda_3_664 -6.041613073085129e1
 u_1_665 COST 1e0
 u_1_665 dth_2_665 4.1756906423784735e-5
 u_1_665 dda_2_665 -6.041613073085129e1
 u_1_665 dth_3_665 4.1756906423784735e-5
 u_1_665 dda_3_665 -6.041613073085129e1
 u_1_666 COST 1e0
 u_1_666 dth_2_666 4.1756906423784735e-5
 u_1_666 dda_2_666 -6.041613073085129e1
 u_1_666 dth_3_666 4.1756906423784735e-5
 u_1_666 dda_3_666 -6.041613073085129e1
 u_1_667 COST 1e0
 u_1_667 dth_2_667 4.1756906423784735e-5
 u_1_667 dda_2_667 -6.041613073085129e1
 u_1_667 dth_3_667 4.1756906423784735e-5
 u_1_667 dda_3_667 -6.041613073085129e1
 u_1_668 COST 1e0
 u_1_668 dth_2_668 4.1756906423784735e-5
 u_1_668 dda_2_668 -6.041613073085129e1
 u_1_668 dth_3_668 4.1756906423784735e-5
 u_1_668 dda_3_668 -6.041613073085129e1
 u_1_669 COST 1e0
 u_1_669 dth_2_669 4.1756906423784735e-5
 u_1_669 dda_2_669 -6.041613073085129e1
 u_1_669 dth_3_669 4.1756906423784735e-5
 u_1_669 dda_3_669 -6.041613073085129e1
 u_1_670 COST 1e0
 u_1_670 dth_2_670 4.1756906423784735e-5
 u_1_670 dda_2_670 -6.041613073085129e1
 u_1_670 dth_3_670 4.1756906423784735e-5
 u_1_670 dda_3_670 -6.041613073085129e1
 u_1_671 COST 1e0
 u_1_671 dth_2_671 4.1756906423784735e-5
 u_1_671 dda_2_671 -6.041613073085129e1
 u_1_671 dth_3_671 4.1756906423784735e-5
 u_1_671 dda_3_671 -6.041613073085129e1
 u_1_672 COST 1e0
 u_1_672 dth_2_672 4.1756906423784735e-5
 u_1_672 dda_2_672 -6.041613073085129e1
 u_1_672 dth_3_672 4.1756906423784735e-5
 u_1_672 dda_3_672 -6.041613073085129e1
 u_1_673 COST 1e0
 u_1_673 dth_2_673 4.1756906423784735e-5
 u_1_673 dda_2_673 -6.041613073085129e1
 u_1_673 dth_3_673 4.1756906423784735e-5
 u_1_673 dda_3_673 -6.041613073085129e1
 u_1_674 COST 1e0
 u_1_674 dth_2_674 4.1756906423784735e-5
 u_1_674 dda_2_674 -6.041613073085129e1
 u_1_674 dth_3_674 4.1756906423784735e-5
 u_1_674 dda_3_674 -6.041613073085129e1
 u_1_675 COST 1e0
 u_1_675 dth_2_675 4.1756906423784735e-5
 u_1_675 dda_2_675 -6.041613073085129e1
 u_1_675 dth_3_675 4.1756906423784735e-5
 u_1_675 dda_3_675 -6.041613073085129e1
 u_1_676 COST 1e0
 u_1_676 dth_2_676 4.1756906423784735e-5
 u_1_676 dda_2_676 -6.041613073085129e1
 u_1_676 dth_3_676 4.1756906423784735e-5
 u_1_676 dda_3_676 -6.041613073085129e1
 u_1_677 COST 1e0
 u_1_677 dth_2_677 4.1756906423784735e-5
 u_1_677 dda_2_677 -6.041613073085129e1
 u_1_677 dth_3_677 4.1756906423784735e-5
 u_1_677 dda_3_677 -6.041613073085129e1
 u_1_678 COST 1e0
 u_1_678 dth_2_678 4.1756906423784735e-5
 u_1_678 dda_2_678 -6.041613073085129e1
 u_1_678 dth_3_678 4.1756906423784735e-5
 u_1_678 dda_3_678 -6.041613073085129e1
 u_1_679 COST 1e0
 u_1_679 dth_2_679 4.1756906423784735e-5
 u_1_679 dda_2_679 -6.041613073085129e1
 u_1_679 dth_3_679 4.1756906423784735e-5
 u_1_679 dda_3_679 -6.041613073085129e1
 u_1_680 COST 1e0
 u_1_680 dth_2_680 4.1756906423784735e-5
 u_1_680 dda_2_680 -6.041613073085129e1
 u_1_680 dth_3_680 4.1756906423784735e-5
 u_1_680 dda_3_680 -6.041613073085129e1
 u_1_681 COST 1e0
 u_1_681 dth_2_681 4.1756906423784735e-5
 u_1_681 dda_2_681 -6.041613073085129e1
 u_1_681 dth_3_681 4.1756906423784735e-5
 u_1_681 dda_3_681 -6.041613073085129e1
 u_1_682 COST 1e0
 u_1_682 dth_2_682 4.1756906423784735e-5
 u_1_682 dda_2_682 -6.041613073085129e1
 u_1_682 dth_3_682 4.1756906423784735e-5
 u_1_682 dda_3_682 -6.041613073085129e1
 u_1_683 COST 1e0
 u_1_683 dth_2_683 4.1756906423784735e-5
 u_1_683 dda_2_683 -6.041613073085129e1
 u_1_683 dth_3_683 4.1756906423784735e-5
 u_1_683 dda_3_683 -6.041613073085129e1
 u_1_684 COST 1e0
 u_1_684 dth_2_684 4.1756906423784735e-5
 u_1_684 dda_2_684 -6.041613073085129e1
 u_1_684 dth_3_684 4.1756906423784735e-5
 u_1_684 dda_3_684 -6.041613073085129e1
 u_1_685 COST 1e0
 u_1_685 dth_2_685 4.1756906423784735e-5
 u_1_685 dda_2_685 -6.041613073085129e1
 u_1_685 dth_3_685 4.1756906423784735e-5
 u_1_685 dda_3_685 -6.041613073085129e1
 u_1_686 COST 1e0
 u_1_686 dth_2_686 4.1756906423784735e-5
 u_1_686 dda_2_686 -6.041613073085129e1
 u_1_686 dth_3_686 4.1756906423784735e-5
 u_1_686 dda_3_686 -6.041613073085129e1
 u_1_687 COST 1e0
 u_1_687 dth_2_687 4.1756906423784735e-5
 u_1_687 dda_2_687 -6.041613073085129e1
 u_1_687 dth_3_687 4.1756906423784735e-5
 u_1_687 dda_3_687 -6.041613073085129e1
 u_1_688 COST 1e0
 u_1_688 dth_2_688 4.1756906423784735e-5
 u_1_688 dda_2_688 -6.041613073085129e1
 u_1_688 dth_3_688 4.1756906423784735e-5
 u_1_688 dda_3_688 -6.041613073085129e1
 u_1_689 COST 1e0
 u_1_689 dth_2_689 4.1756906423784735e-5
 u_1_689 dda_2_689 -6.041613073085129e1
 u_1_689 dth_3_689 4.1756906423784735e-5
 u_1_689 dda_3_689 -6.041613073085129e1
 u_1_690 COST 1e0
 u_1_690 dth_2_690 4.1756906423784735e-5
 u_1_690 dda_2_690 -6.041613073085129e1
 u_1_690 dth_3_690 4.1756906423784735e-5
 u_1_690 dda_3_690 -6.041613073085129e1
 u_1_691 COST 1e0
 u_1_691 dth_2_691 4.1756906423784735e-5
 u_1_691 dda_2_691 -6.041613073085129e1
 u_1_691 dth_3_691 4.1756906423784735e-5
 u_1_691 dda_3_691 -6.041613073085129e1
 u_1_692 COST 1e0
 u_1_692 dth_2_692 4.1756906423784735e-5
 u_1_692 dda_2_692 -6.041613073085129e1
 u_1_692 dth_3_692 4.1756906423784735e-5
 u_1_692 dda_3_692 -6.041613073085129e1
 u_1_693 COST 1e0
 u_1_693 dth_2_693 4.1756906423784735e-5
 u_1_693 dda_2_693 -6.041613073085129e1
 u_1_693 dth_3_693 4.1756906423784735e-5
 u_1_693 dda_3_693 -6.041613073085129e1
 u_1_694 COST 1e0
 u_1_694 dth_2_694 4.1756906423784735e-5
 u_1_694 dda_2_694 -6.041613073085129e1
 u_1_694 dth_3_694 4.1756906423784735e-5
 u_1_694 dda_3_694 -6.041613073085129e1
 u_1_695 COST 1e0
 u_1_695 dth_2_695 4.1756906423784735e-5
 u_1_695 dda_2_695 -6.041613073085129e1
 u_1_695 dth_3_695 4.1756906423784735e-5
 u_1_695 dda_3_695 -6.041613073085129e1
 u_1_696 COST 1e0
 u_1_696 dth_2_696 4.1756906423784735e-5
 u_1_696 dda_2_696 -6.041613073085129e1
 u_1_696 dth_3_696 4.1756906423784735e-5
 u_1_696 dda_3_696 -6.041613073085129e1
 u_1_697 COST 1e0
 u_1_697 dth_2_697 4.1756906423784735e-5
 u_1_697 dda_2_697 -6.041613073085129e1
 u_1_697 dth_3_697 4.1756906423784735e-5
 u_1_697 dda_3_697 -6.041613073085129e1
 u_1_698 COST 1e0
 u_1_698 dth_2_698 4.1756906423784735e-5
 u_1_698 dda_2_698 -6.041613073085129e1
 u_1_698 dth_3_698 4.1756906423784735e-5
 u_1_698 dda_3_698 -6.041613073085129e1
 u_1_699 COST 1e0
 u_1_699 dth_2_699 4.1756906423784735e-5
 u_1_699 dda_2_699 -6.041613073085129e1
 u_1_699 dth_3_699 4.1756906423784735e-5
 u_1_699 dda_3_699 -6.041613073085129e1
 u_2_1 COST 1e0
 u_2_1 dth_2_1 -4.1756906423784735e-5
 u_2_1 dda_2_1 6.041613073085129e1
 u_2_2 COST 1e0
 u_2_2 dth_2_2 -4.1756906423784735e-5
 u_2_2 dda_2_2 6.041613073085129e1
 u_2_3 COST 1e0
 u_2_3 dth_2_3 -4.1756906423784735e-5
 u_2_3 dda_2_3 6.041613073085129e1
 u_2_4 COST 1e0
 u_2_4 dth_2_4 -4.1756906423784735e-5
 u_2_4 dda_2_4 6.041613073085129e1
 u_2_5 COST 1e0
 u_2_5 dth_2_5 -4.1756906423784735e-5
 u_2_5 dda_2_5 6.041613073085129e1
 u_2_6 COST 1e0
 u_2_6 dth_2_6 -4.1756906423784735e-5
 u_2_6 dda_2_6 6.041613073085129e1
 u_2_7 COST 1e0
 u_2_7 dth_2_7 -4.1756906423784735e-5
 u_2_7 dda_2_7 6.041613073085129e1
 u_2_8 COST 1e0
 u_2_8 dth_2_8 -4.1756906423784735e-5
 u_2_8 dda_2_8 6.041613073085129e1
 u_2_9 COST 1e0
 u_2_9 dth_2_9 -4.1756906423784735e-5
 u_2_9 dda_2_9 6.041613073085129e1
 u_2_10 COST 1e0
 u_2_10 dth_2_10 -4.1756906423784735e-5
 u_2_10 dda_2_10 6.041613073085129e1
 u_2_11 COST 1e0
 u_2_11 dth_2_11 -4.1756906423784735e-5
 u_2_11 dda_2_11 6.041613073085129e1
 u_2_12 COST 1e0
 u_2_12 dth_2_12 -4.1756906423784735e-5
 u_2_12 dda_2_12 6.041613073085129e1
 u_2_13 COST 1e0
 u_2_13 dth_2_13 -4.1756906423784735e-5
 u_2_13 dda_2_13 6.041613073085129e1
 u_2_14 COST 1e0
 u_2_14 dth_2_14 -4.1756906423784735e-5
 u_2_14 dda_2_14 6.041613073085129e1
 u_2_15 COST 1e0
 u_2_15 dth_2_15 -4.1756906423784735e-5
 u_2_15 dda_2_15 6.041613073085129e1
 u_2_16 COST 1e0
 u_2_16 dth_2_16 -4.1756906423784735e-5
 u_2_16 dda_2_16 6.041613073085129e1
 u_2_17 COST 1e0
 u_2_17 dth_2_17 -4.1756906423784735e-5
 u_2_17 dda_2_17 6.041613073085129e1
 u_2_18 COST 1e0
 u_2_18 dth_2_18 -4.1756906423784735e-5
 u_2_18 dda_2_18 6.041613073085129e1
 u_2_19 COST 1e0
 u_2_19 dth_2_19 -4.1756906423784735e-5
 u_2_19 dda_2_19 6.041613073085129e1
 u_2_20 COST 1e0
 u_2_20 dth_2_20 -4.1756906423784735e-5
 u_2_20 dda_2_20 6.041613073085129e1
 u_2_21 COST 1e0
 u_2_21 dth_2_21 -4.1756906423784735e-5
 u_2_21 dda_2_21 6.041613073085129e1
 u_2_22 COST 1e0
 u_2_22 dth_2_22 -4.1756906423784735e-5
 u_2_22 dda_2_22 6.041613073085129e1
 u_2_23 COST 1e0
 u_2_23 dth_2_23 -4.1756906423784735e-5
 u_2_23 dda_2_23 6.041613073085129e1
 u_2_24 COST 1e0
 u_2_24 dth_2_24 -4.1756906423784735e-5
 u_2_24 dda_2_24 6.041613073085129e1
 u_2_25 COST 1e0
 u_2_25 dth_2_25 -4.1756906423784735e-5
 u_2_25 dda_2_25 6.041613073085129e1
 u_2_26 COST 1e0
 u_2_26 dth_2_26 -4.1756906423784735e-5
 u_2_26 dda_2_26 6.041613073085129e1
 u_2_27 COST 1e0
 u_2_27 dth_2_27 -4.1756906423784735e-5
 u_2_27 dda_2_27 6.041613073085129e1
 u_2_28 COST 1e0
 u_2_28 dth_2_28 -4.1756906423784735e-5
 u_2_28 dda_2_28 6.041613073085129e1
 u_2_29 COST 1e0
 u_2_29 dth_2_29 -4.1756906423784735e-5
 u_2_29 dda_2_29 6.041613073085129e1
 u_2_30 COST 1e0
 u_2_30 dth_2_30 -4.1756906423784735e-5
 u_2_30 dda_2_30 6.041613073085129e1
 u_2_31 COST 1e0
 u_2_31 dth_2_31 -4.1756906423784735e-5
 u_2_31 dda_2_31 6.041613073085129e1
 u_2_32 COST 1e0
 u_2_32 dth_2_32 -4.1756906423784735e-5
 u_2_32 dda_2_32 6.041613073085129e1
 u_2_33 COST 1e0
 u_2_33 dth_2_33 -4.1756906423784735e-5
 u_2_33 dda_2_33 6.041613073085129e1
 u_2_34 COST 1e0
 u_2_34 dth_2_34 -4.1756906423784735e-5
 u_2_34 dda_2_34 6.041613073085129e1
 u_2_35 COST 1e0
 u_2_35 dth_2_35 -4.1756906423784735e-5
 u_2_35 dda_2_35 6.041613073085129e1
 u_2_36 COST 1e0
 u_2_36 dth_2_36 -4.1756906423784735e-5
 u_2_36 dda_2_36 6.041613073085129e1
 u_2_37 COST 1e0
 u_2_37 dth_2_37 -4.1756906423784735e-5
 u_2_37 dda_2_37 6.041613073085129e1
 u_2_38 COST 1e0
 u_2_38 dth_2_38 -4.1756906423784735e-5
 u_2_38 dda_2_38 6.041613073085129e1
 u_2_39 COST 1e0
 u_2_39 dth_2_39 -4.1756906423784735e-5
 u_2_39 dda_2_39 6.041613073085129e1
 u_2_40 COST 1e0
 u_2_40 dth_2_40 -4.1756906423784735e-5
 u_2_40 dda_2_40 6.041613073085129e1
 u_2_41 COST 1e0
 u_2_41 dth_2_41 -4.1756906423784735e-5
 u_2_41 dda_2_41 6.041613073085129e1
 u_2_42 COST 1e0
 u_2_42 dth_2_42 -4.1756906423784735e-5
 u_2_42 dda_2_42 6.041613073085129e1
 u_2_43 COST 1e0
 u_2_43 dth_2_43 -4.1756906423784735e-5
 u_2_43 dda_2_43 6.041613073085129e1
 u_2_44 COST 1e0
 u_2_44 dth_2_44 -4.1756906423784735e-5
 u_2_44 dda_2_44 6.041613073085129e1
 u_2_45 COST 1e0
 u_2_45 dth_2_45 -4.1756906423784735e-5
 u_2_45 dda_2_45 6.041613073085129e1
 u_2_46 COST 1e0
 u_2_46 dth_2_46 -4.1756906423784735e-5
 u_2_46 dda_2_46 6.041613073085129e1
 u_2_47 COST 1e0
 u_2_47 dth_2_47 -4.1756906423784735e-5
 u_2_47 dda_2_47 6.041613073085129e1
 u_2_48 COST 1e0
 u_2_48 dth_2_48 -4.1756906423784735e-5
 u_2_48 dda_2_48 6.041613073085129e1
 u_2_49 COST 1e0
 u_2_49 dth_2_49 -4.1756906423784735e-5
 u_2_49 dda_2_49 6.041613073085129e1
 u_2_50 COST 1e0
 u_2_50 dth_2_50 -4.1756906423784735e-5
 u_2_50 dda_2_50 6.041613073085129e1
 u_2_51 COST 1e0
 u_2_51 dth_2_51 -4.1756906423784735e-5
 u_2_51 dda_2_51 6.041613073085129e1
 u_2_52 COST 1e0
 u_2_52 dth_2_52 -4.1756906423784735e-5
 u_2_52 dda_2_52 6.041613073085129e1
 u_2_53 COST 1e0
 u_2_53 dth_2_53 -4.1756906423784735e-5
 u_2_53 dda_2_53 6.041613073085129e1
 u_2_54 COST 1e0
 u_2_54 dth_2_54 -4.1756906423784735e-5
 u_2_54 dda_2_54 6.041613073085129e1
 u_2_55 COST 1e0
 u_2_55 dth_2_55 -4.1756906423784735e-5
 u_2_55 dda_2_55 6.041613073085129e1
 u_2_56 COST 1e0
 u_2_56 dth_2_56 -4.1756906423784735e-5
 u_2_56 dda_2_56 6.041613073085129e1
 u_2_57 COST 1e0
 u_2_57 dth_2_57 -4.1756906423784735e-5
 u_2_57 dda_2_57 6.041613073085129e1
 u_2_58 COST 1e0
 u_2_58 dth_2_58 -4.1756906423784735e-5
 u_2_58 dda_2_58 6.041613073085129e1
 u_2_59 COST 1e0
 u_2_59 dth_2_59 -4.1756906423784735e-5
 u_2_59 dda_2_59 6.041613073085129e1
 u_2_60 COST 1e0
 u_2_60 dth_2_60 -4.1756906423784735e-5
 u_2_60 dda_2_60 6.041613073085129e1
 u_2_61 COST 1e0
 u_2_61 dth_2_61 -4.1756906423784735e-5
 u_2_61 dda_2_61 6.041613073085129e1
 u_2_62 COST 1e0
 u_2_62 dth_2_62 -4.1756906423784735e-5
 u_2_62 dda_2_62 6.041613073085129e1
 u_2_63 COST 1e0
 u_2_63 dth_2_63 -4.1756906423784735e-5
 u_2_63 dda_2_63 6.041613073085129e1
 u_2_64 COST 1e0
 u_2_64 dth_2_64 -4.1756906423784735e-5
 u_2_64 dda_2_64 6.041613073085129e1
 u_2_65 COST 1e0
 u_2_65 dth_2_65 -4.1756906423784735e-5
 u_2_65 dda_2_65 6.041613073085129e1
 u_2_66 COST 1e0
 u_2_66 dth_2_66 -4.1756906423784735e-5
 u_2_66 dda_2_66 6.041613073085129e1
 u_2_67 COST 1e0
 u_2_67 dth_2_67 -4.1756906423784735e-5
 u_2_67 dda_2_67 6.041613073085129e1
 u_2_68 COST 1e0
 u_2_68 dth_2_68 -4.1756906423784735e-5
 u_2_68 dda_2_68 6.041613073085129e1
 u_2_69 COST 1e0
 u_2_69 dth_2_69 -4.1756906423784735e-5
 u_2_69 dda_2_69 6.041613073085129e1
 u_2_70 COST 1e0
 u_2_70 dth_2_70 -4.1756906423784735e-5
 u_2_70 dda_2_70 6.041613073085129e1
 u_2_71 COST 1e0
 u_2_71 dth_2_71 -4.1756906423784735e-5
 u_2_71 dda_2_71 6.041613073085129e1
 u_2_72 COST 1e0
 u_2_72 dth_2_72 -4.1756906423784735e-5
 u_2_72 dda_2_72 6.041613073085129e1
 u_2_73 COST 1e0
 u_2_73 dth_2_73 -4.1756906423784735e-5
 u_2_73 dda_2_73 6.041613073085129e1
 u_2_74 COST 1e0
 u_2_74 dth_2_74 -4.1756906423784735e-5
 u_2_74 dda_2_74 6.041613073085129e1
 u_2_75 COST 1e0
 u_2_75 dth_2_75 -4.1756906423784735e-5
 u_2_75 dda_2_75 6.041613073085129e1
 u_2_76 COST 1e0
 u_2_76 dth_2_76 -4.1756906423784735e-5
 u_2_76 dda_2_76 6.041613073085129e1
 u_2_77 COST 1e0
 u_2_77 dth_2_77 -4.1756906423784735e-5
 u_2_77 dda_2_77 6.041613073085129e1
 u_2_78 COST 1e0
 u_2_78 dth_2_78 -4.1756906423784735e-5
 u_2_78 dda_2_78 6.041613073085129e1
 u_2_79 COST 1e0
 u_2_79 dth_2_79 -4.1756906423784735e-5
 u_2_79 dda_2_79 6.041613073085129e1
 u_2_80 COST 1e0
 u_2_80 dth_2_80 -4.1756906423784735e-5
 u_2_80 dda_2_80 6.041613073085129e1
 u_2_81 COST 1e0
 u_2_81 dth_2_81 -4.1756906423784735e-5
 u_2_81 dda_2_81 6.041613073085129e1
 u_2_82 COST 1e0
 u_2_82 dth_2_82 -4.1756906423784735e-5
 u_2_82 dda_2_82 6.041613073085129e1
 u_2_83 COST 1e0
 u_2_83 dth_2_83 -4.1756906423784735e-5
 u_2_83 dda_2_83 6.041613073085129e1
 u_2_84 COST 1e0
 u_2_84 dth_2_84 -4.1756906423784735e-5
 u_2_84 dda_2_84 6.041613073085129e1
 u_2_85 COST 1e0
 u_2_85 dth_2_85 -4.1756906423784735e-5
 u_2_85 dda_2_85 6.041613073085129e1
 u_2_86 COST 1e0
 u_2_86 dth_2_86 -4.1756906423784735e-5
 u_2_86 dda_2_86 6.041613073085129e1
 u_2_87 COST 1e0
 u_2_87 dth_2_87 -4.1756906423784735e-5
 u_2_87 dda_2_87 6.041613073085129e1
 u_2_88 COST 1e0
 u_2_88 dth_2_88 -4.1756906423784735e-5
 u_2_88 dda_2_88 6.041613073085129e1
 u_2_89 COST 1e0
 u_2_89 dth_2_89 -4.1756906423784735e-5
 u_2_89 dda_2_89 6.041613073085129e1
 u_2_90 COST 1e0
 u_2_90 dth_2_90 -4.1756906423784735e-5
 u_2_90 dda_2_90 6.041613073085129e1
 u_2_91 COST 1e0
 u_2_91 dth_2_91 -4.1756906423784735e-5
 u_2_91 dda_2_91 6.041613073085129e1
 u_2_92 COST 1e0
 u_2_92 dth_2_92 -4.1756906423784735e-5
 u_2_92 dda_2_92 6.041613073085129e1
 u_2_93 COST 1e0
 u_2_93 dth_2_93 -4.1756906423784735e-5
 u_2_93 dda_2_93 6.041613073085129e1
 u_2_94 COST 1e0
 u_2_94 dth_2_94 -4.1756906423784735e-5
 u_2_94 dda_2_94 6.041613073085129e1
 u_2_95 COST 1e0
 u_2_95 dth_2_95 -4.1756906423784735e-5
 u_2_95 dda_2_95 6.041613073085129e1
 u_2_96 COST 1e0
 u_2_96 dth_2_96 -4.1756906423784735e-5
 u_2_96 dda_2_96 6.041613073085129e1
 u_2_97 COST 1e0
 u_2_97 dth_2_97 -4.1756906423784735e-5
 u_2_97 dda_2_97 6.041613073085129e1
 u_2_98 COST 1e0
 u_2_98 dth_2_98 -4.1756906423784735e-5
 u_2_98 dda_2_98 6.041613073085129e1
 u_2_99 COST 1e0
 u_2_99 dth_2_99 -4.1756906423784735e-5
 u_2_99 dda_2_99 6.041613073085129e1
 u_2_100 COST 1e0
 u_2_100 dth_2_100 -4.1756906423784735e-5
 u_2_100 dda_2_100 6.041613073085129e1
 u_2_101 COST 1e0
 u_2_101 dth_2_101 -4.1756906423784735e-5
 u_2_101 dda_2_101 6.041613073085129e1
 u_2_102 COST 1e0
 u_2_102 dth_2_102 -4.1756906423784735e-5
 u_2_102 dda_2_102 6.041613073085129e1
 u_2_103 COST 1e0
 u_2_103 dth_2_103 -4.1756906423784735e-5
 u_2_103 dda_2_103 6.041613073085129e1
 u_2_104 COST 1e0
 u_2_104 dth_2_104 -4.1756906423784735e-5
 u_2_104 dda_2_104 6.041613073085129e1
 u_2_105 COST 1e0
 u_2_105 dth_2_105 -4.1756906423784735e-5
 u_2_105 dda_2_105 6.041613073085129e1
 u_2_106 COST 1e0
 u_2_106 dth_2_106 -4.1756906423784735e-5
 u_2_106 dda_2_106 6.041613073085129e1
 u_2_107 COST 1e0
 u_2_107 dth_2_107 -4.1756906423784735e-5
 u_2_107 dda_2_107 6.041613073085129e1
 u_2_108 COST 1e0
 u_2_108 dth_2_108 -4.1756906423784735e-5
 u_2_108 dda_2_108 6.041613073085129e1
 u_2_109 COST 1e0
 u_2_109 dth_2_109 -4.1756906423784735e-5
 u_2_109 dda_2_109 6.041613073085129e1
 u_2_110 COST 1e0
 u_2_110 dth_2_110 -4.1756906423784735e-5
 u_2_110 dda_2_110 6.041613073085129e1
 u_2_111 COST 1e0
 u_2_111 dth_2_111 -4.1756906423784735e-5
 u_2_111 dda_2_111 6.041613073085129e1
 u_2_112 COST 1e0
 u_2_112 dth_2_112 -4.1756906423784735e-5
 u_2_112 dda_2_112 6.041613073085129e1
 u_2_113 COST 1e0
 u_2_113 dth_2_113 -4.1756906423784735e-5
 u_2_113 dda_2_113 6.041613073085129e1
 u_2_114 COST 1e0
 u_2_114 dth_2_114 -4.1756906423784735e-5
 u_2_114 dda_2_114 6.041613073085129e1
 u_2_115 COST 1e0
 u_2_115 dth_2_115 -4.1756906423784735e-5
 u_2_115 dda_2_115 6.041613073085129e1
 u_2_116 COST 1e0
 u_2_116 dth_2_116 -4.1756906423784735e-5
 u_2_116 dda_2_116 6.041613073085129e1
 u_2_117 COST 1e0
 u_2_117 dth_2_117 -4.1756906423784735e-5
 u_2_117 dda_2_117 6.041613073085129e1
 u_2_118 COST 1e0
 u_2_118 dth_2_118 -4.1756906423784735e-5
 u_2_118 dda_2_118 6.041613073085129e1
 u_2_119 COST 1e0
 u_2_119 dth_2_119 -4.1756906423784735e-5
 u_2_119 dda_2_119 6.041613073085129e1
 u_2_120 COST 1e0
 u_2_120 dth_2_120 -4.1756906423784735e-5
 u_2_120 dda_2_120 6.041613073085129e1
 u_2_121 COST 1e0
 u_2_121 dth_2_121 -4.1756906423784735e-5
 u_2_121 dda_2_121 6.041613073085129e1
 u_2_122 COST 1e0
 u_2_122 dth_2_122 -4.1756906423784735e-5
 u_2_122 dda_2_122 6.041613073085129e1
 u_2_123 COST 1e0
 u_2_123 dth_2_123 -4.1756906423784735e-5
 u_2_123 dda_2_123 6.041613073085129e1
 u_2_124 COST 1e0
 u_2_124 dth_2_124 -4.1756906423784735e-5
 u_2_124 dda_2_124 6.041613073085129e1
 u_2_125 COST 1e0
 u_2_125 dth_2_125 -4.1756906423784735e-5
 u_2_125 dda_2_125 6.041613073085129e1
 u_2_126 COST 1e0
 u_2_126 dth_2_126 -4.1756906423784735e-5
 u_2_126 dda_2_126 6.041613073085129e1
 u_2_127 COST 1e0
 u_2_127 dth_2_127 -4.1756906423784735e-5
 u_2_127 dda_2_127 6.041613073085129e1
 u_2_128 COST 1e0
 u_2_128 dth_2_128 -4.1756906423784735e-5
 u_2_128 dda_2_128 6.041613073085129e1
 u_2_129 COST 1e0
 u_2_129 dth_2_129 -4.1756906423784735e-5
 u_2_129 dda_2_129 6.041613073085129e1
 u_2_130 COST 1e0
 u_2_130 dth_2_130 -4.1756906423784735e-5
 u_2_130 dda_2_130 6.041613073085129e1
 u_2_131 COST 1e0
 u_2_131 dth_2_131 -4.1756906423784735e-5
 u_2_131 dda_2_131 6.041613073085129e1
 u_2_132 COST 1e0
 u_2_132 dth_2_132 -4.1756906423784735e-5
 u_2_132 dda_2_132 6.041613073085129e1
 u_2_133 COST 1e0
 u_2_133 dth_2_133 -4.1756906423784735e-5
 u_2_133 dda_2_133 6.041613073085129e1
 u_2_134 COST 1e0
 u_2_134 dth_2_134 -4.1756906423784735e-5
 u_2_134 dda_2_134 6.041613073085129e1
 u_2_135 COST 1e0
 u_2_135 dth_2_135 -4.1756906423784735e-5
 u_2_135 dda_2_135 6.041613073085129e1
 u_2_136 COST 1e0
 u_2_136 dth_2_136 -4.1756906423784735e-5
 u_2_136 dda_2_136 6.041613073085129e1
 u_2_137 COST 1e0
 u_2_137 dth_2_137 -4.1756906423784735e-5
 u_2_137 dda_2_137 6.041613073085129e1
 u_2_138 COST 1e0
 u_2_138 dth_2_138 -4.1756906423784735e-5
 u_2_138 dda_2_138 6.041613073085129e1
 u_2_139 COST 1e0
 u_2_139 dth_2_139 -4.1756906423784735e-5
 u_2_139 dda_2_139 6.041613073085129e1
 u_2_140 COST 1e0
 u_2_140 dth_2_140 -4.1756906423784735e-5
 u_2_140 dda_2_140 6.041613073085129e1
 u_2_141 COST 1e0
 u_2_141 dth_2_141 -4.1756906423784735e-5
 u_2_141 dda_2_141 6.041613073085129e1
 u_2_142 COST 1e0
 u_2_142 dth_2_142 -4.1756906423784735e-5
 u_2_142 dda_2_142 6.041613073085129e1
 u_2_143 COST 1e0
 u_2_143 dth_2_143 -4.1756906423784735e-5
 u_2_143 dda_2_143 6.041613073085129e1
 u_2_144 COST 1e0
 u_2_144 dth_2_144 -4.1756906423784735e-5
 u_2_144 dda_2_144 6.041613073085129e1
 u_2_145 COST 1e0
 u_2_145 dth_2_145 -4.1756906423784735e-5
 u_2_145 dda_2_145 6.041613073085129e1
 u_2_146 COST 1e0
 u_2_146 dth_2_146 -4.1756906423784735e-5
 u_2_146 dda_2_146 6.041613073085129e1
 u_2_147 COST 1e0
 u_2_147 dth_2_147 -4.1756906423784735e-5
 u_2_147 dda_2_147 6.041613073085129e1
 u_2_148 COST 1e0
 u_2_148 dth_2_148 -4.1756906423784735e-5
 u_2_148 dda_2_148 6.041613073085129e1
 u_2_149 COST 1e0
 u_2_149 dth_2_149 -4.1756906423784735e-5
 u_2_149 dda_2_149 6.041613073085129e1
 u_2_150 COST 1e0
 u_2_150 dth_2_150 -4.1756906423784735e-5
 u_2_150 dda_2_150 6.041613073085129e1
 u_2_151 COST 1e0
 u_2_151 dth_2_151 -4.1756906423784735e-5
 u_2_151 dda_2_151 6.041613073085129e1
 u_2_152 COST 1e0
 u_2_152 dth_2_152 -4.1756906423784735e-5
 u_2_152 dda_2_152 6.041613073085129e1
 u_2_153 COST 1e0
 u_2_153 dth_2_153 -4.1756906423784735e-5
 u_2_153 dda_2_153 6.041613073085129e1
 u_2_154 COST 1e0
 u_2_154 dth_2_154 -4.1756906423784735e-5
 u_2_154 dda_2_154 6.041613073085129e1
 u_2_155 COST 1e0
 u_2_155 dth_2_155 -4.1756906423784735e-5
 u_2_155 dda_2_155 6.041613073085129e1
 u_2_156 COST 1e0
 u_2_156 dth_2_156 -4.1756906423784735e-5
 u_2_156 dda_2_156 6.041613073085129e1
 u_2_157 COST 1e0
 u_2_157 dth_2_157 -4.1756906423784735e-5
 u_2_157 dda_2_157 6.041613073085129e1
 u_2_158 COST 1e0
 u_2_158 dth_2_158 -4.1756906423784735e-5
 u_2_158 dda_2_158 6.041613073085129e1
 u_2_159 COST 1e0
 u_2_159 dth_2_159 -4.1756906423784735e-5
 u_2_159 dda_2_159 6.041613073085129e1
 u_2_160 COST 1e0
 u_2_160 dth_2_160 -4.1756906423784735e-5
 u_2_160 dda_2_160 6.041613073085129e1
 u_2_161 COST 1e0
 u_2_161 dth_2_161 -4.1756906423784735e-5
 u_2_161 dda_2_161 6.041613073085129e1
 u_2_162 COST 1e0
 u_2_162 dth_2_162 -4.1756906423784735e-5
 u_2_162 dda_2_162 6.041613073085129e1
 u_2_163 COST 1e0
 u_2_163 dth_2_163 -4.1756906423784735e-5
 u_2_163 dda_2_163 6.041613073085129e1
 u_2_164 COST 1e0
 u_2_164 dth_2_164 -4.1756906423784735e-5
 u_2_164 dda_2_164 6.041613073085129e1
 u_2_165 COST 1e0
 u_2_165 dth_2_165 -4.1756906423784735e-5
 u_2_165 dda_2_165 6.041613073085129e1
 u_2_166 COST 1e0
 u_2_166 dth_2_166 -4.1756906423784735e-5
 u_2_166 dda_2_166 6.041613073085129e1
 u_2_167 COST 1e0
 u_2_167 dth_2_167 -4.1756906423784735e-5
 u_2_167 dda_2_167 6.041613073085129e1
 u_2_168 COST 1e0
 u_2_168 dth_2_168 -4.1756906423784735e-5
 u_2_168 dda_2_168 6.041613073085129e1
 u_2_169 COST 1e0
 u_2_169 dth_2_169 -4.1756906423784735e-5
 u_2_169 dda_2_169 6.041613073085129e1
 u_2_170 COST 1e0
 u_2_170 dth_2_170 -4.1756906423784735e-5
 u_2_170 dda_2_170 6.041613073085129e1
 u_2_171 COST 1e0
 u_2_171 dth_2_171 -4.1756906423784735e-5
 u_2_171 dda_2_171 6.041613073085129e1
 u_2_172 COST 1e0
 u_2_172 dth_2_172 -4.1756906423784735e-5
 u_2_172 dda_2_172 6.041613073085129e1
 u_2_173 COST 1e0
 u_2_173 dth_2_173 -4.1756906423784735e-5
 u_2_173 dda_2_173 6.041613073085129e1
 u_2_174 COST 1e0
 u_2_174 dth_2_174 -4.1756906423784735e-5
 u_2_174 dda_2_174 6.041613073085129e1
 u_2_175 COST 1e0
 u_2_175 dth_2_175 -4.1756906423784735e-5
 u_2_175 dda_2_175 6.041613073085129e1
 u_2_176 COST 1e0
 u_2_176 dth_2_176 -4.1756906423784735e-5
 u_2_176 dda_2_176 6.041613073085129e1
 u_2_177 COST 1e0
 u_2_177 dth_2_177 -4.1756906423784735e-5
 u_2_177 dda_2_177 6.041613073085129e1
 u_2_178 COST 1e0
 u_2_178 dth_2_178 -4.1756906423784735e-5
 u_2_178 dda_2_178 6.041613073085129e1
 u_2_179 COST 1e0
 u_2_179 dth_2_179 -4.1756906423784735e-5
 u_2_179 dda_2_179 6.041613073085129e1
 u_2_180 COST 1e0
 u_2_180 dth_2_180 -4.1756906423784735e-5
 u_2_180 dda_2_180 6.041613073085129e1
 u_2_181 COST 1e0
 u_2_181 dth_2_181 -4.1756906423784735e-5
 u_2_181 dda_2_181 6.041613073085129e1
 u_2_182 COST 1e0
 u_2_182 dth_2_182 -4.1756906423784735e-5
 u_2_182 dda_2_182 6.041613073085129e1
 u_2_183 COST 1e0
 u_2_183 dth_2_183 -4.1756906423784735e-5
 u_2_183 dda_2_183 6.041613073085129e1
 u_2_184 COST 1e0
 u_2_184 dth_2_184 -4.1756906423784735e-5
 u_2_184 dda_2_184 6.041613073085129e1
 u_2_185 COST 1e0
 u_2_185 dth_2_185 -4.1756906423784735e-5
 u_2_185 dda_2_185 6.041613073085129e1
 u_2_186 COST 1e0
 u_2_186 dth_2_186 -4.1756906423784735e-5
 u_2_186 dda_2_186 6.041613073085129e1
 u_2_187 COST 1e0
 u_2_187 dth_2_187 -4.1756906423784735e-5
 u_2_187 dda_2_187 6.041613073085129e1
 u_2_188 COST 1e0
 u_2_188 dth_2_188 -4.1756906423784735e-5
 u_2_188 dda_2_188 6.041613073085129e1
 u_2_189 COST 1e0
 u_2_189 dth_2_189 -4.1756906423784735e-5
 u_2_189 dda_2_189 6.041613073085129e1
 u_2_190 COST 1e0
 u_2_190 dth_2_190 -4.1756906423784735e-5
 u_2_190 dda_2_190 6.041613073085129e1
 u_2_191 COST 1e0
 u_2_191 dth_2_191 -4.1756906423784735e-5
 u_2_191 dda_2_191 6.041613073085129e1
 u_2_192 COST 1e0
 u_2_192 dth_2_192 -4.1756906423784735e-5
 u_2_192 dda_2_192 6.041613073085129e1
 u_2_193 COST 1e0
 u_2_193 dth_2_193 -4.1756906423784735e-5
 u_2_193 dda_2_193 6.041613073085129e1
 u_2_194 COST 1e0
 u_2_194 dth_2_194 -4.1756906423784735e-5
 u_2_194 dda_2_194 6.041613073085129e1
 u_2_195 COST 1e0
 u_2_195 dth_2_195 -4.1756906423784735e-5
 u_2_195 dda_2_195 6.041613073085129e1
 u_2_196 COST 1e0
 u_2_196 dth_2_196 -4.1756906423784735e-5
 u_2_196 dda_2_196 6.041613073085129e1
 u_2_197 COST 1e0
 u_2_197 dth_2_197 -4.1756906423784735e-5
 u_2_197 dda_2_197 6.041613073085129e1
 u_2_198 COST 1e0
 u_2_198 dth_2_198 -4.1756906423784735e-5
 u_2_198 dda_2_198 6.041613073085129e1
 u_2_199 COST 1e0
 u_2_199 dth_2_199 -4.1756906423784735e-5
 u_2_199 dda_2_199 6.041613073085129e1
 u_2_200 COST 1e0
 u_2_200 dth_2_200 -4.1756906423784735e-5
 u_2_200 dda_2_200 6.041613073085129e1
 u_2_201 COST 1e0
 u_2_201 dth_2_201 -4.1756906423784735e-5
 u_2_201 dda_2_201 6.041613073085129e1
 u_2_202 COST 1e0
 u_2_202 dth_2_202 -4.1756906423784735e-5
 u_2_202 dda_2_202 6.041613073085129e1
 u_2_203 COST 1e0
 u_2_203 dth_2_203 -4.1756906423784735e-5
 u_2_203 dda_2_203 6.041613073085129e1
 u_2_204 COST 1e0
 u_2_204 dth_2_204 -4.1756906423784735e-5
 u_2_204 dda_2_204 6.041613073085129e1
 u_2_205 COST 1e0
 u_2_205 dth_2_205 -4.1756906423784735e-5
 u_2_205 dda_2_205 6.041613073085129e1
 u_2_206 COST 1e0
 u_2_206 dth_2_206 -4.1756906423784735e-5
 u_2_206 dda_2_206 6.041613073085129e1
 u_2_207 COST 1e0
 u_2_207 dth_2_207 -4.1756906423784735e-5
 u_2_207 dda_2_207 6.041613073085129e1
 u_2_208 COST 1e0
 u_2_208 dth_2_208 -4.1756906423784735e-5
 u_2_208 dda_2_208 6.041613073085129e1
 u_2_209 COST 1e0
 u_2_209 dth_2_209 -4.1756906423784735e-5
 u_2_209 dda_2_209 6.041613073085129e1
 u_2_210 COST 1e0
 u_2_210 dth_2_210 -4.1756906423784735e-5
 u_2_210 dda_2_210 6.041613073085129e1
 u_2_211 COST 1e0
 u_2_211 dth_2_211 -4.1756906423784735e-5
 u_2_211 dda_2_211 6.041613073085129e1
 u_2_212 COST 1e0
 u_2_212 dth_2_212 -4.1756906423784735e-5
 u_2_212 dda_2_212 6.041613073085129e1
 u_2_213 COST 1e0
 u_2_213 dth_2_213 -4.1756906423784735e-5
 u_2_213 dda_2_213 6.041613073085129e1
 u_2_214 COST 1e0
 u_2_214 dth_2_214 -4.1756906423784735e-5
 u_2_214 dda_2_214 6.041613073085129e1
 u_2_215 COST 1e0
 u_2_215 dth_2_215 -4.1756906423784735e-5
 u_2_215 dda_2_215 6.041613073085129e1
 u_2_216 COST 1e0
 u_2_216 dth_2_216 -4.1756906423784735e-5
 u_2_216 dda_2_216 6.041613073085129e1
 u_2_217 COST 1e0
 u_2_217 dth_2_217 -4.1756906423784735e-5
 u_2_217 dda_2_217 6.041613073085129e1
 u_2_218 COST 1e0
 u_2_218 dth_2_218 -4.1756906423784735e-5
 u_2_218 dda_2_218 6.041613073085129e1
 u_2_219 COST 1e0
 u_2_219 dth_2_219 -4.1756906423784735e-5
 u_2_219 dda_2_219 6.041613073085129e1
 u_2_220 COST 1e0
 u_2_220 dth_2_220 -4.1756906423784735e-5
 u_2_220 dda_2_220 6.041613073085129e1
 u_2_221 COST 1e0
 u_2_221 dth_2_221 -4.1756906423784735e-5
 u_2_221 dda_2_221 6.041613073085129e1
 u_2_222 COST 1e0
 u_2_222 dth_2_222 -4.1756906423784735e-5
 u_2_222 dda_2_222 6.041613073085129e1
 u_2_223 COST 1e0
 u_2_223 dth_2_223 -4.1756906423784735e-5
 u_2_223 dda_2_223 6.041613073085129e1
 u_2_224 COST 1e0
 u_2_224 dth_2_224 -4.1756906423784735e-5
 u_2_224 dda_2_224 6.041613073085129e1
 u_2_225 COST 1e0
 u_2_225 dth_2_225 -4.1756906423784735e-5
 u_2_225 dda_2_225 6.041613073085129e1
 u_2_226 COST 1e0
 u_2_226 dth_2_226 -4.1756906423784735e-5
 u_2_226 dda_2_226 6.041613073085129e1
 u_2_227 COST 1e0
 u_2_227 dth_2_227 -4.1756906423784735e-5
 u_2_227 dda_2_227 6.041613073085129e1
 u_2_228 COST 1e0
 u_2_228 dth_2_228 -4.1756906423784735e-5
 u_2_228 dda_2_228 6.041613073085129e1
 u_2_229 COST 1e0
 u_2_229 dth_2_229 -4.1756906423784735e-5
 u_2_229 dda_2_229 6.041613073085129e1
 u_2_230 COST 1e0
 u_2_230 dth_2_230 -4.1756906423784735e-5
 u_2_230 dda_2_230 6.041613073085129e1
 u_2_231 COST 1e0
 u_2_231 dth_2_231 -4.1756906423784735e-5
 u_2_231 dda_2_231 6.041613073085129e1
 u_2_232 COST 1e0
 u_2_232 dth_2_232 -4.1756906423784735e-5
 u_2_232 dda_2_232 6.041613073085129e1
 u_2_233 COST 1e0
 u_2_233 dth_2_233 -4.1756906423784735e-5
 u_2_233 dda_2_233 6.041613073085129e1
 u_2_234 COST 1e0
 u_2_234 dth_2_234 -4.1756906423784735e-5
 u_2_234 dda_2_234 6.041613073085129e1
 u_2_235 COST 1e0
 u_2_235 dth_2_235 -4.1756906423784735e-5
 u_2_235 dda_2_235 6.041613073085129e1
 u_2_236 COST 1e0
 u_2_236 dth_2_236 -4.1756906423784735e-5
 u_2_236 dda_2_236 6.041613073085129e1
 u_2_237 COST 1e0
 u_2_237 dth_2_237 -4.1756906423784735e-5
 u_2_237 dda_2_237 6.041613073085129e1
 u_2_238 COST 1e0
 u_2_238 dth_2_238 -4.1756906423784735e-5
 u_2_238 dda_2_238 6.041613073085129e1
 u_2_239 COST 1e0
 u_2_239 dth_2_239 -4.1756906423784735e-5
 u_2_239 dda_2_239 6.041613073085129e1
 u_2_240 COST 1e0
 u_2_240 dth_2_240 -4.1756906423784735e-5
 u_2_240 dda_2_240 6.041613073085129e1
 u_2_241 COST 1e0
 u_2_241 dth_2_241 -4.1756906423784735e-5
 u_2_241 dda_2_241 6.041613073085129e1
 u_2_242 COST 1e0
 u_2_242 dth_2_242 -4.1756906423784735e-5
 u_2_242 dda_2_242 6.041613073085129e1
 u_2_243 COST 1e0
 u_2_243 dth_2_243 -4.1756906423784735e-5
 u_2_243 dda_2_243 6.041613073085129e1
 u_2_244 COST 1e0
 u_2_244 dth_2_244 -4.1756906423784735e-5
 u_2_244 dda_2_244 6.041613073085129e1
 u_2_245 COST 1e0
 u_2_245 dth_2_245 -4.1756906423784735e-5
 u_2_245 dda_2_245 6.041613073085129e1
 u_2_246 COST 1e0
 u_2_246 dth_2_246 -4.1756906423784735e-5
 u_2_246 dda_2_246 6.041613073085129e1
 u_2_247 COST 1e0
 u_2_247 dth_2_247 -4.1756906423784735e-5
 u_2_247 dda_2_247 6.041613073085129e1
 u_2_248 COST 1e0
 u_2_248 dth_2_248 -4.1756906423784735e-5
 u_2_248 dda_2_248 6.041613073085129e1
 u_2_249 COST 1e0
 u_2_249 dth_2_249 -4.1756906423784735e-5
 u_2_249 dda_2_249 6.041613073085129e1
 u_2_250 COST 1e0
 u_2_250 dth_2_250 -4.1756906423784735e-5
 u_2_250 dda_2_250 6.041613073085129e1
 u_2_251 COST 1e0
 u_2_251 dth_2_251 -4.1756906423784735e-5
 u_2_251 dda_2_251 6.041613073085129e1
 u_2_252 COST 1e0
 u_2_252 dth_2_252 -4.1756906423784735e-5
 u_2_252 dda_2_252 6.041613073085129e1
 u_2_253 COST 1e0
 u_2_253 dth_2_253 -4.1756906423784735e-5
 u_2_253 dda_2_253 6.041613073085129e1
 u_2_254 COST 1e0
 u_2_254 dth_2_254 -4.1756906423784735e-5
 u_2_254 dda_2_254 6.041613073085129e1
 u_2_255 COST 1e0
 u_2_255 dth_2_255 -4.1756906423784735e-5
 u_2_255 dda_2_255 6.041613073085129e1
 u_2_256 COST 1e0
 u_2_256 dth_2_256 -4.1756906423784735e-5
 u_2_256 dda_2_256 6.041613073085129e1
 u_2_257 COST 1e0
 u_2_257 dth_2_257 -4.1756906423784735e-5
 u_2_257 dda_2_257 6.041613073085129e1
 u_2_258 COST 1e0
 u_2_258 dth_2_258 -4.1756906423784735e-5
 u_2_258 dda_2_258 6.041613073085129e1
 u_2_259 COST 1e0
 u_2_259 dth_2_259 -4.1756906423784735e-5
 u_2_259 dda_2_259 6.041613073085129e1
 u_2_260 COST 1e0
 u_2_260 dth_2_260 -4.1756906423784735e-5
 u_2_260 dda_2_260 6.041613073085129e1
 u_2_261 COST 1e0
 u_2_261 dth_2_261 -4.1756906423784735e-5
 u_2_261 dda_2_261 6.041613073085129e1
 u_2_262 COST 1e0
 u_2_262 dth_2_262 -4.1756906423784735e-5
 u_2_262 dda_2_262 6.041613073085129e1
 u_2_263 COST 1e0
 u_2_263 dth_2_263 -4.1756906423784735e-5
 u_2_263 dda_2_263 6.041613073085129e1
 u_2_264 COST 1e0
 u_2_264 dth_2_264 -4.1756906423784735e-5
 u_2_264 dda_2_264 6.041613073085129e1
 u_2_265 COST 1e0
 u_2_265 dth_2_265 -4.1756906423784735e-5
 u_2_265 dda_2_265 6.041613073085129e1
 u_2_266 COST 1e0
 u_2_266 dth_2_266 -4.1756906423784735e-5
 u_2_266 dda_2_266 6.041613073085129e1
 u_2_267 COST 1e0
 u_2_267 dth_2_267 -4.1756906423784735e-5
 u_2_267 dda_2_267 6.041613073085129e1
 u_2_268 COST 1e0
 u_2_268 dth_2_268 -4.1756906423784735e-5
 u_2_268 dda_2_268 6.041613073085129e1
 u_2_269 COST 1e0
 u_2_269 dth_2_269 -4.1756906423784735e-5
 u_2_269 dda_2_269 6.041613073085129e1
 u_2_270 COST 1e0
 u_2_270 dth_2_270 -4.1756906423784735e-5
 u_2_270 dda_2_270 6.041613073085129e1
 u_2_271 COST 1e0
 u_2_271 dth_2_271 -4.1756906423784735e-5
 u_2_271 dda_2_271 6.041613073085129e1
 u_2_272 COST 1e0
 u_2_272 dth_2_272 -4.1756906423784735e-5
 u_2_272 dda_2_272 6.041613073085129e1
 u_2_273 COST 1e0
 u_2_273 dth_2_273 -4.1756906423784735e-5
 u_2_273 dda_2_273 6.041613073085129e1
 u_2_274 COST 1e0
 u_2_274 dth_2_274 -4.1756906423784735e-5
 u_2_274 dda_2_274 6.041613073085129e1
 u_2_275 COST 1e0
 u_2_275 dth_2_275 -4.1756906423784735e-5
 u_2_275 dda_2_275 6.041613073085129e1
 u_2_276 COST 1e0
 u_2_276 dth_2_276 -4.1756906423784735e-5
 u_2_276 dda_2_276 6.041613073085129e1
 u_2_277 COST 1e0
 u_2_277 dth_2_277 -4.1756906423784735e-5
 u_2_277 dda_2_277 6.041613073085129e1
 u_2_278 COST 1e0
 u_2_278 dth_2_278 -4.1756906423784735e-5
 u_2_278 dda_2_278 6.041613073085129e1
 u_2_279 COST 1e0
 u_2_279 dth_2_279 -4.1756906423784735e-5
 u_2_279 dda_2_279 6.041613073085129e1
 u_2_280 COST 1e0
 u_2_280 dth_2_280 -4.1756906423784735e-5
 u_2_280 dda_2_280 6.041613073085129e1
 u_2_281 COST 1e0
 u_2_281 dth_2_281 -4.1756906423784735e-5
 u_2_281 dda_2_281 6.041613073085129e1
 u_2_282 COST 1e0
 u_2_282 dth_2_282 -4.1756906423784735e-5
 u_2_282 dda_2_282 6.041613073085129e1
 u_2_283 COST 1e0
 u_2_283 dth_2_283 -4.1756906423784735e-5
 u_2_283 dda_2_283 6.041613073085129e1
 u_2_284 COST 1e0
 u_2_284 dth_2_284 -4.1756906423784735e-5
 u_2_284 dda_2_284 6.041613073085129e1
 u_2_285 COST 1e0
 u_2_285 dth_2_285 -4.1756906423784735e-5
 u_2_285 dda_2_285 6.041613073085129e1
 u_2_286 COST 1e0
 u_2_286 dth_2_286 -4.1756906423784735e-5
 u_2_286 dda_2_286 6.041613073085129e1
 u_2_287 COST 1e0
 u_2_287 dth_2_287 -4.1756906423784735e-5
 u_2_287 dda_2_287 6.041613073085129e1
 u_2_288 COST 1e0
 u_2_288 dth_2_288 -4.1756906423784735e-5
 u_2_288 dda_2_288 6.041613073085129e1
 u_2_289 COST 1e0
 u_2_289 dth_2_289 -4.1756906423784735e-5
 u_2_289 dda_2_289 6.041613073085129e1
 u_2_290 COST 1e0
 u_2_290 dth_2_290 -4.1756906423784735e-5
 u_2_290 dda_2_290 6.041613073085129e1
 u_2_291 COST 1e0
 u_2_291 dth_2_291 -4.1756906423784735e-5
 u_2_291 dda_2_291 6.041613073085129e1
 u_2_292 COST 1e0
 u_2_292 dth_2_292 -4.1756906423784735e-5
 u_2_292 dda_2_292 6.041613073085129e1
 u_2_293 COST 1e0
 u_2_293 dth_2_293 -4.1756906423784735e-5
 u_2_293 dda_2_293 6.041613073085129e1
 u_2_294 COST 1e0
 u_2_294 dth_2_294 -4.1756906423784735e-5
 u_2_294 dda_2_294 6.041613073085129e1
 u_2_295 COST 1e0
 u_2_295 dth_2_295 -4.1756906423784735e-5
 u_2_295 dda_2_295 6.041613073085129e1
 u_2_296 COST 1e0
 u_2_296 dth_2_296 -4.1756906423784735e-5
 u_2_296 dda_2_296 6.041613073085129e1
 u_2_297 COST 1e0
 u_2_297 dth_2_297 -4.1756906423784735e-5
 u_2_297 dda_2_297 6.041613073085129e1
 u_2_298 COST 1e0
 u_2_298 dth_2_298 -4.1756906423784735e-5
 u_2_298 dda_2_298 6.041613073085129e1
 u_2_299 COST 1e0
 u_2_299 dth_2_299 -4.1756906423784735e-5
 u_2_299 dda_2_299 6.041613073085129e1
 u_2_300 COST 1e0
 u_2_300 dth_2_300 -4.1756906423784735e-5
 u_2_300 dda_2_300 6.041613073085129e1
 u_2_301 COST 1e0
 u_2_301 dth_2_301 -4.1756906423784735e-5
 u_2_301 dda_2_301 6.041613073085129e1
 u_2_302 COST 1e0
 u_2_302 dth_2_302 -4.1756906423784735e-5
 u_2_302 dda_2_302 6.041613073085129e1
 u_2_303 COST 1e0
 u_2_303 dth_2_303 -4.1756906423784735e-5
 u_2_303 dda_2_303 6.041613073085129e1
 u_2_304 COST 1e0
 u_2_304 dth_2_304 -4.1756906423784735e-5
 u_2_304 dda_2_304 6.041613073085129e1
 u_2_305 COST 1e0
 u_2_305 dth_2_305 -4.1756906423784735e-5
 u_2_305 dda_2_305 6.041613073085129e1
 u_2_306 COST 1e0
 u_2_306 dth_2_306 -4.1756906423784735e-5
 u_2_306 dda_2_306 6.041613073085129e1
 u_2_307 COST 1e0
 u_2_307 dth_2_307 -4.1756906423784735e-5
 u_2_307 dda_2_307 6.041613073085129e1
 u_2_308 COST 1e0
 u_2_308 dth_2_308 -4.1756906423784735e-5
 u_2_308 dda_2_308 6.041613073085129e1
 u_2_309 COST 1e0
 u_2_309 dth_2_309 -4.1756906423784735e-5
 u_2_309 dda_2_309 6.041613073085129e1
 u_2_310 COST 1e0
 u_2_310 dth_2_310 -4.1756906423784735e-5
 u_2_310 dda_2_310 6.041613073085129e1
 u_2_311 COST 1e0
 u_2_311 dth_2_311 -4.1756906423784735e-5
 u_2_311 dda_2_311 6.041613073085129e1
 u_2_312 COST 1e0
 u_2_312 dth_2_312 -4.1756906423784735e-5
 u_2_312 dda_2_312 6.041613073085129e1
 u_2_313 COST 1e0
 u_2_313 dth_2_313 -4.1756906423784735e-5
 u_2_313 dda_2_313 6.041613073085129e1
 u_2_314 COST 1e0
 u_2_314 dth_2_314 -4.1756906423784735e-5
 u_2_314 dda_2_314 6.041613073085129e1
 u_2_315 COST 1e0
 u_2_315 dth_2_315 -4.1756906423784735e-5
 u_2_315 dda_2_315 6.041613073085129e1
 u_2_316 COST 1e0
 u_2_316 dth_2_316 -4.1756906423784735e-5
 u_2_316 dda_2_316 6.041613073085129e1
 u_2_317 COST 1e0
 u_2_317 dth_2_317 -4.1756906423784735e-5
 u_2_317 dda_2_317 6.041613073085129e1
 u_2_318 COST 1e0
 u_2_318 dth_2_318 -4.1756906423784735e-5
 u_2_318 dda_2_318 6.041613073085129e1
 u_2_319 COST 1e0
 u_2_319 dth_2_319 -4.1756906423784735e-5
 u_2_319 dda_2_319 6.041613073085129e1
 u_2_320 COST 1e0
 u_2_320 dth_2_320 -4.1756906423784735e-5
 u_2_320 dda_2_320 6.041613073085129e1
 u_2_321 COST 1e0
 u_2_321 dth_2_321 -4.1756906423784735e-5
 u_2_321 dda_2_321 6.041613073085129e1
 u_2_322 COST 1e0
 u_2_322 dth_2_322 -4.1756906423784735e-5
 u_2_322 dda_2_322 6.041613073085129e1
 u_2_323 COST 1e0
 u_2_323 dth_2_323 -4.1756906423784735e-5
 u_2_323 dda_2_323 6.041613073085129e1
 u_2_324 COST 1e0
 u_2_324 dth_2_324 -4.1756906423784735e-5
 u_2_324 dda_2_324 6.041613073085129e1
 u_2_325 COST 1e0
 u_2_325 dth_2_325 -4.1756906423784735e-5
 u_2_325 dda_2_325 6.041613073085129e1
 u_2_326 COST 1e0
 u_2_326 dth_2_326 -4.1756906423784735e-5
 u_2_326 dda_2_326 6.041613073085129e1
 u_2_327 COST 1e0
 u_2_327 dth_2_327 -4.1756906423784735e-5
 u_2_327 dda_2_327 6.041613073085129e1
 u_2_328 COST 1e0
 u_2_328 dth_2_328 -4.1756906423784735e-5
 u_2_328 dda_2_328 6.041613073085129e1
 u_2_329 COST 1e0
 u_2_329 dth_2_329 -4.1756906423784735e-5
 u_2_329 dda_2_329 6.041613073085129e1
 u_2_330 COST 1e0
 u_2_330 dth_2_330 -4.1756906423784735e-5
 u_2_330 dda_2_330 6.041613073085129e1
 u_2_331 COST 1e0
 u_2_331 dth_2_331 -4.1756906423784735e-5
 u_2_331 dda_2_331 6.041613073085129e1
 u_2_332 COST 1e0
 u_2_332 dth_2_332 -4.1756906423784735e-5
 u_2_332 dda_2_332 6.041613073085129e1
 u_2_333 COST 1e0
 u_2_333 dth_2_333 -4.1756906423784735e-5
 u_2_333 dda_2_333 6.041613073085129e1
 u_2_334 COST 1e0
 u_2_334 dth_2_334 -4.1756906423784735e-5
 u_2_334 dda_2_334 6.041613073085129e1
 u_2_335 COST 1e0
 u_2_335 dth_2_335 -4.1756906423784735e-5
 u_2_335 dda_2_335 6.041613073085129e1
 u_2_336 COST 1e0
 u_2_336 dth_2_336 -4.1756906423784735e-5
 u_2_336 dda_2_336 6.041613073085129e1
 u_2_337 COST 1e0
 u_2_337 dth_2_337 -4.1756906423784735e-5
 u_2_337 dda_2_337 6.041613073085129e1
 u_2_338 COST 1e0
 u_2_338 dth_2_338 -4.1756906423784735e-5
 u_2_338 dda_2_338 6.041613073085129e1
 u_2_339 COST 1e0
 u_2_339 dth_2_339 -4.1756906423784735e-5
 u_2_339 dda_2_339 6.041613073085129e1
 u_2_340 COST 1e0
 u_2_340 dth_2_340 -4.1756906423784735e-5
 u_2_340 dda_2_340 6.041613073085129e1
 u_2_341 COST 1e0
 u_2_341 dth_2_341 -4.1756906423784735e-5
 u_2_341 dda_2_341 6.041613073085129e1
 u_2_342 COST 1e0
 u_2_342 dth_2_342 -4.1756906423784735e-5
 u_2_342 dda_2_342 6.041613073085129e1
 u_2_343 COST 1e0
 u_2_343 dth_2_343 -4.1756906423784735e-5
 u_2_343 dda_2_343 6.041613073085129e1
 u_2_344 COST 1e0
 u_2_344 dth_2_344 -4.1756906423784735e-5
 u_2_344 dda_2_344 6.041613073085129e1
 u_2_345 COST 1e0
 u_2_345 dth_2_345 -4.1756906423784735e-5
 u_2_345 dda_2_345 6.041613073085129e1
 u_2_346 COST 1e0
 u_2_346 dth_2_346 -4.1756906423784735e-5
 u_2_346 dda_2_346 6.041613073085129e1
 u_2_347 COST 1e0
 u_2_347 dth_2_347 -4.1756906423784735e-5
 u_2_347 dda_2_347 6.041613073085129e1
 u_2_348 COST 1e0
 u_2_348 dth_2_348 -4.1756906423784735e-5
 u_2_348 dda_2_348 6.041613073085129e1
 u_2_349 COST 1e0
 u_2_349 dth_2_349 -4.1756906423784735e-5
 u_2_349 dda_2_349 6.041613073085129e1
 u_2_350 COST 1e0
 u_2_350 dth_2_350 -4.1756906423784735e-5
 u_2_350 dda_2_350 6.041613073085129e1
 u_2_351 COST 1e0
 u_2_351 dth_2_351 -4.1756906423784735e-5
 u_2_351 dda_2_351 6.041613073085129e1
 u_2_352 COST 1e0
 u_2_352 dth_2_352 -4.1756906423784735e-5
 u_2_352 dda_2_352 6.041613073085129e1
 u_2_353 COST 1e0
 u_2_353 dth_2_353 -4.1756906423784735e-5
 u_2_353 dda_2_353 6.041613073085129e1
 u_2_354 COST 1e0
 u_2_354 dth_2_354 -4.1756906423784735e-5
 u_2_354 dda_2_354 6.041613073085129e1
 u_2_355 COST 1e0
 u_2_355 dth_2_355 -4.1756906423784735e-5
 u_2_355 dda_2_355 6.041613073085129e1
 u_2_356 COST 1e0
 u_2_356 dth_2_356 -4.1756906423784735e-5
 u_2_356 dda_2_356 6.041613073085129e1
 u_2_357 COST 1e0
 u_2_357 dth_2_357 -4.1756906423784735e-5
 u_2_357 dda_2_357 6.041613073085129e1
 u_2_358 COST 1e0
 u_2_358 dth_2_358 -4.1756906423784735e-5
 u_2_358 dda_2_358 6.041613073085129e1
 u_2_359 COST 1e0
 u_2_359 dth_2_359 -4.1756906423784735e-5
 u_2_359 dda_2_359 6.041613073085129e1
 u_2_360 COST 1e0
 u_2_360 dth_2_360 -4.1756906423784735e-5
 u_2_360 dda_2_360 6.041613073085129e1
 u_2_361 COST 1e0
 u_2_361 dth_2_361 -4.1756906423784735e-5
 u_2_361 dda_2_361 6.041613073085129e1
 u_2_362 COST 1e0
 u_2_362 dth_2_362 -4.1756906423784735e-5
 u_2_362 dda_2_362 6.041613073085129e1
 u_2_363 COST 1e0
 u_2_363 dth_2_363 -4.1756906423784735e-5
 u_2_363 dda_2_363 6.041613073085129e1
 u_2_364 COST 1e0
 u_2_364 dth_2_364 -4.1756906423784735e-5
 u_2_364 dda_2_364 6.041613073085129e1
 u_2_365 COST 1e0
 u_2_365 dth_2_365 -4.1756906423784735e-5
 u_2_365 dda_2_365 6.041613073085129e1
 u_2_366 COST 1e0
 u_2_366 dth_2_366 -4.1756906423784735e-5
 u_2_366 dda_2_366 6.041613073085129e1
 u_2_367 COST 1e0
 u_2_367 dth_2_367 -4.1756906423784735e-5
 u_2_367 dda_2_367 6.041613073085129e1
 u_2_368 COST 1e0
 u_2_368 dth_2_368 -4.1756906423784735e-5
 u_2_368 dda_2_368 6.041613073085129e1
 u_2_369 COST 1e0
 u_2_369 dth_2_369 -4.1756906423784735e-5
 u_2_369 dda_2_369 6.041613073085129e1
 u_2_370 COST 1e0
 u_2_370 dth_2_370 -4.1756906423784735e-5
 u_2_370 dda_2_370 6.041613073085129e1
 u_2_371 COST 1e0
 u_2_371 dth_2_371 -4.1756906423784735e-5
 u_2_371 dda_2_371 6.041613073085129e1
 u_2_372 COST 1e0
 u_2_372 dth_2_372 -4.1756906423784735e-5
 u_2_372 dda_2_372 6.041613073085129e1
 u_2_373 COST 1e0
 u_2_373 dth_2_373 -4.1756906423784735e-5
 u_2_373 dda_2_373 6.041613073085129e1
 u_2_374 COST 1e0
 u_2_374 dth_2_374 -4.1756906423784735e-5
 u_2_374 dda_2_374 6.041613073085129e1
 u_2_375 COST 1e0
 u_2_375 dth_2_375 -4.1756906423784735e-5
 u_2_375 dda_2_375 6.041613073085129e1
 u_2_376 COST 1e0
 u_2_376 dth_2_376 -4.1756906423784735e-5
 u_2_376 dda_2_376 6.041613073085129e1
 u_2_377 COST 1e0
 u_2_377 dth_2_377 -4.1756906423784735e-5
 u_2_377 dda_2_377 6.041613073085129e1
 u_2_378 COST 1e0
 u_2_378 dth_2_378 -4.1756906423784735e-5
 u_2_378 dda_2_378 6.041613073085129e1
 u_2_379 COST 1e0
 u_2_379 dth_2_379 -4.1756906423784735e-5
 u_2_379 dda_2_379 6.041613073085129e1
 u_2_380 COST 1e0
 u_2_380 dth_2_380 -4.1756906423784735e-5
 u_2_380 dda_2_380 6.041613073085129e1
 u_2_381 COST 1e0
 u_2_381 dth_2_381 -4.1756906423784735e-5
 u_2_381 dda_2_381 6.041613073085129e1
 u_2_382 COST 1e0
 u_2_382 dth_2_382 -4.1756906423784735e-5
 u_2_382 dda_2_382 6.041613073085129e1
 u_2_383 COST 1e0
 u_2_383 dth_2_383 -4.1756906423784735e-5
 u_2_383 dda_2_383 6.041613073085129e1
 u_2_384 COST 1e0
 u_2_384 dth_2_384 -4.1756906423784735e-5
 u_2_384 dda_2_384 6.041613073085129e1
 u_2_385 COST 1e0
 u_2_385 dth_2_385 -4.1756906423784735e-5
 u_2_385 dda_2_385 6.041613073085129e1
 u_2_386 COST 1e0
 u_2_386 dth_2_386 -4.1756906423784735e-5
 u_2_386 dda_2_386 6.041613073085129e1
 u_2_387 COST 1e0
 u_2_387 dth_2_387 -4.1756906423784735e-5
 u_2_387 dda_2_387 6.041613073085129e1
 u_2_388 COST 1e0
 u_2_388 dth_2_388 -4.1756906423784735e-5
 u_2_388 dda_2_388 6.041613073085129e1
 u_2_389 COST 1e0
 u_2_389 dth_2_389 -4.1756906423784735e-5
 u_2_389 dda_2_389 6.041613073085129e1
 u_2_390 COST 1e0
 u_2_390 dth_2_390 -4.1756906423784735e-5
 u_2_390 dda_2_390 6.041613073085129e1
 u_2_391 COST 1e0
 u_2_391 dth_2_391 -4.1756906423784735e-5
 u_2_391 dda_2_391 6.041613073085129e1
 u_2_392 COST 1e0
 u_2_392 dth_2_392 -4.1756906423784735e-5
 u_2_392 dda_2_392 6.041613073085129e1
 u_2_393 COST 1e0
 u_2_393 dth_2_393 -4.1756906423784735e-5
 u_2_393 dda_2_393 6.041613073085129e1
 u_2_394 COST 1e0
 u_2_394 dth_2_394 -4.1756906423784735e-5
 u_2_394 dda_2_394 6.041613073085129e1
 u_2_395 COST 1e0
 u_2_395 dth_2_395 -4.1756906423784735e-5
 u_2_395 dda_2_395 6.041613073085129e1
 u_2_396 COST 1e0
 u_2_396 dth_2_396 -4.1756906423784735e-5
 u_2_396 dda_2_396 6.041613073085129e1
 u_2_397 COST 1e0
 u_2_397 dth_2_397 -4.1756906423784735e-5
 u_2_397 dda_2_397 6.041613073085129e1
 u_2_398 COST 1e0
 u_2_398 dth_2_398 -4.1756906423784735e-5
 u_2_398 dda_2_398 6.041613073085129e1
 u_2_399 COST 1e0
 u_2_399 dth_2_399 -4.1756906423784735e-5
 u_2_399 dda_2_399 6.041613073085129e1
 u_2_400 COST 1e0
 u_2_400 dth_2_400 -4.1756906423784735e-5
 u_2_400 dda_2_400 6.041613073085129e1
 u_2_401 COST 1e0
 u_2_401 dth_2_401 -4.1756906423784735e-5
 u_2_401 dda_2_401 6.041613073085129e1
 u_2_402 COST 1e0
 u_2_402 dth_2_402 -4.1756906423784735e-5
 u_2_402 dda_2_402 6.041613073085129e1
 u_2_403 COST 1e0
 u_2_403 dth_2_403 -4.1756906423784735e-5
 u_2_403 dda_2_403 6.041613073085129e1
 u_2_404 COST 1e0
 u_2_404 dth_2_404 -4.1756906423784735e-5
 u_2_404 dda_2_404 6.041613073085129e1
 u_2_405 COST 1e0
 u_2_405 dth_2_405 -4.1756906423784735e-5
 u_2_405 dda_2_405 6.041613073085129e1
 u_2_406 COST 1e0
 u_2_406 dth_2_406 -4.1756906423784735e-5
 u_2_406 dda_2_406 6.041613073085129e1
 u_2_407 COST 1e0
 u_2_407 dth_2_407 -4.1756906423784735e-5
 u_2_407 dda_2_407 6.041613073085129e1
 u_2_408 COST 1e0
 u_2_408 dth_2_408 -4.1756906423784735e-5
 u_2_408 dda_2_408 6.041613073085129e1
 u_2_409 COST 1e0
 u_2_409 dth_2_409 -4.1756906423784735e-5
 u_2_409 dda_2_409 6.041613073085129e1
 u_2_410 COST 1e0
 u_2_410 dth_2_410 -4.1756906423784735e-5
 u_2_410 dda_2_410 6.041613073085129e1
 u_2_411 COST 1e0
 u_2_411 dth_2_411 -4.1756906423784735e-5
 u_2_411 dda_2_411 6.041613073085129e1
 u_2_412 COST 1e0
 u_2_412 dth_2_412 -4.1756906423784735e-5
 u_2_412 dda_2_412 6.041613073085129e1
 u_2_413 COST 1e0
 u_2_413 dth_2_413 -4.1756906423784735e-5
 u_2_413 dda_2_413 6.041613073085129e1
 u_2_414 COST 1e0
 u_2_414 dth_2_414 -4.1756906423784735e-5
 u_2_414 dda_2_414 6.041613073085129e1
 u_2_415 COST 1e0
 u_2_415 dth_2_415 -4.1756906423784735e-5
 u_2_415 dda_2_415 6.041613073085129e1
 u_2_416 COST 1e0
 u_2_416 dth_2_416 -4.1756906423784735e-5
 u_2_416 dda_2_416 6.041613073085129e1
 u_2_417 COST 1e0
 u_2_417 dth_2_417 -4.1756906423784735e-5
 u_2_417 dda_2_417 6.041613073085129e1
 u_2_418 COST 1e0
 u_2_418 dth_2_418 -4.1756906423784735e-5
 u_2_418 dda_2_418 6.041613073085129e1
 u_2_419 COST 1e0
 u_2_419 dth_2_419 -4.1756906423784735e-5
 u_2_419 dda_2_419 6.041613073085129e1
 u_2_420 COST 1e0
 u_2_420 dth_2_420 -4.1756906423784735e-5
 u_2_420 dda_2_420 6.041613073085129e1
 u_2_421 COST 1e0
 u_2_421 dth_2_421 -4.1756906423784735e-5
 u_2_421 dda_2_421 6.041613073085129e1
 u_2_422 COST 1e0
 u_2_422 dth_2_422 -4.1756906423784735e-5
 u_2_422 dda_2_422 6.041613073085129e1
 u_2_423 COST 1e0
 u_2_423 dth_2_423 -4.1756906423784735e-5
 u_2_423 dda_2_423 6.041613073085129e1
 u_2_424 COST 1e0
 u_2_424 dth_2_424 -4.1756906423784735e-5
 u_2_424 dda_2_424 6.041613073085129e1
 u_2_425 COST 1e0
 u_2_425 dth_2_425 -4.1756906423784735e-5
 u_2_425 dda_2_425 6.041613073085129e1
 u_2_426 COST 1e0
 u_2_426 dth_2_426 -4.1756906423784735e-5
 u_2_426 dda_2_426 6.041613073085129e1
 u_2_427 COST 1e0
 u_2_427 dth_2_427 -4.1756906423784735e-5
 u_2_427 dda_2_427 6.041613073085129e1
 u_2_428 COST 1e0
 u_2_428 dth_2_428 -4.1756906423784735e-5
 u_2_428 dda_2_428 6.041613073085129e1
 u_2_429 COST 1e0
 u_2_429 dth_2_429 -4.1756906423784735e-5
 u_2_429 dda_2_429 6.041613073085129e1
 u_2_430 COST 1e0
 u_2_430 dth_2_430 -4.1756906423784735e-5
 u_2_430 dda_2_430 6.041613073085129e1
 u_2_431 COST 1e0
 u_2_431 dth_2_431 -4.1756906423784735e-5
 u_2_431 dda_2_431 6.041613073085129e1
 u_2_432 COST 1e0
 u_2_432 dth_2_432 -4.1756906423784735e-5
 u_2_432 dda_2_432 6.041613073085129e1
 u_2_433 COST 1e0
 u_2_433 dth_2_433 -4.1756906423784735e-5
 u_2_433 dda_2_433 6.041613073085129e1
 u_2_434 COST 1e0
 u_2_434 dth_2_434 -4.1756906423784735e-5
 u_2_434 dda_2_434 6.041613073085129e1
 u_2_435 COST 1e0
 u_2_435 dth_2_435 -4.1756906423784735e-5
 u_2_435 dda_2_435 6.041613073085129e1
 u_2_436 COST 1e0
 u_2_436 dth_2_436 -4.1756906423784735e-5
 u_2_436 dda_2_436 6.041613073085129e1
 u_2_437 COST 1e0
 u_2_437 dth_2_437 -4.1756906423784735e-5
 u_2_437 dda_2_437 6.041613073085129e1
 u_2_438 COST 1e0
 u_2_438 dth_2_438 -4.1756906423784735e-5
 u_2_438 dda_2_438 6.041613073085129e1
 u_2_439 COST 1e0
 u_2_439 dth_2_439 -4.1756906423784735e-5
 u_2_439 dda_2_439 6.041613073085129e1
 u_2_440 COST 1e0
 u_2_440 dth_2_440 -4.1756906423784735e-5
 u_2_440 dda_2_440 6.041613073085129e1
 u_2_441 COST 1e0
 u_2_441 dth_2_441 -4.1756906423784735e-5
 u_2_441 dda_2_441 6.041613073085129e1
 u_2_442 COST 1e0
 u_2_442 dth_2_442 -4.1756906423784735e-5
 u_2_442 dda_2_442 6.041613073085129e1
 u_2_443 COST 1e0
 u_2_443 dth_2_443 -4.1756906423784735e-5
 u_2_443 dda_2_443 6.041613073085129e1
 u_2_444 COST 1e0
 u_2_444 dth_2_444 -4.1756906423784735e-5
 u_2_444 dda_2_444 6.041613073085129e1
 u_2_445 COST 1e0
 u_2_445 dth_2_445 -4.1756906423784735e-5
 u_2_445 dda_2_445 6.041613073085129e1
 u_2_446 COST 1e0
 u_2_446 dth_2_446 -4.1756906423784735e-5
 u_2_446 dda_2_446 6.041613073085129e1
 u_2_447 COST 1e0
 u_2_447 dth_2_447 -4.1756906423784735e-5
 u_2_447 dda_2_447 6.041613073085129e1
 u_2_448 COST 1e0
 u_2_448 dth_2_448 -4.1756906423784735e-5
 u_2_448 dda_2_448 6.041613073085129e1
 u_2_449 COST 1e0
 u_2_449 dth_2_449 -4.1756906423784735e-5
 u_2_449 dda_2_449 6.041613073085129e1
 u_2_450 COST 1e0
 u_2_450 dth_2_450 -4.1756906423784735e-5
 u_2_450 dda_2_450 6.041613073085129e1
 u_2_451 COST 1e0
 u_2_451 dth_2_451 -4.1756906423784735e-5
 u_2_451 dda_2_451 6.041613073085129e1
 u_2_452 COST 1e0
 u_2_452 dth_2_452 -4.1756906423784735e-5
 u_2_452 dda_2_452 6.041613073085129e1
 u_2_453 COST 1e0
 u_2_453 dth_2_453 -4.1756906423784735e-5
 u_2_453 dda_2_453 6.041613073085129e1
 u_2_454 COST 1e0
 u_2_454 dth_2_454 -4.1756906423784735e-5
 u_2_454 dda_2_454 6.041613073085129e1
 u_2_455 COST 1e0
 u_2_455 dth_2_455 -4.1756906423784735e-5
 u_2_455 dda_2_455 6.041613073085129e1
 u_2_456 COST 1e0
 u_2_456 dth_2_456 -4.1756906423784735e-5
 u_2_456 dda_2_456 6.041613073085129e1
 u_2_457 COST 1e0
 u_2_457 dth_2_457 -4.1756906423784735e-5
 u_2_457 dda_2_457 6.041613073085129e1
 u_2_458 COST 1e0
 u_2_458 dth_2_458 -4.1756906423784735e-5
 u_2_458 dda_2_458 6.041613073085129e1
 u_2_459 COST 1e0
 u_2_459 dth_2_459 -4.1756906423784735e-5
 u_2_459 dda_2_459 6.041613073085129e1
 u_2_460 COST 1e0
 u_2_460 dth_2_460 -4.1756906423784735e-5
 u_2_460 dda_2_460 6.041613073085129e1
 u_2_461 COST 1e0
 u_2_461 dth_2_461 -4.1756906423784735e-5
 u_2_461 dda_2_461 6.041613073085129e1
 u_2_462 COST 1e0
 u_2_462 dth_2_462 -4.1756906423784735e-5
 u_2_462 dda_2_462 6.041613073085129e1
 u_2_463 COST 1e0
 u_2_463 dth_2_463 -4.1756906423784735e-5
 u_2_463 dda_2_463 6.041613073085129e1
 u_2_464 COST 1e0
 u_2_464 dth_2_464 -4.1756906423784735e-5
 u_2_464 dda_2_464 6.041613073085129e1
 u_2_465 COST 1e0
 u_2_465 dth_2_465 -4.1756906423784735e-5
 u_2_465 dda_2_465 6.041613073085129e1
 u_2_466 COST 1e0
 u_2_466 dth_2_466 -4.1756906423784735e-5
 u_2_466 dda_2_466 6.041613073085129e1
 u_2_467 COST 1e0
 u_2_467 dth_2_467 -4.1756906423784735e-5
 u_2_467 dda_2_467 6.041613073085129e1
 u_2_468 COST 1e0
 u_2_468 dth_2_468 -4.1756906423784735e-5
 u_2_468 dda_2_468 6.041613073085129e1
 u_2_469 COST 1e0
 u_2_469 dth_2_469 -4.1756906423784735e-5
 u_2_469 dda_2_469 6.041613073085129e1
 u_2_470 COST 1e0
 u_2_470 dth_2_470 -4.1756906423784735e-5
 u_2_470 dda_2_470 6.041613073085129e1
 u_2_471 COST 1e0
 u_2_471 dth_2_471 -4.1756906423784735e-5
 u_2_471 dda_2_471 6.041613073085129e1
 u_2_472 COST 1e0
 u_2_472 dth_2_472 -4.1756906423784735e-5
 u_2_472 dda_2_472 6.041613073085129e1
 u_2_473 COST 1e0
 u_2_473 dth_2_473 -4.1756906423784735e-5
 u_2_473 dda_2_473 6.041613073085129e1
 u_2_474 COST 1e0
 u_2_474 dth_2_474 -4.1756906423784735e-5
 u_2_474 dda_2_474 6.041613073085129e1
 u_2_475 COST 1e0
 u_2_475 dth_2_475 -4.1756906423784735e-5
 u_2_475 dda_2_475 6.041613073085129e1
 u_2_476 COST 1e0
 u_2_476 dth_2_476 -4.1756906423784735e-5
 u_2_476 dda_2_476 6.041613073085129e1
 u_2_477 COST 1e0
 u_2_477 dth_2_477 -4.1756906423784735e-5
 u_2_477 dda_2_477 6.041613073085129e1
 u_2_478 COST 1e0
 u_2_478 dth_2_478 -4.1756906423784735e-5
 u_2_478 dda_2_478 6.041613073085129e1
 u_2_479 COST 1e0
 u_2_479 dth_2_479 -4.1756906423784735e-5
 u_2_479 dda_2_479 6.041613073085129e1
 u_2_480 COST 1e0
 u_2_480 dth_2_480 -4.1756906423784735e-5
 u_2_480 dda_2_480 6.041613073085129e1
 u_2_481 COST 1e0
 u_2_481 dth_2_481 -4.1756906423784735e-5
 u_2_481 dda_2_481 6.041613073085129e1
 u_2_482 COST 1e0
 u_2_482 dth_2_482 -4.1756906423784735e-5
 u_2_482 dda_2_482 6.041613073085129e1
 u_2_483 COST 1e0
 u_2_483 dth_2_483 -4.1756906423784735e-5
 u_2_483 dda_2_483 6.041613073085129e1
 u_2_484 COST 1e0
 u_2_484 dth_2_484 -4.1756906423784735e-5
 u_2_484 dda_2_484 6.041613073085129e1
 u_2_485 COST 1e0
 u_2_485 dth_2_485 -4.1756906423784735e-5
 u_2_485 dda_2_485 6.041613073085129e1
 u_2_486 COST 1e0
 u_2_486 dth_2_486 -4.1756906423784735e-5
 u_2_486 dda_2_486 6.041613073085129e1
 u_2_487 COST 1e0
 u_2_487 dth_2_487 -4.1756906423784735e-5
 u_2_487 dda_2_487 6.041613073085129e1
 u_2_488 COST 1e0
 u_2_488 dth_2_488 -4.1756906423784735e-5
 u_2_488 dda_2_488 6.041613073085129e1
 u_2_489 COST 1e0
 u_2_489 dth_2_489 -4.1756906423784735e-5
 u_2_489 dda_2_489 6.041613073085129e1
 u_2_490 COST 1e0
 u_2_490 dth_2_490 -4.1756906423784735e-5
 u_2_490 dda_2_490 6.041613073085129e1
 u_2_491 COST 1e0
 u_2_491 dth_2_491 -4.1756906423784735e-5
 u_2_491 dda_2_491 6.041613073085129e1
 u_2_492 COST 1e0
 u_2_492 dth_2_492 -4.1756906423784735e-5
 u_2_492 dda_2_492 6.041613073085129e1
 u_2_493 COST 1e0
 u_2_493 dth_2_493 -4.1756906423784735e-5
 u_2_493 dda_2_493 6.041613073085129e1
 u_2_494 COST 1e0
 u_2_494 dth_2_494 -4.1756906423784735e-5
 u_2_494 dda_2_494 6.041613073085129e1
 u_2_495 COST 1e0
 u_2_495 dth_2_495 -4.1756906423784735e-5
 u_2_495 dda_2_495 6.041613073085129e1
 u_2_496 COST 1e0
 u_2_496 dth_2_496 -4.1756906423784735e-5
 u_2_496 dda_2_496 6.041613073085129e1
 u_2_497 COST 1e0
 u_2_497 dth_2_497 -4.1756906423784735e-5
 u_2_497 dda_2_497 6.041613073085129e1
 u_2_498 COST 1e0
 u_2_498 dth_2_498 -4.1756906423784735e-5
 u_2_498 dda_2_498 6.041613073085129e1
 u_2_499 COST 1e0
 u_2_499 dth_2_499 -4.1756906423784735e-5
 u_2_499 dda_2_499 6.041613073085129e1
 u_2_500 COST 1e0
 u_2_500 dth_2_500 -4.1756906423784735e-5
 u_2_500 dda_2_500 6.041613073085129e1
 u_2_501 COST 1e0
 u_2_501 dth_2_501 -4.1756906423784735e-5
 u_2_501 dda_2_501 6.041613073085129e1
 u_2_502 COST 1e0
 u_2_502 dth_2_502 -4.1756906423784735e-5
 u_2_502 dda_2_502 6.041613073085129e1
 u_2_503 COST 1e0
 u_2_503 dth_2_503 -4.1756906423784735e-5
 u_2_503 dda_2_503 6.041613073085129e1
 u_2_504 COST 1e0
 u_2_504 dth_2_504 -4.1756906423784735e-5
 u_2_504 dda_2_504 6.041613073085129e1
 u_2_505 COST 1e0
 u_2_505 dth_2_505 -4.1756906423784735e-5
 u_2_505 dda_2_505 6.041613073085129e1
 u_2_506 COST 1e0
 u_2_506 dth_2_506 -4.1756906423784735e-5
 u_2_506 dda_2_506 6.041613073085129e1
 u_2_507 COST 1e0
 u_2_507 dth_2_507 -4.1756906423784735e-5
 u_2_507 dda_2_507 6.041613073085129e1
 u_2_508 COST 1e0
 u_2_508 dth_2_508 -4.1756906423784735e-5
 u_2_508 dda_2_508 6.041613073085129e1
 u_2_509 COST 1e0
 u_2_509 dth_2_509 -4.1756906423784735e-5
 u_2_509 dda_2_509 6.041613073085129e1
 u_2_510 COST 1e0
 u_2_510 dth_2_510 -4.1756906423784735e-5
 u_2_510 dda_2_510 6.041613073085129e1
 u_2_511 COST 1e0
 u_2_511 dth_2_511 -4.1756906423784735e-5
 u_2_511 dda_2_511 6.041613073085129e1
 u_2_512 COST 1e0
 u_2_512 dth_2_512 -4.1756906423784735e-5
 u_2_512 dda_2_512 6.041613073085129e1
 u_2_513 COST 1e0
 u_2_513 dth_2_513 -4.1756906423784735e-5
 u_2_513 dda_2_513 6.041613073085129e1
 u_2_514 COST 1e0
 u_2_514 dth_2_514 -4.1756906423784735e-5
 u_2_514 dda_2_514 6.041613073085129e1
 u_2_515 COST 1e0
 u_2_515 dth_2_515 -4.1756906423784735e-5
 u_2_515 dda_2_515 6.041613073085129e1
 u_2_516 COST 1e0
 u_2_516 dth_2_516 -4.1756906423784735e-5
 u_2_516 dda_2_516 6.041613073085129e1
 u_2_517 COST 1e0
 u_2_517 dth_2_517 -4.1756906423784735e-5
 u_2_517 dda_2_517 6.041613073085129e1
 u_2_518 COST 1e0
 u_2_518 dth_2_518 -4.1756906423784735e-5
 u_2_518 dda_2_518 6.041613073085129e1
 u_2_519 COST 1e0
 u_2_519 dth_2_519 -4.1756906423784735e-5
 u_2_519 dda_2_519 6.041613073085129e1
 u_2_520 COST 1e0
 u_2_520 dth_2_520 -4.1756906423784735e-5
 u_2_520 dda_2_520 6.041613073085129e1
 u_2_521 COST 1e0
 u_2_521 dth_2_521 -4.1756906423784735e-5
 u_2_521 dda_2_521 6.041613073085129e1
 u_2_522 COST 1e0
 u_2_522 dth_2_522 -4.1756906423784735e-5
 u_2_522 dda_2_522 6.041613073085129e1
 u_2_523 COST 1e0
 u_2_523 dth_2_523 -4.1756906423784735e-5
 u_2_523 dda_2_523 6.041613073085129e1
 u_2_524 COST 1e0
 u_2_524 dth_2_524 -4.1756906423784735e-5
 u_2_524 dda_2_524 6.041613073085129e1
 u_2_525 COST 1e0
 u_2_525 dth_2_525 -4.1756906423784735e-5
 u_2_525 dda_2_525 6.041613073085129e1
 u_2_526 COST 1e0
 u_2_526 dth_2_526 -4.1756906423784735e-5
 u_2_526 dda_2_526 6.041613073085129e1
 u_2_527 COST 1e0
 u_2_527 dth_2_527 -4.1756906423784735e-5
 u_2_527 dda_2_527 6.041613073085129e1
 u_2_528 COST 1e0
 u_2_528 dth_2_528 -4.1756906423784735e-5
 u_2_528 dda_2_528 6.041613073085129e1
 u_2_529 COST 1e0
 u_2_529 dth_2_529 -4.1756906423784735e-5
 u_2_529 dda_2_529 6.041613073085129e1
 u_2_530 COST 1e0
 u_2_530 dth_2_530 -4.1756906423784735e-5
 u_2_530 dda_2_530 6.041613073085129e1
 u_2_531 COST 1e0
 u_2_531 dth_2_531 -4.1756906423784735e-5
 u_2_531 dda_2_531 6.041613073085129e1
 u_2_532 COST 1e0
 u_2_532 dth_2_532 -4.1756906423784735e-5
 u_2_532 dda_2_532 6.041613073085129e1
 u_2_533 COST 1e0
 u_2_533 dth_2_533 -4.1756906423784735e-5
 u_2_533 dda_2_533 6.041613073085129e1
 u_2_534 COST 1e0
 u_2_534 dth_2_534 -4.1756906423784735e-5
 u_2_534 dda_2_534 6.041613073085129e1
 u_2_535 COST 1e0
 u_2_535 dth_2_535 -4.1756906423784735e-5
 u_2_535 dda_2_535 6.041613073085129e1
 u_2_536 COST 1e0
 u_2_536 dth_2_536 -4.1756906423784735e-5
 u_2_536 dda_2_536 6.041613073085129e1
 u_2_537 COST 1e0
 u_2_537 dth_2_537 -4.1756906423784735e-5
 u_2_537 dda_2_537 6.041613073085129e1
 u_2_538 COST 1e0
 u_2_538 dth_2_538 -4.1756906423784735e-5
 u_2_538 dda_2_538 6.041613073085129e1
 u_2_539 COST 1e0
 u_2_539 dth_2_539 -4.1756906423784735e-5
 u_2_539 dda_2_539 6.041613073085129e1
 u_2_540 COST 1e0
 u_2_540 dth_2_540 -4.1756906423784735e-5
 u_2_540 dda_2_540 6.041613073085129e1
 u_2_541 COST 1e0
 u_2_541 dth_2_541 -4.1756906423784735e-5
 u_2_541 dda_2_541 6.041613073085129e1
 u_2_542 COST 1e0
 u_2_542 dth_2_542 -4.1756906423784735e-5
 u_2_542 dda_2_542 6.041613073085129e1
 u_2_543 COST 1e0
 u_2_543 dth_2_543 -4.1756906423784735e-5
 u_2_543 dda_2_543 6.041613073085129e1
 u_2_544 COST 1e0
 u_2_544 dth_2_544 -4.1756906423784735e-5
 u_2_544 dda_2_544 6.041613073085129e1
 u_2_545 COST 1e0
 u_2_545 dth_2_545 -4.1756906423784735e-5
 u_2_545 dda_2_545 6.041613073085129e1
 u_2_546 COST 1e0
 u_2_546 dth_2_546 -4.1756906423784735e-5
 u_2_546 dda_2_546 6.041613073085129e1
 u_2_547 COST 1e0
 u_2_547 dth_2_547 -4.1756906423784735e-5
 u_2_547 dda_2_547 6.041613073085129e1
 u_2_548 COST 1e0
 u_2_548 dth_2_548 -4.1756906423784735e-5
 u_2_548 dda_2_548 6.041613073085129e1
 u_2_549 COST 1e0
 u_2_549 dth_2_549 -4.1756906423784735e-5
 u_2_549 dda_2_549 6.041613073085129e1
 u_2_550 COST 1e0
 u_2_550 dth_2_550 -4.1756906423784735e-5
 u_2_550 dda_2_550 6.041613073085129e1
 u_2_551 COST 1e0
 u_2_551 dth_2_551 -4.1756906423784735e-5
 u_2_551 dda_2_551 6.041613073085129e1
 u_2_552 COST 1e0
 u_2_552 dth_2_552 -4.1756906423784735e-5
 u_2_552 dda_2_552 6.041613073085129e1
 u_2_553 COST 1e0
 u_2_553 dth_2_553 -4.1756906423784735e-5
 u_2_553 dda_2_553 6.041613073085129e1
 u_2_554 COST 1e0
 u_2_554 dth_2_554 -4.1756906423784735e-5
 u_2_554 dda_2_554 6.041613073085129e1
 u_2_555 COST 1e0
 u_2_555 dth_2_555 -4.1756906423784735e-5
 u_2_555 dda_2_555 6.041613073085129e1
 u_2_556 COST 1e0
 u_2_556 dth_2_556 -4.1756906423784735e-5
 u_2_556 dda_2_556 6.041613073085129e1
 u_2_557 COST 1e0
 u_2_557 dth_2_557 -4.1756906423784735e-5
 u_2_557 dda_2_557 6.041613073085129e1
 u_2_558 COST 1e0
 u_2_558 dth_2_558 -4.1756906423784735e-5
 u_2_558 dda_2_558 6.041613073085129e1
 u_2_559 COST 1e0
 u_2_559 dth_2_559 -4.1756906423784735e-5
 u_2_559 dda_2_559 6.041613073085129e1
 u_2_560 COST 1e0
 u_2_560 dth_2_560 -4.1756906423784735e-5
 u_2_560 dda_2_560 6.041613073085129e1
 u_2_561 COST 1e0
 u_2_561 dth_2_561 -4.1756906423784735e-5
 u_2_561 dda_2_561 6.041613073085129e1
 u_2_562 COST 1e0
 u_2_562 dth_2_562 -4.1756906423784735e-5
 u_2_562 dda_2_562 6.041613073085129e1
 u_2_563 COST 1e0
 u_2_563 dth_2_563 -4.1756906423784735e-5
 u_2_563 dda_2_563 6.041613073085129e1
 u_2_564 COST 1e0
 u_2_564 dth_2_564 -4.1756906423784735e-5
 u_2_564 dda_2_564 6.041613073085129e1
 u_2_565 COST 1e0
 u_2_565 dth_2_565 -4.1756906423784735e-5
 u_2_565 dda_2_565 6.041613073085129e1
 u_2_566 COST 1e0
 u_2_566 dth_2_566 -4.1756906423784735e-5
 u_2_566 dda_2_566 6.041613073085129e1
 u_2_567 COST 1e0
 u_2_567 dth_2_567 -4.1756906423784735e-5
 u_2_567 dda_2_567 6.041613073085129e1
 u_2_568 COST 1e0
 u_2_568 dth_2_568 -4.1756906423784735e-5
 u_2_568 dda_2_568 6.041613073085129e1
 u_2_569 COST 1e0
 u_2_569 dth_2_569 -4.1756906423784735e-5
 u_2_569 dda_2_569 6.041613073085129e1
 u_2_570 COST 1e0
 u_2_570 dth_2_570 -4.1756906423784735e-5
 u_2_570 dda_2_570 6.041613073085129e1
 u_2_571 COST 1e0
 u_2_571 dth_2_571 -4.1756906423784735e-5
 u_2_571 dda_2_571 6.041613073085129e1
 u_2_572 COST 1e0
 u_2_572 dth_2_572 -4.1756906423784735e-5
 u_2_572 dda_2_572 6.041613073085129e1
 u_2_573 COST 1e0
 u_2_573 dth_2_573 -4.1756906423784735e-5
 u_2_573 dda_2_573 6.041613073085129e1
 u_2_574 COST 1e0
 u_2_574 dth_2_574 -4.1756906423784735e-5
 u_2_574 dda_2_574 6.041613073085129e1
 u_2_575 COST 1e0
 u_2_575 dth_2_575 -4.1756906423784735e-5
 u_2_575 dda_2_575 6.041613073085129e1
 u_2_576 COST 1e0
 u_2_576 dth_2_576 -4.1756906423784735e-5
 u_2_576 dda_2_576 6.041613073085129e1
 u_2_577 COST 1e0
 u_2_577 dth_2_577 -4.1756906423784735e-5
 u_2_577 dda_2_577 6.041613073085129e1
 u_2_578 COST 1e0
 u_2_578 dth_2_578 -4.1756906423784735e-5
 u_2_578 dda_2_578 6.041613073085129e1
 u_2_579 COST 1e0
 u_2_579 dth_2_579 -4.1756906423784735e-5
 u_2_579 dda_2_579 6.041613073085129e1
 u_2_580 COST 1e0
 u_2_580 dth_2_580 -4.1756906423784735e-5
 u_2_580 dda_2_580 6.041613073085129e1
 u_2_581 COST 1e0
 u_2_581 dth_2_581 -4.1756906423784735e-5
 u_2_581 dda_2_581 6.041613073085129e1
 u_2_582 COST 1e0
 u_2_582 dth_2_582 -4.1756906423784735e-5
 u_2_582 dda_2_582 6.041613073085129e1
 u_2_583 COST 1e0
 u_2_583 dth_2_583 -4.1756906423784735e-5
 u_2_583 dda_2_583 6.041613073085129e1
 u_2_584 COST 1e0
 u_2_584 dth_2_584 -4.1756906423784735e-5
 u_2_584 dda_2_584 6.041613073085129e1
 u_2_585 COST 1e0
 u_2_585 dth_2_585 -4.1756906423784735e-5
 u_2_585 dda_2_585 6.041613073085129e1
 u_2_586 COST 1e0
 u_2_586 dth_2_586 -4.1756906423784735e-5
 u_2_586 dda_2_586 6.041613073085129e1
 u_2_587 COST 1e0
 u_2_587 dth_2_587 -4.1756906423784735e-5
 u_2_587 dda_2_587 6.041613073085129e1
 u_2_588 COST 1e0
 u_2_588 dth_2_588 -4.1756906423784735e-5
 u_2_588 dda_2_588 6.041613073085129e1
 u_2_589 COST 1e0
 u_2_589 dth_2_589 -4.1756906423784735e-5
 u_2_589 dda_2_589 6.041613073085129e1
 u_2_590 COST 1e0
 u_2_590 dth_2_590 -4.1756906423784735e-5
 u_2_590 dda_2_590 6.041613073085129e1
 u_2_591 COST 1e0
 u_2_591 dth_2_591 -4.1756906423784735e-5
 u_2_591 dda_2_591 6.041613073085129e1
 u_2_592 COST 1e0
 u_2_592 dth_2_592 -4.1756906423784735e-5
 u_2_592 dda_2_592 6.041613073085129e1
 u_2_593 COST 1e0
 u_2_593 dth_2_593 -4.1756906423784735e-5
 u_2_593 dda_2_593 6.041613073085129e1
 u_2_594 COST 1e0
 u_2_594 dth_2_594 -4.1756906423784735e-5
 u_2_594 dda_2_594 6.041613073085129e1
 u_2_595 COST 1e0
 u_2_595 dth_2_595 -4.1756906423784735e-5
 u_2_595 dda_2_595 6.041613073085129e1
 u_2_596 COST 1e0
 u_2_596 dth_2_596 -4.1756906423784735e-5
 u_2_596 dda_2_596 6.041613073085129e1
 u_2_597 COST 1e0
 u_2_597 dth_2_597 -4.1756906423784735e-5
 u_2_597 dda_2_597 6.041613073085129e1
 u_2_598 COST 1e0
 u_2_598 dth_2_598 -4.1756906423784735e-5
 u_2_598 dda_2_598 6.041613073085129e1
 u_2_599 COST 1e0
 u_2_599 dth_2_599 -4.1756906423784735e-5
 u_2_599 dda_2_599 6.041613073085129e1
 u_2_600 COST 1e0
 u_2_600 dth_2_600 -4.1756906423784735e-5
 u_2_600 dda_2_600 6.041613073085129e1
 u_2_601 COST 1e0
 u_2_601 dth_2_601 -4.1756906423784735e-5
 u_2_601 dda_2_601 6.041613073085129e1
 u_2_602 COST 1e0
 u_2_602 dth_2_602 -4.1756906423784735e-5
 u_2_602 dda_2_602 6.041613073085129e1
 u_2_603 COST 1e0
 u_2_603 dth_2_603 -4.1756906423784735e-5
 u_2_603 dda_2_603 6.041613073085129e1
 u_2_604 COST 1e0
 u_2_604 dth_2_604 -4.1756906423784735e-5
 u_2_604 dda_2_604 6.041613073085129e1
 u_2_605 COST 1e0
 u_2_605 dth_2_605 -4.1756906423784735e-5
 u_2_605 dda_2_605 6.041613073085129e1
 u_2_606 COST 1e0
 u_2_606 dth_2_606 -4.1756906423784735e-5
 u_2_606 dda_2_606 6.041613073085129e1
 u_2_607 COST 1e0
 u_2_607 dth_2_607 -4.1756906423784735e-5
 u_2_607 dda_2_607 6.041613073085129e1
 u_2_608 COST 1e0
 u_2_608 dth_2_608 -4.1756906423784735e-5
 u_2_608 dda_2_608 6.041613073085129e1
 u_2_609 COST 1e0
 u_2_609 dth_2_609 -4.1756906423784735e-5
 u_2_609 dda_2_609 6.041613073085129e1
 u_2_610 COST 1e0
 u_2_610 dth_2_610 -4.1756906423784735e-5
 u_2_610 dda_2_610 6.041613073085129e1
 u_2_611 COST 1e0
 u_2_611 dth_2_611 -4.1756906423784735e-5
 u_2_611 dda_2_611 6.041613073085129e1
 u_2_612 COST 1e0
 u_2_612 dth_2_612 -4.1756906423784735e-5
 u_2_612 dda_2_612 6.041613073085129e1
 u_2_613 COST 1e0
 u_2_613 dth_2_613 -4.1756906423784735e-5
 u_2_613 dda_2_613 6.041613073085129e1
 u_2_614 COST 1e0
 u_2_614 dth_2_614 -4.1756906423784735e-5
 u_2_614 dda_2_614 6.041613073085129e1
 u_2_615 COST 1e0
 u_2_615 dth_2_615 -4.1756906423784735e-5
 u_2_615 dda_2_615 6.041613073085129e1
 u_2_616 COST 1e0
 u_2_616 dth_2_616 -4.1756906423784735e-5
 u_2_616 dda_2_616 6.041613073085129e1
 u_2_617 COST 1e0
 u_2_617 dth_2_617 -4.1756906423784735e-5
 u_2_617 dda_2_617 6.041613073085129e1
 u_2_618 COST 1e0
 u_2_618 dth_2_618 -4.1756906423784735e-5
 u_2_618 dda_2_618 6.041613073085129e1
 u_2_619 COST 1e0
 u_2_619 dth_2_619 -4.1756906423784735e-5
 u_2_619 dda_2_619 6.041613073085129e1
 u_2_620 COST 1e0
 u_2_620 dth_2_620 -4.1756906423784735e-5
 u_2_620 dda_2_620 6.041613073085129e1
 u_2_621 COST 1e0
 u_2_621 dth_2_621 -4.1756906423784735e-5
 u_2_621 dda_2_621 6.041613073085129e1
 u_2_622 COST 1e0
 u_2_622 dth_2_622 -4.1756906423784735e-5
 u_2_622 dda_2_622 6.041613073085129e1
 u_2_623 COST 1e0
 u_2_623 dth_2_623 -4.1756906423784735e-5
 u_2_623 dda_2_623 6.041613073085129e1
 u_2_624 COST 1e0
 u_2_624 dth_2_624 -4.1756906423784735e-5
 u_2_624 dda_2_624 6.041613073085129e1
 u_2_625 COST 1e0
 u_2_625 dth_2_625 -4.1756906423784735e-5
 u_2_625 dda_2_625 6.041613073085129e1
 u_2_626 COST 1e0
 u_2_626 dth_2_626 -4.1756906423784735e-5
 u_2_626 dda_2_626 6.041613073085129e1
 u_2_627 COST 1e0
 u_2_627 dth_2_627 -4.1756906423784735e-5
 u_2_627 dda_2_627 6.041613073085129e1
 u_2_628 COST 1e0
 u_2_628 dth_2_628 -4.1756906423784735e-5
 u_2_628 dda_2_628 6.041613073085129e1
 u_2_629 COST 1e0
 u_2_629 dth_2_629 -4.1756906423784735e-5
 u_2_629 dda_2_629 6.041613073085129e1
 u_2_630 COST 1e0
 u_2_630 dth_2_630 -4.1756906423784735e-5
 u_2_630 dda_2_630 6.041613073085129e1
 u_2_631 COST 1e0
 u_2_631 dth_2_631 -4.1756906423784735e-5
 u_2_631 dda_2_631 6.041613073085129e1
 u_2_632 COST 1e0
 u_2_632 dth_2_632 -4.1756906423784735e-5
 u_2_632 dda_2_632 6.041613073085129e1
 u_2_633 COST 1e0
 u_2_633 dth_2_633 -4.1756906423784735e-5
 u_2_633 dda_2_633 6.041613073085129e1
 u_2_634 COST 1e0
 u_2_634 dth_2_634 -4.1756906423784735e-5
 u_2_634 dda_2_634 6.041613073085129e1
 u_2_635 COST 1e0
 u_2_635 dth_2_635 -4.1756906423784735e-5
 u_2_635 dda_2_635 6.041613073085129e1
 u_2_636 COST 1e0
 u_2_636 dth_2_636 -4.1756906423784735e-5
 u_2_636 dda_2_636 6.041613073085129e1
 u_2_637 COST 1e0
 u_2_637 dth_2_637 -4.1756906423784735e-5
 u_2_637 dda_2_637 6.041613073085129e1
 u_2_638 COST 1e0
 u_2_638 dth_2_638 -4.1756906423784735e-5
 u_2_638 dda_2_638 6.041613073085129e1
 u_2_639 COST 1e0
 u_2_639 dth_2_639 -4.1756906423784735e-5
 u_2_639 dda_2_639 6.041613073085129e1
 u_2_640 COST 1e0
 u_2_640 dth_2_640 -4.1756906423784735e-5
 u_2_640 dda_2_640 6.041613073085129e1
 u_2_641 COST 1e0
 u_2_641 dth_2_641 -4.1756906423784735e-5
 u_2_641 dda_2_641 6.041613073085129e1
 u_2_642 COST 1e0
 u_2_642 dth_2_642 -4.1756906423784735e-5
 u_2_642 dda_2_642 6.041613073085129e1
 u_2_643 COST 1e0
 u_2_643 dth_2_643 -4.1756906423784735e-5
 u_2_643 dda_2_643 6.041613073085129e1
 u_2_644 COST 1e0
 u_2_644 dth_2_644 -4.1756906423784735e-5
 u_2_644 dda_2_644 6.041613073085129e1
 u_2_645 COST 1e0
 u_2_645 dth_2_645 -4.1756906423784735e-5
 u_2_645 dda_2_645 6.041613073085129e1
 u_2_646 COST 1e0
 u_2_646 dth_2_646 -4.1756906423784735e-5
 u_2_646 dda_2_646 6.041613073085129e1
 u_2_647 COST 1e0
 u_2_647 dth_2_647 -4.1756906423784735e-5
 u_2_647 dda_2_647 6.041613073085129e1
 u_2_648 COST 1e0
 u_2_648 dth_2_648 -4.1756906423784735e-5
 u_2_648 dda_2_648 6.041613073085129e1
 u_2_649 COST 1e0
 u_2_649 dth_2_649 -4.1756906423784735e-5
 u_2_649 dda_2_649 6.041613073085129e1
 u_2_650 COST 1e0
 u_2_650 dth_2_650 -4.1756906423784735e-5
 u_2_650 dda_2_650 6.041613073085129e1
 u_2_651 COST 1e0
 u_2_651 dth_2_651 -4.1756906423784735e-5
 u_2_651 dda_2_651 6.041613073085129e1
 u_2_652 COST 1e0
 u_2_652 dth_2_652 -4.1756906423784735e-5
 u_2_652 dda_2_652 6.041613073085129e1
 u_2_653 COST 1e0
 u_2_653 dth_2_653 -4.1756906423784735e-5
 u_2_653 dda_2_653 6.041613073085129e1
 u_2_654 COST 1e0
 u_2_654 dth_2_654 -4.1756906423784735e-5
 u_2_654 dda_2_654 6.041613073085129e1
 u_2_655 COST 1e0
 u_2_655 dth_2_655 -4.1756906423784735e-5
 u_2_655 dda_2_655 6.041613073085129e1
 u_2_656 COST 1e0
 u_2_656 dth_2_656 -4.1756906423784735e-5
 u_2_656 dda_2_656 6.041613073085129e1
 u_2_657 COST 1e0
 u_2_657 dth_2_657 -4.1756906423784735e-5
 u_2_657 dda_2_657 6.041613073085129e1
 u_2_658 COST 1e0
 u_2_658 dth_2_658 -4.1756906423784735e-5
 u_2_658 dda_2_658 6.041613073085129e1
 u_2_659 COST 1e0
 u_2_659 dth_2_659 -4.1756906423784735e-5
 u_2_659 dda_2_659 6.041613073085129e1
 u_2_660 COST 1e0
 u_2_660 dth_2_660 -4.1756906423784735e-5
 u_2_660 dda_2_660 6.041613073085129e1
 u_2_661 COST 1e0
 u_2_661 dth_2_661 -4.1756906423784735e-5
 u_2_661 dda_2_661 6.041613073085129e1
 u_2_662 COST 1e0
 u_2_662 dth_2_662 -4.1756906423784735e-5
 u_2_662 dda_2_662 6.041613073085129e1
 u_2_663 COST 1e0
 u_2_663 dth_2_663 -4.1756906423784735e-5
 u_2_663 dda_2_663 6.041613073085129e1
 u_2_664 COST 1e0
 u_2_664 dth_2_664 -4.1756906423784735e-5
 u_2_664 dda_2_664 6.041613073085129e1
 u_2_665 COST 1e0
 u_2_665 dth_2_665 -4.1756906423784735e-5
 u_2_665 dda_2_665 6.041613073085129e1
 u_2_666 COST 1e0
 u_2_666 dth_2_666 -4.1756906423784735e-5
 u_2_666 dda_2_666 6.041613073085129e1
 u_2_667 COST 1e0
 u_2_667 dth_2_667 -4.1756906423784735e-5
 u_2_667 dda_2_667 6.041613073085129e1
 u_2_668 COST 1e0
 u_2_668 dth_2_668 -4.1756906423784735e-5
 u_2_668 dda_2_668 6.041613073085129e1
 u_2_669 COST 1e0
 u_2_669 dth_2_669 -4.1756906423784735e-5
 u_2_669 dda_2_669 6.041613073085129e1
 u_2_670 COST 1e0
 u_2_670 dth_2_670 -4.1756906423784735e-5
 u_2_670 dda_2_670 6.041613073085129e1
 u_2_671 COST 1e0
 u_2_671 dth_2_671 -4.1756906423784735e-5
 u_2_671 dda_2_671 6.041613073085129e1
 u_2_672 COST 1e0
 u_2_672 dth_2_672 -4.1756906423784735e-5
 u_2_672 dda_2_672 6.041613073085129e1
 u_2_673 COST 1e0
 u_2_673 dth_2_673 -4.1756906423784735e-5
 u_2_673 dda_2_673 6.041613073085129e1
 u_2_674 COST 1e0
 u_2_674 dth_2_674 -4.1756906423784735e-5
 u_2_674 dda_2_674 6.041613073085129e1
 u_2_675 COST 1e0
 u_2_675 dth_2_675 -4.1756906423784735e-5
 u_2_675 dda_2_675 6.041613073085129e1
 u_2_676 COST 1e0
 u_2_676 dth_2_676 -4.1756906423784735e-5
 u_2_676 dda_2_676 6.041613073085129e1
 u_2_677 COST 1e0
 u_2_677 dth_2_677 -4.1756906423784735e-5
 u_2_677 dda_2_677 6.041613073085129e1
 u_2_678 COST 1e0
 u_2_678 dth_2_678 -4.1756906423784735e-5
 u_2_678 dda_2_678 6.041613073085129e1
 u_2_679 COST 1e0
 u_2_679 dth_2_679 -4.1756906423784735e-5
 u_2_679 dda_2_679 6.041613073085129e1
 u_2_680 COST 1e0
 u_2_680 dth_2_680 -4.1756906423784735e-5
 u_2_680 dda_2_680 6.041613073085129e1
 u_2_681 COST 1e0
 u_2_681 dth_2_681 -4.1756906423784735e-5
 u_2_681 dda_2_681 6.041613073085129e1
 u_2_682 COST 1e0
 u_2_682 dth_2_682 -4.1756906423784735e-5
 u_2_682 dda_2_682 6.041613073085129e1
 u_2_683 COST 1e0
 u_2_683 dth_2_683 -4.1756906423784735e-5
 u_2_683 dda_2_683 6.041613073085129e1
 u_2_684 COST 1e0
 u_2_684 dth_2_684 -4.1756906423784735e-5
 u_2_684 dda_2_684 6.041613073085129e1
 u_2_685 COST 1e0
 u_2_685 dth_2_685 -4.1756906423784735e-5
 u_2_685 dda_2_685 6.041613073085129e1
 u_2_686 COST 1e0
 u_2_686 dth_2_686 -4.1756906423784735e-5
 u_2_686 dda_2_686 6.041613073085129e1
 u_2_687 COST 1e0
 u_2_687 dth_2_687 -4.1756906423784735e-5
 u_2_687 dda_2_687 6.041613073085129e1
 u_2_688 COST 1e0
 u_2_688 dth_2_688 -4.1756906423784735e-5
 u_2_688 dda_2_688 6.041613073085129e1
 u_2_689 COST 1e0
 u_2_689 dth_2_689 -4.1756906423784735e-5
 u_2_689 dda_2_689 6.041613073085129e1
 u_2_690 COST 1e0
 u_2_690 dth_2_690 -4.1756906423784735e-5
 u_2_690 dda_2_690 6.041613073085129e1
 u_2_691 COST 1e0
 u_2_691 dth_2_691 -4.1756906423784735e-5
 u_2_691 dda_2_691 6.041613073085129e1
 u_2_692 COST 1e0
 u_2_692 dth_2_692 -4.1756906423784735e-5
 u_2_692 dda_2_692 6.041613073085129e1
 u_2_693 COST 1e0
 u_2_693 dth_2_693 -4.1756906423784735e-5
 u_2_693 dda_2_693 6.041613073085129e1
 u_2_694 COST 1e0
 u_2_694 dth_2_694 -4.1756906423784735e-5
 u_2_694 dda_2_694 6.041613073085129e1
 u_2_695 COST 1e0
 u_2_695 dth_2_695 -4.1756906423784735e-5
 u_2_695 dda_2_695 6.041613073085129e1
 u_2_696 COST 1e0
 u_2_696 dth_2_696 -4.1756906423784735e-5
 u_2_696 dda_2_696 6.041613073085129e1
 u_2_697 COST 1e0
 u_2_697 dth_2_697 -4.1756906423784735e-5
 u_2_697 dda_2_697 6.041613073085129e1
 u_2_698 COST 1e0
 u_2_698 dth_2_698 -4.1756906423784735e-5
 u_2_698 dda_2_698 6.041613073085129e1
 u_2_699 COST 1e0
 u_2_699 dth_2_699 -4.1756906423784735e-5
 u_2_699 dda_2_699 6.041613073085129e1
 u_3_1 COST 1e0
 u_3_1 dth_3_1 -4.1756906423784735e-5
 u_3_1 dda_3_1 6.041613073085129e1
 u_3_2 COST 1e0
 u_3_2 dth_3_2 -4.1756906423784735e-5
 u_3_2 dda_3_2 6.041613073085129e1
 u_3_3 COST 1e0
 u_3_3 dth_3_3 -4.1756906423784735e-5
 u_3_3 dda_3_3 6.041613073085129e1
 u_3_4 COST 1e0
 u_3_4 dth_3_4 -4.1756906423784735e-5
 u_3_4 dda_3_4 6.041613073085129e1
 u_3_5 COST 1e0
 u_3_5 dth_3_5 -4.1756906423784735e-5
 u_3_5 dda_3_5 6.041613073085129e1
 u_3_6 COST 1e0
 u_3_6 dth_3_6 -4.1756906423784735e-5
 u_3_6 dda_3_6 6.041613073085129e1
 u_3_7 COST 1e0
 u_3_7 dth_3_7 -4.1756906423784735e-5
 u_3_7 dda_3_7 6.041613073085129e1
 u_3_8 COST 1e0
 u_3_8 dth_3_8 -4.1756906423784735e-5
 u_3_8 dda_3_8 6.041613073085129e1
 u_3_9 COST 1e0
 u_3_9 dth_3_9 -4.1756906423784735e-5
 u_3_9 dda_3_9 6.041613073085129e1
 u_3_10 COST 1e0
 u_3_10 dth_3_10 -4.1756906423784735e-5
 u_3_10 dda_3_10 6.041613073085129e1
 u_3_11 COST 1e0
 u_3_11 dth_3_11 -4.1756906423784735e-5
 u_3_11 dda_3_11 6.041613073085129e1
 u_3_12 COST 1e0
 u_3_12 dth_3_12 -4.1756906423784735e-5
 u_3_12 dda_3_12 6.041613073085129e1
 u_3_13 COST 1e0
 u_3_13 dth_3_13 -4.1756906423784735e-5
 u_3_13 dda_3_13 6.041613073085129e1
 u_3_14 COST 1e0
 u_3_14 dth_3_14 -4.1756906423784735e-5
 u_3_14 dda_3_14 6.041613073085129e1
 u_3_15 COST 1e0
 u_3_15 dth_3_15 -4.1756906423784735e-5
 u_3_15 dda_3_15 6.041613073085129e1
 u_3_16 COST 1e0
 u_3_16 dth_3_16 -4.1756906423784735e-5
 u_3_16 dda_3_16 6.041613073085129e1
 u_3_17 COST 1e0
 u_3_17 dth_3_17 -4.1756906423784735e-5
 u_3_17 dda_3_17 6.041613073085129e1
 u_3_18 COST 1e0
 u_3_18 dth_3_18 -4.1756906423784735e-5
 u_3_18 dda_3_18 6.041613073085129e1
 u_3_19 COST 1e0
 u_3_19 dth_3_19 -4.1756906423784735e-5
 u_3_19 dda_3_19 6.041613073085129e1
 u_3_20 COST 1e0
 u_3_20 dth_3_20 -4.1756906423784735e-5
 u_3_20 dda_3_20 6.041613073085129e1
 u_3_21 COST 1e0
 u_3_21 dth_3_21 -4.1756906423784735e-5
 u_3_21 dda_3_21 6.041613073085129e1
 u_3_22 COST 1e0
 u_3_22 dth_3_22 -4.1756906423784735e-5
 u_3_22 dda_3_22 6.041613073085129e1
 u_3_23 COST 1e0
 u_3_23 dth_3_23 -4.1756906423784735e-5
 u_3_23 dda_3_23 6.041613073085129e1
 u_3_24 COST 1e0
 u_3_24 dth_3_24 -4.1756906423784735e-5
 u_3_24 dda_3_24 6.041613073085129e1
 u_3_25 COST 1e0
 u_3_25 dth_3_25 -4.1756906423784735e-5
 u_3_25 dda_3_25 6.041613073085129e1
 u_3_26 COST 1e0
 u_3_26 dth_3_26 -4.1756906423784735e-5
 u_3_26 dda_3_26 6.041613073085129e1
 u_3_27 COST 1e0
 u_3_27 dth_3_27 -4.1756906423784735e-5
 u_3_27 dda_3_27 6.041613073085129e1
 u_3_28 COST 1e0
 u_3_28 dth_3_28 -4.1756906423784735e-5
 u_3_28 dda_3_28 6.041613073085129e1
 u_3_29 COST 1e0
 u_3_29 dth_3_29 -4.1756906423784735e-5
 u_3_29 dda_3_29 6.041613073085129e1
 u_3_30 COST 1e0
 u_3_30 dth_3_30 -4.1756906423784735e-5
 u_3_30 dda_3_30 6.041613073085129e1
 u_3_31 COST 1e0
 u_3_31 dth_3_31 -4.1756906423784735e-5
 u_3_31 dda_3_31 6.041613073085129e1
 u_3_32 COST 1e0
 u_3_32 dth_3_32 -4.1756906423784735e-5
 u_3_32 dda_3_32 6.041613073085129e1
 u_3_33 COST 1e0
 u_3_33 dth_3_33 -4.1756906423784735e-5
 u_3_33 dda_3_33 6.041613073085129e1
 u_3_34 COST 1e0
 u_3_34 dth_3_34 -4.1756906423784735e-5
 u_3_34 dda_3_34 6.041613073085129e1
 u_3_35 COST 1e0
 u_3_35 dth_3_35 -4.1756906423784735e-5
 u_3_35 dda_3_35 6.041613073085129e1
 u_3_36 COST 1e0
 u_3_36 dth_3_36 -4.1756906423784735e-5
 u_3_36 dda_3_36 6.041613073085129e1
 u_3_37 COST 1e0
 u_3_37 dth_3_37 -4.1756906423784735e-5
 u_3_37 dda_3_37 6.041613073085129e1
 u_3_38 COST 1e0
 u_3_38 dth_3_38 -4.1756906423784735e-5
 u_3_38 dda_3_38 6.041613073085129e1
 u_3_39 COST 1e0
 u_3_39 dth_3_39 -4.1756906423784735e-5
 u_3_39 dda_3_39 6.041613073085129e1
 u_3_40 COST 1e0
 u_3_40 dth_3_40 -4.1756906423784735e-5
 u_3_40 dda_3_40 6.041613073085129e1
 u_3_41 COST 1e0
 u_3_41 dth_3_41 -4.1756906423784735e-5
 u_3_41 dda_3_41 6.041613073085129e1
 u_3_42 COST 1e0
 u_3_42 dth_3_42 -4.1756906423784735e-5
 u_3_42 dda_3_42 6.041613073085129e1
 u_3_43 COST 1e0
 u_3_43 dth_3_43 -4.1756906423784735e-5
 u_3_43 dda_3_43 6.041613073085129e1
 u_3_44 COST 1e0
 u_3_44 dth_3_44 -4.1756906423784735e-5
 u_3_44 dda_3_44 6.041613073085129e1
 u_3_45 COST 1e0
 u_3_45 dth_3_45 -4.1756906423784735e-5
 u_3_45 dda_3_45 6.041613073085129e1
 u_3_46 COST 1e0
 u_3_46 dth_3_46 -4.1756906423784735e-5
 u_3_46 dda_3_46 6.041613073085129e1
 u_3_47 COST 1e0
 u_3_47 dth_3_47 -4.1756906423784735e-5
 u_3_47 dda_3_47 6.041613073085129e1
 u_3_48 COST 1e0
 u_3_48 dth_3_48 -4.1756906423784735e-5
 u_3_48 dda_3_48 6.041613073085129e1
 u_3_49 COST 1e0
 u_3_49 dth_3_49 -4.1756906423784735e-5
 u_3_49 dda_3_49 6.041613073085129e1
 u_3_50 COST 1e0
 u_3_50 dth_3_50 -4.1756906423784735e-5
 u_3_50 dda_3_50 6.041613073085129e1
 u_3_51 COST 1e0
 u_3_51 dth_3_51 -4.1756906423784735e-5
 u_3_51 dda_3_51 6.041613073085129e1
 u_3_52 COST 1e0
 u_3_52 dth_3_52 -4.1756906423784735e-5
 u_3_52 dda_3_52 6.041613073085129e1
 u_3_53 COST 1e0
 u_3_53 dth_3_53 -4.1756906423784735e-5
 u_3_53 dda_3_53 6.041613073085129e1
 u_3_54 COST 1e0
 u_3_54 dth_3_54 -4.1756906423784735e-5
 u_3_54 dda_3_54 6.041613073085129e1
 u_3_55 COST 1e0
 u_3_55 dth_3_55 -4.1756906423784735e-5
 u_3_55 dda_3_55 6.041613073085129e1
 u_3_56 COST 1e0
 u_3_56 dth_3_56 -4.1756906423784735e-5
 u_3_56 dda_3_56 6.041613073085129e1
 u_3_57 COST 1e0
 u_3_57 dth_3_57 -4.1756906423784735e-5
 u_3_57 dda_3_57 6.041613073085129e1
 u_3_58 COST 1e0
 u_3_58 dth_3_58 -4.1756906423784735e-5
 u_3_58 dda_3_58 6.041613073085129e1
 u_3_59 COST 1e0
 u_3_59 dth_3_59 -4.1756906423784735e-5
 u_3_59 dda_3_59 6.041613073085129e1
 u_3_60 COST 1e0
 u_3_60 dth_3_60 -4.1756906423784735e-5
 u_3_60 dda_3_60 6.041613073085129e1
 u_3_61 COST 1e0
 u_3_61 dth_3_61 -4.1756906423784735e-5
 u_3_61 dda_3_61 6.041613073085129e1
 u_3_62 COST 1e0
 u_3_62 dth_3_62 -4.1756906423784735e-5
 u_3_62 dda_3_62 6.041613073085129e1
 u_3_63 COST 1e0
 u_3_63 dth_3_63 -4.1756906423784735e-5
 u_3_63 dda_3_63 6.041613073085129e1
 u_3_64 COST 1e0
 u_3_64 dth_3_64 -4.1756906423784735e-5
 u_3_64 dda_3_64 6.041613073085129e1
 u_3_65 COST 1e0
 u_3_65 dth_3_65 -4.1756906423784735e-5
 u_3_65 dda_3_65 6.041613073085129e1
 u_3_66 COST 1e0
 u_3_66 dth_3_66 -4.1756906423784735e-5
 u_3_66 dda_3_66 6.041613073085129e1
 u_3_67 COST 1e0
 u_3_67 dth_3_67 -4.1756906423784735e-5
 u_3_67 dda_3_67 6.041613073085129e1
 u_3_68 COST 1e0
 u_3_68 dth_3_68 -4.1756906423784735e-5
 u_3_68 dda_3_68 6.041613073085129e1
 u_3_69 COST 1e0
 u_3_69 dth_3_69 -4.1756906423784735e-5
 u_3_69 dda_3_69 6.041613073085129e1
 u_3_70 COST 1e0
 u_3_70 dth_3_70 -4.1756906423784735e-5
 u_3_70 dda_3_70 6.041613073085129e1
 u_3_71 COST 1e0
 u_3_71 dth_3_71 -4.1756906423784735e-5
 u_3_71 dda_3_71 6.041613073085129e1
 u_3_72 COST 1e0
 u_3_72 dth_3_72 -4.1756906423784735e-5
 u_3_72 dda_3_72 6.041613073085129e1
 u_3_73 COST 1e0
 u_3_73 dth_3_73 -4.1756906423784735e-5
 u_3_73 dda_3_73 6.041613073085129e1
 u_3_74 COST 1e0
 u_3_74 dth_3_74 -4.1756906423784735e-5
 u_3_74 dda_3_74 6.041613073085129e1
 u_3_75 COST 1e0
 u_3_75 dth_3_75 -4.1756906423784735e-5
 u_3_75 dda_3_75 6.041613073085129e1
 u_3_76 COST 1e0
 u_3_76 dth_3_76 -4.1756906423784735e-5
 u_3_76 dda_3_76 6.041613073085129e1
 u_3_77 COST 1e0
 u_3_77 dth_3_77 -4.1756906423784735e-5
 u_3_77 dda_3_77 6.041613073085129e1
 u_3_78 COST 1e0
 u_3_78 dth_3_78 -4.1756906423784735e-5
 u_3_78 dda_3_78 6.041613073085129e1
 u_3_79 COST 1e0
 u_3_79 dth_3_79 -4.1756906423784735e-5
 u_3_79 dda_3_79 6.041613073085129e1
 u_3_80 COST 1e0
 u_3_80 dth_3_80 -4.1756906423784735e-5
 u_3_80 dda_3_80 6.041613073085129e1
 u_3_81 COST 1e0
 u_3_81 dth_3_81 -4.1756906423784735e-5
 u_3_81 dda_3_81 6.041613073085129e1
 u_3_82 COST 1e0
 u_3_82 dth_3_82 -4.1756906423784735e-5
 u_3_82 dda_3_82 6.041613073085129e1
 u_3_83 COST 1e0
 u_3_83 dth_3_83 -4.1756906423784735e-5
 u_3_83 dda_3_83 6.041613073085129e1
 u_3_84 COST 1e0
 u_3_84 dth_3_84 -4.1756906423784735e-5
 u_3_84 dda_3_84 6.041613073085129e1
 u_3_85 COST 1e0
 u_3_85 dth_3_85 -4.1756906423784735e-5
 u_3_85 dda_3_85 6.041613073085129e1
 u_3_86 COST 1e0
 u_3_86 dth_3_86 -4.1756906423784735e-5
 u_3_86 dda_3_86 6.041613073085129e1
 u_3_87 COST 1e0
 u_3_87 dth_3_87 -4.1756906423784735e-5
 u_3_87 dda_3_87 6.041613073085129e1
 u_3_88 COST 1e0
 u_3_88 dth_3_88 -4.1756906423784735e-5
 u_3_88 dda_3_88 6.041613073085129e1
 u_3_89 COST 1e0
 u_3_89 dth_3_89 -4.1756906423784735e-5
 u_3_89 dda_3_89 6.041613073085129e1
 u_3_90 COST 1e0
 u_3_90 dth_3_90 -4.1756906423784735e-5
 u_3_90 dda_3_90 6.041613073085129e1
 u_3_91 COST 1e0
 u_3_91 dth_3_91 -4.1756906423784735e-5
 u_3_91 dda_3_91 6.041613073085129e1
 u_3_92 COST 1e0
 u_3_92 dth_3_92 -4.1756906423784735e-5
 u_3_92 dda_3_92 6.041613073085129e1
 u_3_93 COST 1e0
 u_3_93 dth_3_93 -4.1756906423784735e-5
 u_3_93 dda_3_93 6.041613073085129e1
 u_3_94 COST 1e0
 u_3_94 dth_3_94 -4.1756906423784735e-5
 u_3_94 dda_3_94 6.041613073085129e1
 u_3_95 COST 1e0
 u_3_95 dth_3_95 -4.1756906423784735e-5
 u_3_95 dda_3_95 6.041613073085129e1
 u_3_96 COST 1e0
 u_3_96 dth_3_96 -4.1756906423784735e-5
 u_3_96 dda_3_96 6.041613073085129e1
 u_3_97 COST 1e0
 u_3_97 dth_3_97 -4.1756906423784735e-5
 u_3_97 dda_3_97 6.041613073085129e1
 u_3_98 COST 1e0
 u_3_98 dth_3_98 -4.1756906423784735e-5
 u_3_98 dda_3_98 6.041613073085129e1
 u_3_99 COST 1e0
 u_3_99 dth_3_99 -4.1756906423784735e-5
 u_3_99 dda_3_99 6.041613073085129e1
 u_3_100 COST 1e0
 u_3_100 dth_3_100 -4.1756906423784735e-5
 u_3_100 dda_3_100 6.041613073085129e1
 u_3_101 COST 1e0
 u_3_101 dth_3_101 -4.1756906423784735e-5
 u_3_101 dda_3_101 6.041613073085129e1
 u_3_102 COST 1e0
 u_3_102 dth_3_102 -4.1756906423784735e-5
 u_3_102 dda_3_102 6.041613073085129e1
 u_3_103 COST 1e0
 u_3_103 dth_3_103 -4.1756906423784735e-5
 u_3_103 dda_3_103 6.041613073085129e1
 u_3_104 COST 1e0
 u_3_104 dth_3_104 -4.1756906423784735e-5
 u_3_104 dda_3_104 6.041613073085129e1
 u_3_105 COST 1e0
 u_3_105 dth_3_105 -4.1756906423784735e-5
 u_3_105 dda_3_105 6.041613073085129e1
 u_3_106 COST 1e0
 u_3_106 dth_3_106 -4.1756906423784735e-5
 u_3_106 dda_3_106 6.041613073085129e1
 u_3_107 COST 1e0
 u_3_107 dth_3_107 -4.1756906423784735e-5
 u_3_107 dda_3_107 6.041613073085129e1
 u_3_108 COST 1e0
 u_3_108 dth_3_108 -4.1756906423784735e-5
 u_3_108 dda_3_108 6.041613073085129e1
 u_3_109 COST 1e0
 u_3_109 dth_3_109 -4.1756906423784735e-5
 u_3_109 dda_3_109 6.041613073085129e1
 u_3_110 COST 1e0
 u_3_110 dth_3_110 -4.1756906423784735e-5
 u_3_110 dda_3_110 6.041613073085129e1
 u_3_111 COST 1e0
 u_3_111 dth_3_111 -4.1756906423784735e-5
 u_3_111 dda_3_111 6.041613073085129e1
 u_3_112 COST 1e0
 u_3_112 dth_3_112 -4.1756906423784735e-5
 u_3_112 dda_3_112 6.041613073085129e1
 u_3_113 COST 1e0
 u_3_113 dth_3_113 -4.1756906423784735e-5
 u_3_113 dda_3_113 6.041613073085129e1
 u_3_114 COST 1e0
 u_3_114 dth_3_114 -4.1756906423784735e-5
 u_3_114 dda_3_114 6.041613073085129e1
 u_3_115 COST 1e0
 u_3_115 dth_3_115 -4.1756906423784735e-5
 u_3_115 dda_3_115 6.041613073085129e1
 u_3_116 COST 1e0
 u_3_116 dth_3_116 -4.1756906423784735e-5
 u_3_116 dda_3_116 6.041613073085129e1
 u_3_117 COST 1e0
 u_3_117 dth_3_117 -4.1756906423784735e-5
 u_3_117 dda_3_117 6.041613073085129e1
 u_3_118 COST 1e0
 u_3_118 dth_3_118 -4.1756906423784735e-5
 u_3_118 dda_3_118 6.041613073085129e1
 u_3_119 COST 1e0
 u_3_119 dth_3_119 -4.1756906423784735e-5
 u_3_119 dda_3_119 6.041613073085129e1
 u_3_120 COST 1e0
 u_3_120 dth_3_120 -4.1756906423784735e-5
 u_3_120 dda_3_120 6.041613073085129e1
 u_3_121 COST 1e0
 u_3_121 dth_3_121 -4.1756906423784735e-5
 u_3_121 dda_3_121 6.041613073085129e1
 u_3_122 COST 1e0
 u_3_122 dth_3_122 -4.1756906423784735e-5
 u_3_122 dda_3_122 6.041613073085129e1
 u_3_123 COST 1e0
 u_3_123 dth_3_123 -4.1756906423784735e-5
 u_3_123 dda_3_123 6.041613073085129e1
 u_3_124 COST 1e0
 u_3_124 dth_3_124 -4.1756906423784735e-5
 u_3_124 dda_3_124 6.041613073085129e1
 u_3_125 COST 1e0
 u_3_125 dth_3_125 -4.1756906423784735e-5
 u_3_125 dda_3_125 6.041613073085129e1
 u_3_126 COST 1e0
 u_3_126 dth_3_126 -4.1756906423784735e-5
 u_3_126 dda_3_126 6.041613073085129e1
 u_3_127 COST 1e0
 u_3_127 dth_3_127 -4.1756906423784735e-5
 u_3_127 dda_3_127 6.041613073085129e1
 u_3_128 COST 1e0
 u_3_128 dth_3_128 -4.1756906423784735e-5
 u_3_128 dda_3_128 6.041613073085129e1
 u_3_129 COST 1e0
 u_3_129 dth_3_129 -4.1756906423784735e-5
 u_3_129 dda_3_129 6.041613073085129e1
 u_3_130 COST 1e0
 u_3_130 dth_3_130 -4.1756906423784735e-5
 u_3_130 dda_3_130 6.041613073085129e1
 u_3_131 COST 1e0
 u_3_131 dth_3_131 -4.1756906423784735e-5
 u_3_131 dda_3_131 6.041613073085129e1
 u_3_132 COST 1e0
 u_3_132 dth_3_132 -4.1756906423784735e-5
 u_3_132 dda_3_132 6.041613073085129e1
 u_3_133 COST 1e0
 u_3_133 dth_3_133 -4.1756906423784735e-5
 u_3_133 dda_3_133 6.041613073085129e1
 u_3_134 COST 1e0
 u_3_134 dth_3_134 -4.1756906423784735e-5
 u_3_134 dda_3_134 6.041613073085129e1
 u_3_135 COST 1e0
 u_3_135 dth_3_135 -4.1756906423784735e-5
 u_3_135 dda_3_135 6.041613073085129e1
 u_3_136 COST 1e0
 u_3_136 dth_3_136 -4.1756906423784735e-5
 u_3_136 dda_3_136 6.041613073085129e1
 u_3_137 COST 1e0
 u_3_137 dth_3_137 -4.1756906423784735e-5
 u_3_137 dda_3_137 6.041613073085129e1
 u_3_138 COST 1e0
 u_3_138 dth_3_138 -4.1756906423784735e-5
 u_3_138 dda_3_138 6.041613073085129e1
 u_3_139 COST 1e0
 u_3_139 dth_3_139 -4.1756906423784735e-5
 u_3_139 dda_3_139 6.041613073085129e1
 u_3_140 COST 1e0
 u_3_140 dth_3_140 -4.1756906423784735e-5
 u_3_140 dda_3_140 6.041613073085129e1
 u_3_141 COST 1e0
 u_3_141 dth_3_141 -4.1756906423784735e-5
 u_3_141 dda_3_141 6.041613073085129e1
 u_3_142 COST 1e0
 u_3_142 dth_3_142 -4.1756906423784735e-5
 u_3_142 dda_3_142 6.041613073085129e1
 u_3_143 COST 1e0
 u_3_143 dth_3_143 -4.1756906423784735e-5
 u_3_143 dda_3_143 6.041613073085129e1
 u_3_144 COST 1e0
 u_3_144 dth_3_144 -4.1756906423784735e-5
 u_3_144 dda_3_144 6.041613073085129e1
 u_3_145 COST 1e0
 u_3_145 dth_3_145 -4.1756906423784735e-5
 u_3_145 dda_3_145 6.041613073085129e1
 u_3_146 COST 1e0
 u_3_146 dth_3_146 -4.1756906423784735e-5
 u_3_146 dda_3_146 6.041613073085129e1
 u_3_147 COST 1e0
 u_3_147 dth_3_147 -4.1756906423784735e-5
 u_3_147 dda_3_147 6.041613073085129e1
 u_3_148 COST 1e0
 u_3_148 dth_3_148 -4.1756906423784735e-5
 u_3_148 dda_3_148 6.041613073085129e1
 u_3_149 COST 1e0
 u_3_149 dth_3_149 -4.1756906423784735e-5
 u_3_149 dda_3_149 6.041613073085129e1
 u_3_150 COST 1e0
 u_3_150 dth_3_150 -4.1756906423784735e-5
 u_3_150 dda_3_150 6.041613073085129e1
 u_3_151 COST 1e0
 u_3_151 dth_3_151 -4.1756906423784735e-5
 u_3_151 dda_3_151 6.041613073085129e1
 u_3_152 COST 1e0
 u_3_152 dth_3_152 -4.1756906423784735e-5
 u_3_152 dda_3_152 6.041613073085129e1
 u_3_153 COST 1e0
 u_3_153 dth_3_153 -4.1756906423784735e-5
 u_3_153 dda_3_153 6.041613073085129e1
 u_3_154 COST 1e0
 u_3_154 dth_3_154 -4.1756906423784735e-5
 u_3_154 dda_3_154 6.041613073085129e1
 u_3_155 COST 1e0
 u_3_155 dth_3_155 -4.1756906423784735e-5
 u_3_155 dda_3_155 6.041613073085129e1
 u_3_156 COST 1e0
 u_3_156 dth_3_156 -4.1756906423784735e-5
 u_3_156 dda_3_156 6.041613073085129e1
 u_3_157 COST 1e0
 u_3_157 dth_3_157 -4.1756906423784735e-5
 u_3_157 dda_3_157 6.041613073085129e1
 u_3_158 COST 1e0
 u_3_158 dth_3_158 -4.1756906423784735e-5
 u_3_158 dda_3_158 6.041613073085129e1
 u_3_159 COST 1e0
 u_3_159 dth_3_159 -4.1756906423784735e-5
 u_3_159 dda_3_159 6.041613073085129e1
 u_3_160 COST 1e0
 u_3_160 dth_3_160 -4.1756906423784735e-5
 u_3_160 dda_3_160 6.041613073085129e1
 u_3_161 COST 1e0
 u_3_161 dth_3_161 -4.1756906423784735e-5
 u_3_161 dda_3_161 6.041613073085129e1
 u_3_162 COST 1e0
 u_3_162 dth_3_162 -4.1756906423784735e-5
 u_3_162 dda_3_162 6.041613073085129e1
 u_3_163 COST 1e0
 u_3_163 dth_3_163 -4.1756906423784735e-5
 u_3_163 dda_3_163 6.041613073085129e1
 u_3_164 COST 1e0
 u_3_164 dth_3_164 -4.1756906423784735e-5
 u_3_164 dda_3_164 6.041613073085129e1
 u_3_165 COST 1e0
 u_3_165 dth_3_165 -4.1756906423784735e-5
 u_3_165 dda_3_165 6.041613073085129e1
 u_3_166 COST 1e0
 u_3_166 dth_3_166 -4.1756906423784735e-5
 u_3_166 dda_3_166 6.041613073085129e1
 u_3_167 COST 1e0
 u_3_167 dth_3_167 -4.1756906423784735e-5
 u_3_167 dda_3_167 6.041613073085129e1
 u_3_168 COST 1e0
 u_3_168 dth_3_168 -4.1756906423784735e-5
 u_3_168 dda_3_168 6.041613073085129e1
 u_3_169 COST 1e0
 u_3_169 dth_3_169 -4.1756906423784735e-5
 u_3_169 dda_3_169 6.041613073085129e1
 u_3_170 COST 1e0
 u_3_170 dth_3_170 -4.1756906423784735e-5
 u_3_170 dda_3_170 6.041613073085129e1
 u_3_171 COST 1e0
 u_3_171 dth_3_171 -4.1756906423784735e-5
 u_3_171 dda_3_171 6.041613073085129e1
 u_3_172 COST 1e0
 u_3_172 dth_3_172 -4.1756906423784735e-5
 u_3_172 dda_3_172 6.041613073085129e1
 u_3_173 COST 1e0
 u_3_173 dth_3_173 -4.1756906423784735e-5
 u_3_173 dda_3_173 6.041613073085129e1
 u_3_174 COST 1e0
 u_3_174 dth_3_174 -4.1756906423784735e-5
 u_3_174 dda_3_174 6.041613073085129e1
 u_3_175 COST 1e0
 u_3_175 dth_3_175 -4.1756906423784735e-5
 u_3_175 dda_3_175 6.041613073085129e1
 u_3_176 COST 1e0
 u_3_176 dth_3_176 -4.1756906423784735e-5
 u_3_176 dda_3_176 6.041613073085129e1
 u_3_177 COST 1e0
 u_3_177 dth_3_177 -4.1756906423784735e-5
 u_3_177 dda_3_177 6.041613073085129e1
 u_3_178 COST 1e0
 u_3_178 dth_3_178 -4.1756906423784735e-5
 u_3_178 dda_3_178 6.041613073085129e1
 u_3_179 COST 1e0
 u_3_179 dth_3_179 -4.1756906423784735e-5
 u_3_179 dda_3_179 6.041613073085129e1
 u_3_180 COST 1e0
 u_3_180 dth_3_180 -4.1756906423784735e-5
 u_3_180 dda_3_180 6.041613073085129e1
 u_3_181 COST 1e0
 u_3_181 dth_3_181 -4.1756906423784735e-5
 u_3_181 dda_3_181 6.041613073085129e1
 u_3_182 COST 1e0
 u_3_182 dth_3_182 -4.1756906423784735e-5
 u_3_182 dda_3_182 6.041613073085129e1
 u_3_183 COST 1e0
 u_3_183 dth_3_183 -4.1756906423784735e-5
 u_3_183 dda_3_183 6.041613073085129e1
 u_3_184 COST 1e0
 u_3_184 dth_3_184 -4.1756906423784735e-5
 u_3_184 dda_3_184 6.041613073085129e1
 u_3_185 COST 1e0
 u_3_185 dth_3_185 -4.1756906423784735e-5
 u_3_185 dda_3_185 6.041613073085129e1
 u_3_186 COST 1e0
 u_3_186 dth_3_186 -4.1756906423784735e-5
 u_3_186 dda_3_186 6.041613073085129e1
 u_3_187 COST 1e0
 u_3_187 dth_3_187 -4.1756906423784735e-5
 u_3_187 dda_3_187 6.041613073085129e1
 u_3_188 COST 1e0
 u_3_188 dth_3_188 -4.1756906423784735e-5
 u_3_188 dda_3_188 6.041613073085129e1
 u_3_189 COST 1e0
 u_3_189 dth_3_189 -4.1756906423784735e-5
 u_3_189 dda_3_189 6.041613073085129e1
 u_3_190 COST 1e0
 u_3_190 dth_3_190 -4.1756906423784735e-5
 u_3_190 dda_3_190 6.041613073085129e1
 u_3_191 COST 1e0
 u_3_191 dth_3_191 -4.1756906423784735e-5
 u_3_191 dda_3_191 6.041613073085129e1
 u_3_192 COST 1e0
 u_3_192 dth_3_192 -4.1756906423784735e-5
 u_3_192 dda_3_192 6.041613073085129e1
 u_3_193 COST 1e0
 u_3_193 dth_3_193 -4.1756906423784735e-5
 u_3_193 dda_3_193 6.041613073085129e1
 u_3_194 COST 1e0
 u_3_194 dth_3_194 -4.1756906423784735e-5
 u_3_194 dda_3_194 6.041613073085129e1
 u_3_195 COST 1e0
 u_3_195 dth_3_195 -4.1756906423784735e-5
 u_3_195 dda_3_195 6.041613073085129e1
 u_3_196 COST 1e0
 u_3_196 dth_3_196 -4.1756906423784735e-5
 u_3_196 dda_3_196 6.041613073085129e1
 u_3_197 COST 1e0
 u_3_197 dth_3_197 -4.1756906423784735e-5
 u_3_197 dda_3_197 6.041613073085129e1
 u_3_198 COST 1e0
 u_3_198 dth_3_198 -4.1756906423784735e-5
 u_3_198 dda_3_198 6.041613073085129e1
 u_3_199 COST 1e0
 u_3_199 dth_3_199 -4.1756906423784735e-5
 u_3_199 dda_3_199 6.041613073085129e1
 u_3_200 COST 1e0
 u_3_200 dth_3_200 -4.1756906423784735e-5
 u_3_200 dda_3_200 6.041613073085129e1
 u_3_201 COST 1e0
 u_3_201 dth_3_201 -4.1756906423784735e-5
 u_3_201 dda_3_201 6.041613073085129e1
 u_3_202 COST 1e0
 u_3_202 dth_3_202 -4.1756906423784735e-5
 u_3_202 dda_3_202 6.041613073085129e1
 u_3_203 COST 1e0
 u_3_203 dth_3_203 -4.1756906423784735e-5
 u_3_203 dda_3_203 6.041613073085129e1
 u_3_204 COST 1e0
 u_3_204 dth_3_204 -4.1756906423784735e-5
 u_3_204 dda_3_204 6.041613073085129e1
 u_3_205 COST 1e0
 u_3_205 dth_3_205 -4.1756906423784735e-5
 u_3_205 dda_3_205 6.041613073085129e1
 u_3_206 COST 1e0
 u_3_206 dth_3_206 -4.1756906423784735e-5
 u_3_206 dda_3_206 6.041613073085129e1
 u_3_207 COST 1e0
 u_3_207 dth_3_207 -4.1756906423784735e-5
 u_3_207 dda_3_207 6.041613073085129e1
 u_3_208 COST 1e0
 u_3_208 dth_3_208 -4.1756906423784735e-5
 u_3_208 dda_3_208 6.041613073085129e1
 u_3_209 COST 1e0
 u_3_209 dth_3_209 -4.1756906423784735e-5
 u_3_209 dda_3_209 6.041613073085129e1
 u_3_210 COST 1e0
 u_3_210 dth_3_210 -4.1756906423784735e-5
 u_3_210 dda_3_210 6.041613073085129e1
 u_3_211 COST 1e0
 u_3_211 dth_3_211 -4.1756906423784735e-5
 u_3_211 dda_3_211 6.041613073085129e1
 u_3_212 COST 1e0
 u_3_212 dth_3_212 -4.1756906423784735e-5
 u_3_212 dda_3_212 6.041613073085129e1
 u_3_213 COST 1e0
 u_3_213 dth_3_213 -4.1756906423784735e-5
 u_3_213 dda_3_213 6.041613073085129e1
 u_3_214 COST 1e0
 u_3_214 dth_3_214 -4.1756906423784735e-5
 u_3_214 dda_3_214 6.041613073085129e1
 u_3_215 COST 1e0
 u_3_215 dth_3_215 -4.1756906423784735e-5
 u_3_215 dda_3_215 6.041613073085129e1
 u_3_216 COST 1e0
 u_3_216 dth_3_216 -4.1756906423784735e-5
 u_3_216 dda_3_216 6.041613073085129e1
 u_3_217 COST 1e0
 u_3_217 dth_3_217 -4.1756906423784735e-5
 u_3_217 dda_3_217 6.041613073085129e1
 u_3_218 COST 1e0
 u_3_218 dth_3_218 -4.1756906423784735e-5
 u_3_218 dda_3_218 6.041613073085129e1
 u_3_219 COST 1e0
 u_3_219 dth_3_219 -4.1756906423784735e-5
 u_3_219 dda_3_219 6.041613073085129e1
 u_3_220 COST 1e0
 u_3_220 dth_3_220 -4.1756906423784735e-5
 u_3_220 dda_3_220 6.041613073085129e1
 u_3_221 COST 1e0
 u_3_221 dth_3_221 -4.1756906423784735e-5
 u_3_221 dda_3_221 6.041613073085129e1
 u_3_222 COST 1e0
 u_3_222 dth_3_222 -4.1756906423784735e-5
 u_3_222 dda_3_222 6.041613073085129e1
 u_3_223 COST 1e0
 u_3_223 dth_3_223 -4.1756906423784735e-5
 u_3_223 dda_3_223 6.041613073085129e1
 u_3_224 COST 1e0
 u_3_224 dth_3_224 -4.1756906423784735e-5
 u_3_224 dda_3_224 6.041613073085129e1
 u_3_225 COST 1e0
 u_3_225 dth_3_225 -4.1756906423784735e-5
 u_3_225 dda_3_225 6.041613073085129e1
 u_3_226 COST 1e0
 u_3_226 dth_3_226 -4.1756906423784735e-5
 u_3_226 dda_3_226 6.041613073085129e1
 u_3_227 COST 1e0
 u_3_227 dth_3_227 -4.1756906423784735e-5
 u_3_227 dda_3_227 6.041613073085129e1
 u_3_228 COST 1e0
 u_3_228 dth_3_228 -4.1756906423784735e-5
 u_3_228 dda_3_228 6.041613073085129e1
 u_3_229 COST 1e0
 u_3_229 dth_3_229 -4.1756906423784735e-5
 u_3_229 dda_3_229 6.041613073085129e1
 u_3_230 COST 1e0
 u_3_230 dth_3_230 -4.1756906423784735e-5
 u_3_230 dda_3_230 6.041613073085129e1
 u_3_231 COST 1e0
 u_3_231 dth_3_231 -4.1756906423784735e-5
 u_3_231 dda_3_231 6.041613073085129e1
 u_3_232 COST 1e0
 u_3_232 dth_3_232 -4.1756906423784735e-5
 u_3_232 dda_3_232 6.041613073085129e1
 u_3_233 COST 1e0
 u_3_233 dth_3_233 -4.1756906423784735e-5
 u_3_233 dda_3_233 6.041613073085129e1
 u_3_234 COST 1e0
 u_3_234 dth_3_234 -4.1756906423784735e-5
 u_3_234 dda_3_234 6.041613073085129e1
 u_3_235 COST 1e0
 u_3_235 dth_3_235 -4.1756906423784735e-5
 u_3_235 dda_3_235 6.041613073085129e1
 u_3_236 COST 1e0
 u_3_236 dth_3_236 -4.1756906423784735e-5
 u_3_236 dda_3_236 6.041613073085129e1
 u_3_237 COST 1e0
 u_3_237 dth_3_237 -4.1756906423784735e-5
 u_3_237 dda_3_237 6.041613073085129e1
 u_3_238 COST 1e0
 u_3_238 dth_3_238 -4.1756906423784735e-5
 u_3_238 dda_3_238 6.041613073085129e1
 u_3_239 COST 1e0
 u_3_239 dth_3_239 -4.1756906423784735e-5
 u_3_239 dda_3_239 6.041613073085129e1
 u_3_240 COST 1e0
 u_3_240 dth_3_240 -4.1756906423784735e-5
 u_3_240 dda_3_240 6.041613073085129e1
 u_3_241 COST 1e0
 u_3_241 dth_3_241 -4.1756906423784735e-5
 u_3_241 dda_3_241 6.041613073085129e1
 u_3_242 COST 1e0
 u_3_242 dth_3_242 -4.1756906423784735e-5
 u_3_242 dda_3_242 6.041613073085129e1
 u_3_243 COST 1e0
 u_3_243 dth_3_243 -4.1756906423784735e-5
 u_3_243 dda_3_243 6.041613073085129e1
 u_3_244 COST 1e0
 u_3_244 dth_3_244 -4.1756906423784735e-5
 u_3_244 dda_3_244 6.041613073085129e1
 u_3_245 COST 1e0
 u_3_245 dth_3_245 -4.1756906423784735e-5
 u_3_245 dda_3_245 6.041613073085129e1
 u_3_246 COST 1e0
 u_3_246 dth_3_246 -4.1756906423784735e-5
 u_3_246 dda_3_246 6.041613073085129e1
 u_3_247 COST 1e0
 u_3_247 dth_3_247 -4.1756906423784735e-5
 u_3_247 dda_3_247 6.041613073085129e1
 u_3_248 COST 1e0
 u_3_248 dth_3_248 -4.1756906423784735e-5
 u_3_248 dda_3_248 6.041613073085129e1
 u_3_249 COST 1e0
 u_3_249 dth_3_249 -4.1756906423784735e-5
 u_3_249 dda_3_249 6.041613073085129e1
 u_3_250 COST 1e0
 u_3_250 dth_3_250 -4.1756906423784735e-5
 u_3_250 dda_3_250 6.041613073085129e1
 u_3_251 COST 1e0
 u_3_251 dth_3_251 -4.1756906423784735e-5
 u_3_251 dda_3_251 6.041613073085129e1
 u_3_252 COST 1e0
 u_3_252 dth_3_252 -4.1756906423784735e-5
 u_3_252 dda_3_252 6.041613073085129e1
 u_3_253 COST 1e0
 u_3_253 dth_3_253 -4.1756906423784735e-5
 u_3_253 dda_3_253 6.041613073085129e1
 u_3_254 COST 1e0
 u_3_254 dth_3_254 -4.1756906423784735e-5
 u_3_254 dda_3_254 6.041613073085129e1
 u_3_255 COST 1e0
 u_3_255 dth_3_255 -4.1756906423784735e-5
 u_3_255 dda_3_255 6.041613073085129e1
 u_3_256 COST 1e0
 u_3_256 dth_3_256 -4.1756906423784735e-5
 u_3_256 dda_3_256 6.041613073085129e1
 u_3_257 COST 1e0
 u_3_257 dth_3_257 -4.1756906423784735e-5
 u_3_257 dda_3_257 6.041613073085129e1
 u_3_258 COST 1e0
 u_3_258 dth_3_258 -4.1756906423784735e-5
 u_3_258 dda_3_258 6.041613073085129e1
 u_3_259 COST 1e0
 u_3_259 dth_3_259 -4.1756906423784735e-5
 u_3_259 dda_3_259 6.041613073085129e1
 u_3_260 COST 1e0
 u_3_260 dth_3_260 -4.1756906423784735e-5
 u_3_260 dda_3_260 6.041613073085129e1
 u_3_261 COST 1e0
 u_3_261 dth_3_261 -4.1756906423784735e-5
 u_3_261 dda_3_261 6.041613073085129e1
 u_3_262 COST 1e0
 u_3_262 dth_3_262 -4.1756906423784735e-5
 u_3_262 dda_3_262 6.041613073085129e1
 u_3_263 COST 1e0
 u_3_263 dth_3_263 -4.1756906423784735e-5
 u_3_263 dda_3_263 6.041613073085129e1
 u_3_264 COST 1e0
 u_3_264 dth_3_264 -4.1756906423784735e-5
 u_3_264 dda_3_264 6.041613073085129e1
 u_3_265 COST 1e0
 u_3_265 dth_3_265 -4.1756906423784735e-5
 u_3_265 dda_3_265 6.041613073085129e1
 u_3_266 COST 1e0
 u_3_266 dth_3_266 -4.1756906423784735e-5
 u_3_266 dda_3_266 6.041613073085129e1
 u_3_267 COST 1e0
 u_3_267 dth_3_267 -4.1756906423784735e-5
 u_3_267 dda_3_267 6.041613073085129e1
 u_3_268 COST 1e0
 u_3_268 dth_3_268 -4.1756906423784735e-5
 u_3_268 dda_3_268 6.041613073085129e1
 u_3_269 COST 1e0
 u_3_269 dth_3_269 -4.1756906423784735e-5
 u_3_269 dda_3_269 6.041613073085129e1
 u_3_270 COST 1e0
 u_3_270 dth_3_270 -4.1756906423784735e-5
 u_3_270 dda_3_270 6.041613073085129e1
 u_3_271 COST 1e0
 u_3_271 dth_3_271 -4.1756906423784735e-5
 u_3_271 dda_3_271 6.041613073085129e1
 u_3_272 COST 1e0
 u_3_272 dth_3_272 -4.1756906423784735e-5
 u_3_272 dda_3_272 6.041613073085129e1
 u_3_273 COST 1e0
 u_3_273 dth_3_273 -4.1756906423784735e-5
 u_3_273 dda_3_273 6.041613073085129e1
 u_3_274 COST 1e0
 u_3_274 dth_3_274 -4.1756906423784735e-5
 u_3_274 dda_3_274 6.041613073085129e1
 u_3_275 COST 1e0
 u_3_275 dth_3_275 -4.1756906423784735e-5
 u_3_275 dda_3_275 6.041613073085129e1
 u_3_276 COST 1e0
 u_3_276 dth_3_276 -4.1756906423784735e-5
 u_3_276 dda_3_276 6.041613073085129e1
 u_3_277 COST 1e0
 u_3_277 dth_3_277 -4.1756906423784735e-5
 u_3_277 dda_3_277 6.041613073085129e1
 u_3_278 COST 1e0
 u_3_278 dth_3_278 -4.1756906423784735e-5
 u_3_278 dda_3_278 6.041613073085129e1
 u_3_279 COST 1e0
 u_3_279 dth_3_279 -4.1756906423784735e-5
 u_3_279 dda_3_279 6.041613073085129e1
 u_3_280 COST 1e0
 u_3_280 dth_3_280 -4.1756906423784735e-5
 u_3_280 dda_3_280 6.041613073085129e1
 u_3_281 COST 1e0
 u_3_281 dth_3_281 -4.1756906423784735e-5
 u_3_281 dda_3_281 6.041613073085129e1
 u_3_282 COST 1e0
 u_3_282 dth_3_282 -4.1756906423784735e-5
 u_3_282 dda_3_282 6.041613073085129e1
 u_3_283 COST 1e0
 u_3_283 dth_3_283 -4.1756906423784735e-5
 u_3_283 dda_3_283 6.041613073085129e1
 u_3_284 COST 1e0
 u_3_284 dth_3_284 -4.1756906423784735e-5
 u_3_284 dda_3_284 6.041613073085129e1
 u_3_285 COST 1e0
 u_3_285 dth_3_285 -4.1756906423784735e-5
 u_3_285 dda_3_285 6.041613073085129e1
 u_3_286 COST 1e0
 u_3_286 dth_3_286 -4.1756906423784735e-5
 u_3_286 dda_3_286 6.041613073085129e1
 u_3_287 COST 1e0
 u_3_287 dth_3_287 -4.1756906423784735e-5
 u_3_287 dda_3_287 6.041613073085129e1
 u_3_288 COST 1e0
 u_3_288 dth_3_288 -4.1756906423784735e-5
 u_3_288 dda_3_288 6.041613073085129e1
 u_3_289 COST 1e0
 u_3_289 dth_3_289 -4.1756906423784735e-5
 u_3_289 dda_3_289 6.041613073085129e1
 u_3_290 COST 1e0
 u_3_290 dth_3_290 -4.1756906423784735e-5
 u_3_290 dda_3_290 6.041613073085129e1
 u_3_291 COST 1e0
 u_3_291 dth_3_291 -4.1756906423784735e-5
 u_3_291 dda_3_291 6.041613073085129e1
 u_3_292 COST 1e0
 u_3_292 dth_3_292 -4.1756906423784735e-5
 u_3_292 dda_3_292 6.041613073085129e1
 u_3_293 COST 1e0
 u_3_293 dth_3_293 -4.1756906423784735e-5
 u_3_293 dda_3_293 6.041613073085129e1
 u_3_294 COST 1e0
 u_3_294 dth_3_294 -4.1756906423784735e-5
 u_3_294 dda_3_294 6.041613073085129e1
 u_3_295 COST 1e0
 u_3_295 dth_3_295 -4.1756906423784735e-5
 u_3_295 dda_3_295 6.041613073085129e1
 u_3_296 COST 1e0
 u_3_296 dth_3_296 -4.1756906423784735e-5
 u_3_296 dda_3_296 6.041613073085129e1
 u_3_297 COST 1e0
 u_3_297 dth_3_297 -4.1756906423784735e-5
 u_3_297 dda_3_297 6.041613073085129e1
 u_3_298 COST 1e0
 u_3_298 dth_3_298 -4.1756906423784735e-5
 u_3_298 dda_3_298 6.041613073085129e1
 u_3_299 COST 1e0
 u_3_299 dth_3_299 -4.1756906423784735e-5
 u_3_299 dda_3_299 6.041613073085129e1
 u_3_300 COST 1e0
 u_3_300 dth_3_300 -4.1756906423784735e-5
 u_3_300 dda_3_300 6.041613073085129e1
 u_3_301 COST 1e0
 u_3_301 dth_3_301 -4.1756906423784735e-5
 u_3_301 dda_3_301 6.041613073085129e1
 u_3_302 COST 1e0
 u_3_302 dth_3_302 -4.1756906423784735e-5
 u_3_302 dda_3_302 6.041613073085129e1
 u_3_303 COST 1e0
 u_3_303 dth_3_303 -4.1756906423784735e-5
 u_3_303 dda_3_303 6.041613073085129e1
 u_3_304 COST 1e0
 u_3_304 dth_3_304 -4.1756906423784735e-5
 u_3_304 dda_3_304 6.041613073085129e1
 u_3_305 COST 1e0
 u_3_305 dth_3_305 -4.1756906423784735e-5
 u_3_305 dda_3_305 6.041613073085129e1
 u_3_306 COST 1e0
 u_3_306 dth_3_306 -4.1756906423784735e-5
 u_3_306 dda_3_306 6.041613073085129e1
 u_3_307 COST 1e0
 u_3_307 dth_3_307 -4.1756906423784735e-5
 u_3_307 dda_3_307 6.041613073085129e1
 u_3_308 COST 1e0
 u_3_308 dth_3_308 -4.1756906423784735e-5
 u_3_308 dda_3_308 6.041613073085129e1
 u_3_309 COST 1e0
 u_3_309 dth_3_309 -4.1756906423784735e-5
 u_3_309 dda_3_309 6.041613073085129e1
 u_3_310 COST 1e0
 u_3_310 dth_3_310 -4.1756906423784735e-5
 u_3_310 dda_3_310 6.041613073085129e1
 u_3_311 COST 1e0
 u_3_311 dth_3_311 -4.1756906423784735e-5
 u_3_311 dda_3_311 6.041613073085129e1
 u_3_312 COST 1e0
 u_3_312 dth_3_312 -4.1756906423784735e-5
 u_3_312 dda_3_312 6.041613073085129e1
 u_3_313 COST 1e0
 u_3_313 dth_3_313 -4.1756906423784735e-5
 u_3_313 dda_3_313 6.041613073085129e1
 u_3_314 COST 1e0
 u_3_314 dth_3_314 -4.1756906423784735e-5
 u_3_314 dda_3_314 6.041613073085129e1
 u_3_315 COST 1e0
 u_3_315 dth_3_315 -4.1756906423784735e-5
 u_3_315 dda_3_315 6.041613073085129e1
 u_3_316 COST 1e0
 u_3_316 dth_3_316 -4.1756906423784735e-5
 u_3_316 dda_3_316 6.041613073085129e1
 u_3_317 COST 1e0
 u_3_317 dth_3_317 -4.1756906423784735e-5
 u_3_317 dda_3_317 6.041613073085129e1
 u_3_318 COST 1e0
 u_3_318 dth_3_318 -4.1756906423784735e-5
 u_3_318 dda_3_318 6.041613073085129e1
 u_3_319 COST 1e0
 u_3_319 dth_3_319 -4.1756906423784735e-5
 u_3_319 dda_3_319 6.041613073085129e1
 u_3_320 COST 1e0
 u_3_320 dth_3_320 -4.1756906423784735e-5
 u_3_320 dda_3_320 6.041613073085129e1
 u_3_321 COST 1e0
 u_3_321 dth_3_321 -4.1756906423784735e-5
 u_3_321 dda_3_321 6.041613073085129e1
 u_3_322 COST 1e0
 u_3_322 dth_3_322 -4.1756906423784735e-5
 u_3_322 dda_3_322 6.041613073085129e1
 u_3_323 COST 1e0
 u_3_323 dth_3_323 -4.1756906423784735e-5
 u_3_323 dda_3_323 6.041613073085129e1
 u_3_324 COST 1e0
 u_3_324 dth_3_324 -4.1756906423784735e-5
 u_3_324 dda_3_324 6.041613073085129e1
 u_3_325 COST 1e0
 u_3_325 dth_3_325 -4.1756906423784735e-5
 u_3_325 dda_3_325 6.041613073085129e1
 u_3_326 COST 1e0
 u_3_326 dth_3_326 -4.1756906423784735e-5
 u_3_326 dda_3_326 6.041613073085129e1
 u_3_327 COST 1e0
 u_3_327 dth_3_327 -4.1756906423784735e-5
 u_3_327 dda_3_327 6.041613073085129e1
 u_3_328 COST 1e0
 u_3_328 dth_3_328 -4.1756906423784735e-5
 u_3_328 dda_3_328 6.041613073085129e1
 u_3_329 COST 1e0
 u_3_329 dth_3_329 -4.1756906423784735e-5
 u_3_329 dda_3_329 6.041613073085129e1
 u_3_330 COST 1e0
 u_3_330 dth_3_330 -4.1756906423784735e-5
 u_3_330 dda_3_330 6.041613073085129e1
 u_3_331 COST 1e0
 u_3_331 dth_3_331 -4.1756906423784735e-5
 u_3_331 dda_3_331 6.041613073085129e1
 u_3_332 COST 1e0
 u_3_332 dth_3_332 -4.1756906423784735e-5
 u_3_332 dda_3_332 6.041613073085129e1
 u_3_333 COST 1e0
 u_3_333 dth_3_333 -4.1756906423784735e-5
 u_3_333 dda_3_333 6.041613073085129e1
 u_3_334 COST 1e0
 u_3_334 dth_3_334 -4.1756906423784735e-5
 u_3_334 dda_3_334 6.041613073085129e1
 u_3_335 COST 1e0
 u_3_335 dth_3_335 -4.1756906423784735e-5
 u_3_335 dda_3_335 6.041613073085129e1
 u_3_336 COST 1e0
 u_3_336 dth_3_336 -4.1756906423784735e-5
 u_3_336 dda_3_336 6.041613073085129e1
 u_3_337 COST 1e0
 u_3_337 dth_3_337 -4.1756906423784735e-5
 u_3_337 dda_3_337 6.041613073085129e1
 u_3_338 COST 1e0
 u_3_338 dth_3_338 -4.1756906423784735e-5
 u_3_338 dda_3_338 6.041613073085129e1
 u_3_339 COST 1e0
 u_3_339 dth_3_339 -4.1756906423784735e-5
 u_3_339 dda_3_339 6.041613073085129e1
 u_3_340 COST 1e0
 u_3_340 dth_3_340 -4.1756906423784735e-5
 u_3_340 dda_3_340 6.041613073085129e1
 u_3_341 COST 1e0
 u_3_341 dth_3_341 -4.1756906423784735e-5
 u_3_341 dda_3_341 6.041613073085129e1
 u_3_342 COST 1e0
 u_3_342 dth_3_342 -4.1756906423784735e-5
 u_3_342 dda_3_342 6.041613073085129e1
 u_3_343 COST 1e0
 u_3_343 dth_3_343 -4.1756906423784735e-5
 u_3_343 dda_3_343 6.041613073085129e1
 u_3_344 COST 1e0
 u_3_344 dth_3_344 -4.1756906423784735e-5
 u_3_344 dda_3_344 6.041613073085129e1
 u_3_345 COST 1e0
 u_3_345 dth_3_345 -4.1756906423784735e-5
 u_3_345 dda_3_345 6.041613073085129e1
 u_3_346 COST 1e0
 u_3_346 dth_3_346 -4.1756906423784735e-5
 u_3_346 dda_3_346 6.041613073085129e1
 u_3_347 COST 1e0
 u_3_347 dth_3_347 -4.1756906423784735e-5
 u_3_347 dda_3_347 6.041613073085129e1
 u_3_348 COST 1e0
 u_3_348 dth_3_348 -4.1756906423784735e-5
 u_3_348 dda_3_348 6.041613073085129e1
 u_3_349 COST 1e0
 u_3_349 dth_3_349 -4.1756906423784735e-5
 u_3_349 dda_3_349 6.041613073085129e1
 u_3_350 COST 1e0
 u_3_350 dth_3_350 -4.1756906423784735e-5
 u_3_350 dda_3_350 6.041613073085129e1
 u_3_351 COST 1e0
 u_3_351 dth_3_351 -4.1756906423784735e-5
 u_3_351 dda_3_351 6.041613073085129e1
 u_3_352 COST 1e0
 u_3_352 dth_3_352 -4.1756906423784735e-5
 u_3_352 dda_3_352 6.041613073085129e1
 u_3_353 COST 1e0
 u_3_353 dth_3_353 -4.1756906423784735e-5
 u_3_353 dda_3_353 6.041613073085129e1
 u_3_354 COST 1e0
 u_3_354 dth_3_354 -4.1756906423784735e-5
 u_3_354 dda_3_354 6.041613073085129e1
 u_3_355 COST 1e0
 u_3_355 dth_3_355 -4.1756906423784735e-5
 u_3_355 dda_3_355 6.041613073085129e1
 u_3_356 COST 1e0
 u_3_356 dth_3_356 -4.1756906423784735e-5
 u_3_356 dda_3_356 6.041613073085129e1
 u_3_357 COST 1e0
 u_3_357 dth_3_357 -4.1756906423784735e-5
 u_3_357 dda_3_357 6.041613073085129e1
 u_3_358 COST 1e0
 u_3_358 dth_3_358 -4.1756906423784735e-5
 u_3_358 dda_3_358 6.041613073085129e1
 u_3_359 COST 1e0
 u_3_359 dth_3_359 -4.1756906423784735e-5
 u_3_359 dda_3_359 6.041613073085129e1
 u_3_360 COST 1e0
 u_3_360 dth_3_360 -4.1756906423784735e-5
 u_3_360 dda_3_360 6.041613073085129e1
 u_3_361 COST 1e0
 u_3_361 dth_3_361 -4.1756906423784735e-5
 u_3_361 dda_3_361 6.041613073085129e1
 u_3_362 COST 1e0
 u_3_362 dth_3_362 -4.1756906423784735e-5
 u_3_362 dda_3_362 6.041613073085129e1
 u_3_363 COST 1e0
 u_3_363 dth_3_363 -4.1756906423784735e-5
 u_3_363 dda_3_363 6.041613073085129e1
 u_3_364 COST 1e0
 u_3_364 dth_3_364 -4.1756906423784735e-5
 u_3_364 dda_3_364 6.041613073085129e1
 u_3_365 COST 1e0
 u_3_365 dth_3_365 -4.1756906423784735e-5
 u_3_365 dda_3_365 6.041613073085129e1
 u_3_366 COST 1e0
 u_3_366 dth_3_366 -4.1756906423784735e-5
 u_3_366 dda_3_366 6.041613073085129e1
 u_3_367 COST 1e0
 u_3_367 dth_3_367 -4.1756906423784735e-5
 u_3_367 dda_3_367 6.041613073085129e1
 u_3_368 COST 1e0
 u_3_368 dth_3_368 -4.1756906423784735e-5
 u_3_368 dda_3_368 6.041613073085129e1
 u_3_369 COST 1e0
 u_3_369 dth_3_369 -4.1756906423784735e-5
 u_3_369 dda_3_369 6.041613073085129e1
 u_3_370 COST 1e0
 u_3_370 dth_3_370 -4.1756906423784735e-5
 u_3_370 dda_3_370 6.041613073085129e1
 u_3_371 COST 1e0
 u_3_371 dth_3_371 -4.1756906423784735e-5
 u_3_371 dda_3_371 6.041613073085129e1
 u_3_372 COST 1e0
 u_3_372 dth_3_372 -4.1756906423784735e-5
 u_3_372 dda_3_372 6.041613073085129e1
 u_3_373 COST 1e0
 u_3_373 dth_3_373 -4.1756906423784735e-5
 u_3_373 dda_3_373 6.041613073085129e1
 u_3_374 COST 1e0
 u_3_374 dth_3_374 -4.1756906423784735e-5
 u_3_374 dda_3_374 6.041613073085129e1
 u_3_375 COST 1e0
 u_3_375 dth_3_375 -4.1756906423784735e-5
 u_3_375 dda_3_375 6.041613073085129e1
 u_3_376 COST 1e0
 u_3_376 dth_3_376 -4.1756906423784735e-5
 u_3_376 dda_3_376 6.041613073085129e1
 u_3_377 COST 1e0
 u_3_377 dth_3_377 -4.1756906423784735e-5
 u_3_377 dda_3_377 6.041613073085129e1
 u_3_378 COST 1e0
 u_3_378 dth_3_378 -4.1756906423784735e-5
 u_3_378 dda_3_378 6.041613073085129e1
 u_3_379 COST 1e0
 u_3_379 dth_3_379 -4.1756906423784735e-5
 u_3_379 dda_3_379 6.041613073085129e1
 u_3_380 COST 1e0
 u_3_380 dth_3_380 -4.1756906423784735e-5
 u_3_380 dda_3_380 6.041613073085129e1
 u_3_381 COST 1e0
 u_3_381 dth_3_381 -4.1756906423784735e-5
 u_3_381 dda_3_381 6.041613073085129e1
 u_3_382 COST 1e0
 u_3_382 dth_3_382 -4.1756906423784735e-5
 u_3_382 dda_3_382 6.041613073085129e1
 u_3_383 COST 1e0
 u_3_383 dth_3_383 -4.1756906423784735e-5
 u_3_383 dda_3_383 6.041613073085129e1
 u_3_384 COST 1e0
 u_3_384 dth_3_384 -4.1756906423784735e-5
 u_3_384 dda_3_384 6.041613073085129e1
 u_3_385 COST 1e0
 u_3_385 dth_3_385 -4.1756906423784735e-5
 u_3_385 dda_3_385 6.041613073085129e1
 u_3_386 COST 1e0
 u_3_386 dth_3_386 -4.1756906423784735e-5
 u_3_386 dda_3_386 6.041613073085129e1
 u_3_387 COST 1e0
 u_3_387 dth_3_387 -4.1756906423784735e-5
 u_3_387 dda_3_387 6.041613073085129e1
 u_3_388 COST 1e0
 u_3_388 dth_3_388 -4.1756906423784735e-5
 u_3_388 dda_3_388 6.041613073085129e1
 u_3_389 COST 1e0
 u_3_389 dth_3_389 -4.1756906423784735e-5
 u_3_389 dda_3_389 6.041613073085129e1
 u_3_390 COST 1e0
 u_3_390 dth_3_390 -4.1756906423784735e-5
 u_3_390 dda_3_390 6.041613073085129e1
 u_3_391 COST 1e0
 u_3_391 dth_3_391 -4.1756906423784735e-5
 u_3_391 dda_3_391 6.041613073085129e1
 u_3_392 COST 1e0
 u_3_392 dth_3_392 -4.1756906423784735e-5
 u_3_392 dda_3_392 6.041613073085129e1
 u_3_393 COST 1e0
 u_3_393 dth_3_393 -4.1756906423784735e-5
 u_3_393 dda_3_393 6.041613073085129e1
 u_3_394 COST 1e0
 u_3_394 dth_3_394 -4.1756906423784735e-5
 u_3_394 dda_3_394 6.041613073085129e1
 u_3_395 COST 1e0
 u_3_395 dth_3_395 -4.1756906423784735e-5
 u_3_395 dda_3_395 6.041613073085129e1
 u_3_396 COST 1e0
 u_3_396 dth_3_396 -4.1756906423784735e-5
 u_3_396 dda_3_396 6.041613073085129e1
 u_3_397 COST 1e0
 u_3_397 dth_3_397 -4.1756906423784735e-5
 u_3_397 dda_3_397 6.041613073085129e1
 u_3_398 COST 1e0
 u_3_398 dth_3_398 -4.1756906423784735e-5
 u_3_398 dda_3_398 6.041613073085129e1
 u_3_399 COST 1e0
 u_3_399 dth_3_399 -4.1756906423784735e-5
 u_3_399 dda_3_399 6.041613073085129e1
 u_3_400 COST 1e0
 u_3_400 dth_3_400 -4.1756906423784735e-5
 u_3_400 dda_3_400 6.041613073085129e1
 u_3_401 COST 1e0
 u_3_401 dth_3_401 -4.1756906423784735e-5
 u_3_401 dda_3_401 6.041613073085129e1
 u_3_402 COST 1e0
 u_3_402 dth_3_402 -4.1756906423784735e-5
 u_3_402 dda_3_402 6.041613073085129e1
 u_3_403 COST 1e0
 u_3_403 dth_3_403 -4.1756906423784735e-5
 u_3_403 dda_3_403 6.041613073085129e1
 u_3_404 COST 1e0
 u_3_404 dth_3_404 -4.1756906423784735e-5
 u_3_404 dda_3_404 6.041613073085129e1
 u_3_405 COST 1e0
 u_3_405 dth_3_405 -4.1756906423784735e-5
 u_3_405 dda_3_405 6.041613073085129e1
 u_3_406 COST 1e0
 u_3_406 dth_3_406 -4.1756906423784735e-5
 u_3_406 dda_3_406 6.041613073085129e1
 u_3_407 COST 1e0
 u_3_407 dth_3_407 -4.1756906423784735e-5
 u_3_407 dda_3_407 6.041613073085129e1
 u_3_408 COST 1e0
 u_3_408 dth_3_408 -4.1756906423784735e-5
 u_3_408 dda_3_408 6.041613073085129e1
 u_3_409 COST 1e0
 u_3_409 dth_3_409 -4.1756906423784735e-5
 u_3_409 dda_3_409 6.041613073085129e1
 u_3_410 COST 1e0
 u_3_410 dth_3_410 -4.1756906423784735e-5
 u_3_410 dda_3_410 6.041613073085129e1
 u_3_411 COST 1e0
 u_3_411 dth_3_411 -4.1756906423784735e-5
 u_3_411 dda_3_411 6.041613073085129e1
 u_3_412 COST 1e0
 u_3_412 dth_3_412 -4.1756906423784735e-5
 u_3_412 dda_3_412 6.041613073085129e1
 u_3_413 COST 1e0
 u_3_413 dth_3_413 -4.1756906423784735e-5
 u_3_413 dda_3_413 6.041613073085129e1
 u_3_414 COST 1e0
 u_3_414 dth_3_414 -4.1756906423784735e-5
 u_3_414 dda_3_414 6.041613073085129e1
 u_3_415 COST 1e0
 u_3_415 dth_3_415 -4.1756906423784735e-5
 u_3_415 dda_3_415 6.041613073085129e1
 u_3_416 COST 1e0
 u_3_416 dth_3_416 -4.1756906423784735e-5
 u_3_416 dda_3_416 6.041613073085129e1
 u_3_417 COST 1e0
 u_3_417 dth_3_417 -4.1756906423784735e-5
 u_3_417 dda_3_417 6.041613073085129e1
 u_3_418 COST 1e0
 u_3_418 dth_3_418 -4.1756906423784735e-5
 u_3_418 dda_3_418 6.041613073085129e1
 u_3_419 COST 1e0
 u_3_419 dth_3_419 -4.1756906423784735e-5
 u_3_419 dda_3_419 6.041613073085129e1
 u_3_420 COST 1e0
 u_3_420 dth_3_420 -4.1756906423784735e-5
 u_3_420 dda_3_420 6.041613073085129e1
 u_3_421 COST 1e0
 u_3_421 dth_3_421 -4.1756906423784735e-5
 u_3_421 dda_3_421 6.041613073085129e1
 u_3_422 COST 1e0
 u_3_422 dth_3_422 -4.1756906423784735e-5
 u_3_422 dda_3_422 6.041613073085129e1
 u_3_423 COST 1e0
 u_3_423 dth_3_423 -4.1756906423784735e-5
 u_3_423 dda_3_423 6.041613073085129e1
 u_3_424 COST 1e0
 u_3_424 dth_3_424 -4.1756906423784735e-5
 u_3_424 dda_3_424 6.041613073085129e1
 u_3_425 COST 1e0
 u_3_425 dth_3_425 -4.1756906423784735e-5
 u_3_425 dda_3_425 6.041613073085129e1
 u_3_426 COST 1e0
 u_3_426 dth_3_426 -4.1756906423784735e-5
 u_3_426 dda_3_426 6.041613073085129e1
 u_3_427 COST 1e0
 u_3_427 dth_3_427 -4.1756906423784735e-5
 u_3_427 dda_3_427 6.041613073085129e1
 u_3_428 COST 1e0
 u_3_428 dth_3_428 -4.1756906423784735e-5
 u_3_428 dda_3_428 6.041613073085129e1
 u_3_429 COST 1e0
 u_3_429 dth_3_429 -4.1756906423784735e-5
 u_3_429 dda_3_429 6.041613073085129e1
 u_3_430 COST 1e0
 u_3_430 dth_3_430 -4.1756906423784735e-5
 u_3_430 dda_3_430 6.041613073085129e1
 u_3_431 COST 1e0
 u_3_431 dth_3_431 -4.1756906423784735e-5
 u_3_431 dda_3_431 6.041613073085129e1
 u_3_432 COST 1e0
 u_3_432 dth_3_432 -4.1756906423784735e-5
 u_3_432 dda_3_432 6.041613073085129e1
 u_3_433 COST 1e0
 u_3_433 dth_3_433 -4.1756906423784735e-5
 u_3_433 dda_3_433 6.041613073085129e1
 u_3_434 COST 1e0
 u_3_434 dth_3_434 -4.1756906423784735e-5
 u_3_434 dda_3_434 6.041613073085129e1
 u_3_435 COST 1e0
 u_3_435 dth_3_435 -4.1756906423784735e-5
 u_3_435 dda_3_435 6.041613073085129e1
 u_3_436 COST 1e0
 u_3_436 dth_3_436 -4.1756906423784735e-5
 u_3_436 dda_3_436 6.041613073085129e1
 u_3_437 COST 1e0
 u_3_437 dth_3_437 -4.1756906423784735e-5
 u_3_437 dda_3_437 6.041613073085129e1
 u_3_438 COST 1e0
 u_3_438 dth_3_438 -4.1756906423784735e-5
 u_3_438 dda_3_438 6.041613073085129e1
 u_3_439 COST 1e0
 u_3_439 dth_3_439 -4.1756906423784735e-5
 u_3_439 dda_3_439 6.041613073085129e1
 u_3_440 COST 1e0
 u_3_440 dth_3_440 -4.1756906423784735e-5
 u_3_440 dda_3_440 6.041613073085129e1
 u_3_441 COST 1e0
 u_3_441 dth_3_441 -4.1756906423784735e-5
 u_3_441 dda_3_441 6.041613073085129e1
 u_3_442 COST 1e0
 u_3_442 dth_3_442 -4.1756906423784735e-5
 u_3_442 dda_3_442 6.041613073085129e1
 u_3_443 COST 1e0
 u_3_443 dth_3_443 -4.1756906423784735e-5
 u_3_443 dda_3_443 6.041613073085129e1
 u_3_444 COST 1e0
 u_3_444 dth_3_444 -4.1756906423784735e-5
 u_3_444 dda_3_444 6.041613073085129e1
 u_3_445 COST 1e0
 u_3_445 dth_3_445 -4.1756906423784735e-5
 u_3_445 dda_3_445 6.041613073085129e1
 u_3_446 COST 1e0
 u_3_446 dth_3_446 -4.1756906423784735e-5
 u_3_446 dda_3_446 6.041613073085129e1
 u_3_447 COST 1e0
 u_3_447 dth_3_447 -4.1756906423784735e-5
 u_3_447 dda_3_447 6.041613073085129e1
 u_3_448 COST 1e0
 u_3_448 dth_3_448 -4.1756906423784735e-5
 u_3_448 dda_3_448 6.041613073085129e1
 u_3_449 COST 1e0
 u_3_449 dth_3_449 -4.1756906423784735e-5
 u_3_449 dda_3_449 6.041613073085129e1
 u_3_450 COST 1e0
 u_3_450 dth_3_450 -4.1756906423784735e-5
 u_3_450 dda_3_450 6.041613073085129e1
 u_3_451 COST 1e0
 u_3_451 dth_3_451 -4.1756906423784735e-5
 u_3_451 dda_3_451 6.041613073085129e1
 u_3_452 COST 1e0
 u_3_452 dth_3_452 -4.1756906423784735e-5
 u_3_452 dda_3_452 6.041613073085129e1
 u_3_453 COST 1e0
 u_3_453 dth_3_453 -4.1756906423784735e-5
 u_3_453 dda_3_453 6.041613073085129e1
 u_3_454 COST 1e0
 u_3_454 dth_3_454 -4.1756906423784735e-5
 u_3_454 dda_3_454 6.041613073085129e1
 u_3_455 COST 1e0
 u_3_455 dth_3_455 -4.1756906423784735e-5
 u_3_455 dda_3_455 6.041613073085129e1
 u_3_456 COST 1e0
 u_3_456 dth_3_456 -4.1756906423784735e-5
 u_3_456 dda_3_456 6.041613073085129e1
 u_3_457 COST 1e0
 u_3_457 dth_3_457 -4.1756906423784735e-5
 u_3_457 dda_3_457 6.041613073085129e1
 u_3_458 COST 1e0
 u_3_458 dth_3_458 -4.1756906423784735e-5
 u_3_458 dda_3_458 6.041613073085129e1
 u_3_459 COST 1e0
 u_3_459 dth_3_459 -4.1756906423784735e-5
 u_3_459 dda_3_459 6.041613073085129e1
 u_3_460 COST 1e0
 u_3_460 dth_3_460 -4.1756906423784735e-5
 u_3_460 dda_3_460 6.041613073085129e1
 u_3_461 COST 1e0
 u_3_461 dth_3_461 -4.1756906423784735e-5
 u_3_461 dda_3_461 6.041613073085129e1
 u_3_462 COST 1e0
 u_3_462 dth_3_462 -4.1756906423784735e-5
 u_3_462 dda_3_462 6.041613073085129e1
 u_3_463 COST 1e0
 u_3_463 dth_3_463 -4.1756906423784735e-5
 u_3_463 dda_3_463 6.041613073085129e1
 u_3_464 COST 1e0
 u_3_464 dth_3_464 -4.1756906423784735e-5
 u_3_464 dda_3_464 6.041613073085129e1
 u_3_465 COST 1e0
 u_3_465 dth_3_465 -4.1756906423784735e-5
 u_3_465 dda_3_465 6.041613073085129e1
 u_3_466 COST 1e0
 u_3_466 dth_3_466 -4.1756906423784735e-5
 u_3_466 dda_3_466 6.041613073085129e1
 u_3_467 COST 1e0
 u_3_467 dth_3_467 -4.1756906423784735e-5
 u_3_467 dda_3_467 6.041613073085129e1
 u_3_468 COST 1e0
 u_3_468 dth_3_468 -4.1756906423784735e-5
 u_3_468 dda_3_468 6.041613073085129e1
 u_3_469 COST 1e0
 u_3_469 dth_3_469 -4.1756906423784735e-5
 u_3_469 dda_3_469 6.041613073085129e1
 u_3_470 COST 1e0
 u_3_470 dth_3_470 -4.1756906423784735e-5
 u_3_470 dda_3_470 6.041613073085129e1
 u_3_471 COST 1e0
 u_3_471 dth_3_471 -4.1756906423784735e-5
 u_3_471 dda_3_471 6.041613073085129e1
 u_3_472 COST 1e0
 u_3_472 dth_3_472 -4.1756906423784735e-5
 u_3_472 dda_3_472 6.041613073085129e1
 u_3_473 COST 1e0
 u_3_473 dth_3_473 -4.1756906423784735e-5
 u_3_473 dda_3_473 6.041613073085129e1
 u_3_474 COST 1e0
 u_3_474 dth_3_474 -4.1756906423784735e-5
 u_3_474 dda_3_474 6.041613073085129e1
 u_3_475 COST 1e0
 u_3_475 dth_3_475 -4.1756906423784735e-5
 u_3_475 dda_3_475 6.041613073085129e1
 u_3_476 COST 1e0
 u_3_476 dth_3_476 -4.1756906423784735e-5
 u_3_476 dda_3_476 6.041613073085129e1
 u_3_477 COST 1e0
 u_3_477 dth_3_477 -4.1756906423784735e-5
 u_3_477 dda_3_477 6.041613073085129e1
 u_3_478 COST 1e0
 u_3_478 dth_3_478 -4.1756906423784735e-5
 u_3_478 dda_3_478 6.041613073085129e1
 u_3_479 COST 1e0
 u_3_479 dth_3_479 -4.1756906423784735e-5
 u_3_479 dda_3_479 6.041613073085129e1
 u_3_480 COST 1e0
 u_3_480 dth_3_480 -4.1756906423784735e-5
 u_3_480 dda_3_480 6.041613073085129e1
 u_3_481 COST 1e0
 u_3_481 dth_3_481 -4.1756906423784735e-5
 u_3_481 dda_3_481 6.041613073085129e1
 u_3_482 COST 1e0
 u_3_482 dth_3_482 -4.1756906423784735e-5
 u_3_482 dda_3_482 6.041613073085129e1
 u_3_483 COST 1e0
 u_3_483 dth_3_483 -4.1756906423784735e-5
 u_3_483 dda_3_483 6.041613073085129e1
 u_3_484 COST 1e0
 u_3_484 dth_3_484 -4.1756906423784735e-5
 u_3_484 dda_3_484 6.041613073085129e1
 u_3_485 COST 1e0
 u_3_485 dth_3_485 -4.1756906423784735e-5
 u_3_485 dda_3_485 6.041613073085129e1
 u_3_486 COST 1e0
 u_3_486 dth_3_486 -4.1756906423784735e-5
 u_3_486 dda_3_486 6.041613073085129e1
 u_3_487 COST 1e0
 u_3_487 dth_3_487 -4.1756906423784735e-5
 u_3_487 dda_3_487 6.041613073085129e1
 u_3_488 COST 1e0
 u_3_488 dth_3_488 -4.1756906423784735e-5
 u_3_488 dda_3_488 6.041613073085129e1
 u_3_489 COST 1e0
 u_3_489 dth_3_489 -4.1756906423784735e-5
 u_3_489 dda_3_489 6.041613073085129e1
 u_3_490 COST 1e0
 u_3_490 dth_3_490 -4.1756906423784735e-5
 u_3_490 dda_3_490 6.041613073085129e1
 u_3_491 COST 1e0
 u_3_491 dth_3_491 -4.1756906423784735e-5
 u_3_491 dda_3_491 6.041613073085129e1
 u_3_492 COST 1e0
 u_3_492 dth_3_492 -4.1756906423784735e-5
 u_3_492 dda_3_492 6.041613073085129e1
 u_3_493 COST 1e0
 u_3_493 dth_3_493 -4.1756906423784735e-5
 u_3_493 dda_3_493 6.041613073085129e1
 u_3_494 COST 1e0
 u_3_494 dth_3_494 -4.1756906423784735e-5
 u_3_494 dda_3_494 6.041613073085129e1
 u_3_495 COST 1e0
 u_3_495 dth_3_495 -4.1756906423784735e-5
 u_3_495 dda_3_495 6.041613073085129e1
 u_3_496 COST 1e0
 u_3_496 dth_3_496 -4.1756906423784735e-5
 u_3_496 dda_3_496 6.041613073085129e1
 u_3_497 COST 1e0
 u_3_497 dth_3_497 -4.1756906423784735e-5
 u_3_497 dda_3_497 6.041613073085129e1
 u_3_498 COST 1e0
 u_3_498 dth_3_498 -4.1756906423784735e-5
 u_3_498 dda_3_498 6.041613073085129e1
 u_3_499 COST 1e0
 u_3_499 dth_3_499 -4.1756906423784735e-5
 u_3_499 dda_3_499 6.041613073085129e1
 u_3_500 COST 1e0
 u_3_500 dth_3_500 -4.1756906423784735e-5
 u_3_500 dda_3_500 6.041613073085129e1
 u_3_501 COST 1e0
 u_3_501 dth_3_501 -4.1756906423784735e-5
 u_3_501 dda_3_501 6.041613073085129e1
 u_3_502 COST 1e0
 u_3_502 dth_3_502 -4.1756906423784735e-5
 u_3_502 dda_3_502 6.041613073085129e1
 u_3_503 COST 1e0
 u_3_503 dth_3_503 -4.1756906423784735e-5
 u_3_503 dda_3_503 6.041613073085129e1
 u_3_504 COST 1e0
 u_3_504 dth_3_504 -4.1756906423784735e-5
 u_3_504 dda_3_504 6.041613073085129e1
 u_3_505 COST 1e0
 u_3_505 dth_3_505 -4.1756906423784735e-5
 u_3_505 dda_3_505 6.041613073085129e1
 u_3_506 COST 1e0
 u_3_506 dth_3_506 -4.1756906423784735e-5
 u_3_506 dda_3_506 6.041613073085129e1
 u_3_507 COST 1e0
 u_3_507 dth_3_507 -4.1756906423784735e-5
 u_3_507 dda_3_507 6.041613073085129e1
 u_3_508 COST 1e0
 u_3_508 dth_3_508 -4.1756906423784735e-5
 u_3_508 dda_3_508 6.041613073085129e1
 u_3_509 COST 1e0
 u_3_509 dth_3_509 -4.1756906423784735e-5
 u_3_509 dda_3_509 6.041613073085129e1
 u_3_510 COST 1e0
 u_3_510 dth_3_510 -4.1756906423784735e-5
 u_3_510 dda_3_510 6.041613073085129e1
 u_3_511 COST 1e0
 u_3_511 dth_3_511 -4.1756906423784735e-5
 u_3_511 dda_3_511 6.041613073085129e1
 u_3_512 COST 1e0
 u_3_512 dth_3_512 -4.1756906423784735e-5
 u_3_512 dda_3_512 6.041613073085129e1
 u_3_513 COST 1e0
 u_3_513 dth_3_513 -4.1756906423784735e-5
 u_3_513 dda_3_513 6.041613073085129e1
 u_3_514 COST 1e0
 u_3_514 dth_3_514 -4.1756906423784735e-5
 u_3_514 dda_3_514 6.041613073085129e1
 u_3_515 COST 1e0
 u_3_515 dth_3_515 -4.1756906423784735e-5
 u_3_515 dda_3_515 6.041613073085129e1
 u_3_516 COST 1e0
 u_3_516 dth_3_516 -4.1756906423784735e-5
 u_3_516 dda_3_516 6.041613073085129e1
 u_3_517 COST 1e0
 u_3_517 dth_3_517 -4.1756906423784735e-5
 u_3_517 dda_3_517 6.041613073085129e1
 u_3_518 COST 1e0
 u_3_518 dth_3_518 -4.1756906423784735e-5
 u_3_518 dda_3_518 6.041613073085129e1
 u_3_519 COST 1e0
 u_3_519 dth_3_519 -4.1756906423784735e-5
 u_3_519 dda_3_519 6.041613073085129e1
 u_3_520 COST 1e0
 u_3_520 dth_3_520 -4.1756906423784735e-5
 u_3_520 dda_3_520 6.041613073085129e1
 u_3_521 COST 1e0
 u_3_521 dth_3_521 -4.1756906423784735e-5
 u_3_521 dda_3_521 6.041613073085129e1
 u_3_522 COST 1e0
 u_3_522 dth_3_522 -4.1756906423784735e-5
 u_3_522 dda_3_522 6.041613073085129e1
 u_3_523 COST 1e0
 u_3_523 dth_3_523 -4.1756906423784735e-5
 u_3_523 dda_3_523 6.041613073085129e1
 u_3_524 COST 1e0
 u_3_524 dth_3_524 -4.1756906423784735e-5
 u_3_524 dda_3_524 6.041613073085129e1
 u_3_525 COST 1e0
 u_3_525 dth_3_525 -4.1756906423784735e-5
 u_3_525 dda_3_525 6.041613073085129e1
 u_3_526 COST 1e0
 u_3_526 dth_3_526 -4.1756906423784735e-5
 u_3_526 dda_3_526 6.041613073085129e1
 u_3_527 COST 1e0
 u_3_527 dth_3_527 -4.1756906423784735e-5
 u_3_527 dda_3_527 6.041613073085129e1
 u_3_528 COST 1e0
 u_3_528 dth_3_528 -4.1756906423784735e-5
 u_3_528 dda_3_528 6.041613073085129e1
 u_3_529 COST 1e0
 u_3_529 dth_3_529 -4.1756906423784735e-5
 u_3_529 dda_3_529 6.041613073085129e1
 u_3_530 COST 1e0
 u_3_530 dth_3_530 -4.1756906423784735e-5
 u_3_530 dda_3_530 6.041613073085129e1
 u_3_531 COST 1e0
 u_3_531 dth_3_531 -4.1756906423784735e-5
 u_3_531 dda_3_531 6.041613073085129e1
 u_3_532 COST 1e0
 u_3_532 dth_3_532 -4.1756906423784735e-5
 u_3_532 dda_3_532 6.041613073085129e1
 u_3_533 COST 1e0
 u_3_533 dth_3_533 -4.1756906423784735e-5
 u_3_533 dda_3_533 6.041613073085129e1
 u_3_534 COST 1e0
 u_3_534 dth_3_534 -4.1756906423784735e-5
 u_3_534 dda_3_534 6.041613073085129e1
 u_3_535 COST 1e0
 u_3_535 dth_3_535 -4.1756906423784735e-5
 u_3_535 dda_3_535 6.041613073085129e1
 u_3_536 COST 1e0
 u_3_536 dth_3_536 -4.1756906423784735e-5
 u_3_536 dda_3_536 6.041613073085129e1
 u_3_537 COST 1e0
 u_3_537 dth_3_537 -4.1756906423784735e-5
 u_3_537 dda_3_537 6.041613073085129e1
 u_3_538 COST 1e0
 u_3_538 dth_3_538 -4.1756906423784735e-5
 u_3_538 dda_3_538 6.041613073085129e1
 u_3_539 COST 1e0
 u_3_539 dth_3_539 -4.1756906423784735e-5
 u_3_539 dda_3_539 6.041613073085129e1
 u_3_540 COST 1e0
 u_3_540 dth_3_540 -4.1756906423784735e-5
 u_3_540 dda_3_540 6.041613073085129e1
 u_3_541 COST 1e0
 u_3_541 dth_3_541 -4.1756906423784735e-5
 u_3_541 dda_3_541 6.041613073085129e1
 u_3_542 COST 1e0
 u_3_542 dth_3_542 -4.1756906423784735e-5
 u_3_542 dda_3_542 6.041613073085129e1
 u_3_543 COST 1e0
 u_3_543 dth_3_543 -4.1756906423784735e-5
 u_3_543 dda_3_543 6.041613073085129e1
 u_3_544 COST 1e0
 u_3_544 dth_3_544 -4.1756906423784735e-5
 u_3_544 dda_3_544 6.041613073085129e1
 u_3_545 COST 1e0
 u_3_545 dth_3_545 -4.1756906423784735e-5
 u_3_545 dda_3_545 6.041613073085129e1
 u_3_546 COST 1e0
 u_3_546 dth_3_546 -4.1756906423784735e-5
 u_3_546 dda_3_546 6.041613073085129e1
 u_3_547 COST 1e0
 u_3_547 dth_3_547 -4.1756906423784735e-5
 u_3_547 dda_3_547 6.041613073085129e1
 u_3_548 COST 1e0
 u_3_548 dth_3_548 -4.1756906423784735e-5
 u_3_548 dda_3_548 6.041613073085129e1
 u_3_549 COST 1e0
 u_3_549 dth_3_549 -4.1756906423784735e-5
 u_3_549 dda_3_549 6.041613073085129e1
 u_3_550 COST 1e0
 u_3_550 dth_3_550 -4.1756906423784735e-5
 u_3_550 dda_3_550 6.041613073085129e1
 u_3_551 COST 1e0
 u_3_551 dth_3_551 -4.1756906423784735e-5
 u_3_551 dda_3_551 6.041613073085129e1
 u_3_552 COST 1e0
 u_3_552 dth_3_552 -4.1756906423784735e-5
 u_3_552 dda_3_552 6.041613073085129e1
 u_3_553 COST 1e0
 u_3_553 dth_3_553 -4.1756906423784735e-5
 u_3_553 dda_3_553 6.041613073085129e1
 u_3_554 COST 1e0
 u_3_554 dth_3_554 -4.1756906423784735e-5
 u_3_554 dda_3_554 6.041613073085129e1
 u_3_555 COST 1e0
 u_3_555 dth_3_555 -4.1756906423784735e-5
 u_3_555 dda_3_555 6.041613073085129e1
 u_3_556 COST 1e0
 u_3_556 dth_3_556 -4.1756906423784735e-5
 u_3_556 dda_3_556 6.041613073085129e1
 u_3_557 COST 1e0
 u_3_557 dth_3_557 -4.1756906423784735e-5
 u_3_557 dda_3_557 6.041613073085129e1
 u_3_558 COST 1e0
 u_3_558 dth_3_558 -4.1756906423784735e-5
 u_3_558 dda_3_558 6.041613073085129e1
 u_3_559 COST 1e0
 u_3_559 dth_3_559 -4.1756906423784735e-5
 u_3_559 dda_3_559 6.041613073085129e1
 u_3_560 COST 1e0
 u_3_560 dth_3_560 -4.1756906423784735e-5
 u_3_560 dda_3_560 6.041613073085129e1
 u_3_561 COST 1e0
 u_3_561 dth_3_561 -4.1756906423784735e-5
 u_3_561 dda_3_561 6.041613073085129e1
 u_3_562 COST 1e0
 u_3_562 dth_3_562 -4.1756906423784735e-5
 u_3_562 dda_3_562 6.041613073085129e1
 u_3_563 COST 1e0
 u_3_563 dth_3_563 -4.1756906423784735e-5
 u_3_563 dda_3_563 6.041613073085129e1
 u_3_564 COST 1e0
 u_3_564 dth_3_564 -4.1756906423784735e-5
 u_3_564 dda_3_564 6.041613073085129e1
 u_3_565 COST 1e0
 u_3_565 dth_3_565 -4.1756906423784735e-5
 u_3_565 dda_3_565 6.041613073085129e1
 u_3_566 COST 1e0
 u_3_566 dth_3_566 -4.1756906423784735e-5
 u_3_566 dda_3_566 6.041613073085129e1
 u_3_567 COST 1e0
 u_3_567 dth_3_567 -4.1756906423784735e-5
 u_3_567 dda_3_567 6.041613073085129e1
 u_3_568 COST 1e0
 u_3_568 dth_3_568 -4.1756906423784735e-5
 u_3_568 dda_3_568 6.041613073085129e1
 u_3_569 COST 1e0
 u_3_569 dth_3_569 -4.1756906423784735e-5
 u_3_569 dda_3_569 6.041613073085129e1
 u_3_570 COST 1e0
 u_3_570 dth_3_570 -4.1756906423784735e-5
 u_3_570 dda_3_570 6.041613073085129e1
 u_3_571 COST 1e0
 u_3_571 dth_3_571 -4.1756906423784735e-5
 u_3_571 dda_3_571 6.041613073085129e1
 u_3_572 COST 1e0
 u_3_572 dth_3_572 -4.1756906423784735e-5
 u_3_572 dda_3_572 6.041613073085129e1
 u_3_573 COST 1e0
 u_3_573 dth_3_573 -4.1756906423784735e-5
 u_3_573 dda_3_573 6.041613073085129e1
 u_3_574 COST 1e0
 u_3_574 dth_3_574 -4.1756906423784735e-5
 u_3_574 dda_3_574 6.041613073085129e1
 u_3_575 COST 1e0
 u_3_575 dth_3_575 -4.1756906423784735e-5
 u_3_575 dda_3_575 6.041613073085129e1
 u_3_576 COST 1e0
 u_3_576 dth_3_576 -4.1756906423784735e-5
 u_3_576 dda_3_576 6.041613073085129e1
 u_3_577 COST 1e0
 u_3_577 dth_3_577 -4.1756906423784735e-5
 u_3_577 dda_3_577 6.041613073085129e1
 u_3_578 COST 1e0
 u_3_578 dth_3_578 -4.1756906423784735e-5
 u_3_578 dda_3_578 6.041613073085129e1
 u_3_579 COST 1e0
 u_3_579 dth_3_579 -4.1756906423784735e-5
 u_3_579 dda_3_579 6.041613073085129e1
 u_3_580 COST 1e0
 u_3_580 dth_3_580 -4.1756906423784735e-5
 u_3_580 dda_3_580 6.041613073085129e1
 u_3_581 COST 1e0
 u_3_581 dth_3_581 -4.1756906423784735e-5
 u_3_581 dda_3_581 6.041613073085129e1
 u_3_582 COST 1e0
 u_3_582 dth_3_582 -4.1756906423784735e-5
 u_3_582 dda_3_582 6.041613073085129e1
 u_3_583 COST 1e0
 u_3_583 dth_3_583 -4.1756906423784735e-5
 u_3_583 dda_3_583 6.041613073085129e1
 u_3_584 COST 1e0
 u_3_584 dth_3_584 -4.1756906423784735e-5
 u_3_584 dda_3_584 6.041613073085129e1
 u_3_585 COST 1e0
 u_3_585 dth_3_585 -4.1756906423784735e-5
 u_3_585 dda_3_585 6.041613073085129e1
 u_3_586 COST 1e0
 u_3_586 dth_3_586 -4.1756906423784735e-5
 u_3_586 dda_3_586 6.041613073085129e1
 u_3_587 COST 1e0
 u_3_587 dth_3_587 -4.1756906423784735e-5
 u_3_587 dda_3_587 6.041613073085129e1
 u_3_588 COST 1e0
 u_3_588 dth_3_588 -4.1756906423784735e-5
 u_3_588 dda_3_588 6.041613073085129e1
 u_3_589 COST 1e0
 u_3_589 dth_3_589 -4.1756906423784735e-5
 u_3_589 dda_3_589 6.041613073085129e1
 u_3_590 COST 1e0
 u_3_590 dth_3_590 -4.1756906423784735e-5
 u_3_590 dda_3_590 6.041613073085129e1
 u_3_591 COST 1e0
 u_3_591 dth_3_591 -4.1756906423784735e-5
 u_3_591 dda_3_591 6.041613073085129e1
 u_3_592 COST 1e0
 u_3_592 dth_3_592 -4.1756906423784735e-5
 u_3_592 dda_3_592 6.041613073085129e1
 u_3_593 COST 1e0
 u_3_593 dth_3_593 -4.1756906423784735e-5
 u_3_593 dda_3_593 6.041613073085129e1
 u_3_594 COST 1e0
 u_3_594 dth_3_594 -4.1756906423784735e-5
 u_3_594 dda_3_594 6.041613073085129e1
 u_3_595 COST 1e0
 u_3_595 dth_3_595 -4.1756906423784735e-5
 u_3_595 dda_3_595 6.041613073085129e1
 u_3_596 COST 1e0
 u_3_596 dth_3_596 -4.1756906423784735e-5
 u_3_596 dda_3_596 6.041613073085129e1
 u_3_597 COST 1e0
 u_3_597 dth_3_597 -4.1756906423784735e-5
 u_3_597 dda_3_597 6.041613073085129e1
 u_3_598 COST 1e0
 u_3_598 dth_3_598 -4.1756906423784735e-5
 u_3_598 dda_3_598 6.041613073085129e1
 u_3_599 COST 1e0
 u_3_599 dth_3_599 -4.1756906423784735e-5
 u_3_599 dda_3_599 6.041613073085129e1
 u_3_600 COST 1e0
 u_3_600 dth_3_600 -4.1756906423784735e-5
 u_3_600 dda_3_600 6.041613073085129e1
 u_3_601 COST 1e0
 u_3_601 dth_3_601 -4.1756906423784735e-5
 u_3_601 dda_3_601 6.041613073085129e1
 u_3_602 COST 1e0
 u_3_602 dth_3_602 -4.1756906423784735e-5
 u_3_602 dda_3_602 6.041613073085129e1
 u_3_603 COST 1e0
 u_3_603 dth_3_603 -4.1756906423784735e-5
 u_3_603 dda_3_603 6.041613073085129e1
 u_3_604 COST 1e0
 u_3_604 dth_3_604 -4.1756906423784735e-5
 u_3_604 dda_3_604 6.041613073085129e1
 u_3_605 COST 1e0
 u_3_605 dth_3_605 -4.1756906423784735e-5
 u_3_605 dda_3_605 6.041613073085129e1
 u_3_606 COST 1e0
 u_3_606 dth_3_606 -4.1756906423784735e-5
 u_3_606 dda_3_606 6.041613073085129e1
 u_3_607 COST 1e0
 u_3_607 dth_3_607 -4.1756906423784735e-5
 u_3_607 dda_3_607 6.041613073085129e1
 u_3_608 COST 1e0
 u_3_608 dth_3_608 -4.1756906423784735e-5
 u_3_608 dda_3_608 6.041613073085129e1
 u_3_609 COST 1e0
 u_3_609 dth_3_609 -4.1756906423784735e-5
 u_3_609 dda_3_609 6.041613073085129e1
 u_3_610 COST 1e0
 u_3_610 dth_3_610 -4.1756906423784735e-5
 u_3_610 dda_3_610 6.041613073085129e1
 u_3_611 COST 1e0
 u_3_611 dth_3_611 -4.1756906423784735e-5
 u_3_611 dda_3_611 6.041613073085129e1
 u_3_612 COST 1e0
 u_3_612 dth_3_612 -4.1756906423784735e-5
 u_3_612 dda_3_612 6.041613073085129e1
 u_3_613 COST 1e0
 u_3_613 dth_3_613 -4.1756906423784735e-5
 u_3_613 dda_3_613 6.041613073085129e1
 u_3_614 COST 1e0
 u_3_614 dth_3_614 -4.1756906423784735e-5
 u_3_614 dda_3_614 6.041613073085129e1
 u_3_615 COST 1e0
 u_3_615 dth_3_615 -4.1756906423784735e-5
 u_3_615 dda_3_615 6.041613073085129e1
 u_3_616 COST 1e0
 u_3_616 dth_3_616 -4.1756906423784735e-5
 u_3_616 dda_3_616 6.041613073085129e1
 u_3_617 COST 1e0
 u_3_617 dth_3_617 -4.1756906423784735e-5
 u_3_617 dda_3_617 6.041613073085129e1
 u_3_618 COST 1e0
 u_3_618 dth_3_618 -4.1756906423784735e-5
 u_3_618 dda_3_618 6.041613073085129e1
 u_3_619 COST 1e0
 u_3_619 dth_3_619 -4.1756906423784735e-5
 u_3_619 dda_3_619 6.041613073085129e1
 u_3_620 COST 1e0
 u_3_620 dth_3_620 -4.1756906423784735e-5
 u_3_620 dda_3_620 6.041613073085129e1
 u_3_621 COST 1e0
 u_3_621 dth_3_621 -4.1756906423784735e-5
 u_3_621 dda_3_621 6.041613073085129e1
 u_3_622 COST 1e0
 u_3_622 dth_3_622 -4.1756906423784735e-5
 u_3_622 dda_3_622 6.041613073085129e1
 u_3_623 COST 1e0
 u_3_623 dth_3_623 -4.1756906423784735e-5
 u_3_623 dda_3_623 6.041613073085129e1
 u_3_624 COST 1e0
 u_3_624 dth_3_624 -4.1756906423784735e-5
 u_3_624 dda_3_624 6.041613073085129e1
 u_3_625 COST 1e0
 u_3_625 dth_3_625 -4.1756906423784735e-5
 u_3_625 dda_3_625 6.041613073085129e1
 u_3_626 COST 1e0
 u_3_626 dth_3_626 -4.1756906423784735e-5
 u_3_626 dda_3_626 6.041613073085129e1
 u_3_627 COST 1e0
 u_3_627 dth_3_627 -4.1756906423784735e-5
 u_3_627 dda_3_627 6.041613073085129e1
 u_3_628 COST 1e0
 u_3_628 dth_3_628 -4.1756906423784735e-5
 u_3_628 dda_3_628 6.041613073085129e1
 u_3_629 COST 1e0
 u_3_629 dth_3_629 -4.1756906423784735e-5
 u_3_629 dda_3_629 6.041613073085129e1
 u_3_630 COST 1e0
 u_3_630 dth_3_630 -4.1756906423784735e-5
 u_3_630 dda_3_630 6.041613073085129e1
 u_3_631 COST 1e0
 u_3_631 dth_3_631 -4.1756906423784735e-5
 u_3_631 dda_3_631 6.041613073085129e1
 u_3_632 COST 1e0
 u_3_632 dth_3_632 -4.1756906423784735e-5
 u_3_632 dda_3_632 6.041613073085129e1
 u_3_633 COST 1e0
 u_3_633 dth_3_633 -4.1756906423784735e-5
 u_3_633 dda_3_633 6.041613073085129e1
 u_3_634 COST 1e0
 u_3_634 dth_3_634 -4.1756906423784735e-5
 u_3_634 dda_3_634 6.041613073085129e1
 u_3_635 COST 1e0
 u_3_635 dth_3_635 -4.1756906423784735e-5
 u_3_635 dda_3_635 6.041613073085129e1
 u_3_636 COST 1e0
 u_3_636 dth_3_636 -4.1756906423784735e-5
 u_3_636 dda_3_636 6.041613073085129e1
 u_3_637 COST 1e0
 u_3_637 dth_3_637 -4.1756906423784735e-5
 u_3_637 dda_3_637 6.041613073085129e1
 u_3_638 COST 1e0
 u_3_638 dth_3_638 -4.1756906423784735e-5
 u_3_638 dda_3_638 6.041613073085129e1
 u_3_639 COST 1e0
 u_3_639 dth_3_639 -4.1756906423784735e-5
 u_3_639 dda_3_639 6.041613073085129e1
 u_3_640 COST 1e0
 u_3_640 dth_3_640 -4.1756906423784735e-5
 u_3_640 dda_3_640 6.041613073085129e1
 u_3_641 COST 1e0
 u_3_641 dth_3_641 -4.1756906423784735e-5
 u_3_641 dda_3_641 6.041613073085129e1
 u_3_642 COST 1e0
 u_3_642 dth_3_642 -4.1756906423784735e-5
 u_3_642 dda_3_642 6.041613073085129e1
 u_3_643 COST 1e0
 u_3_643 dth_3_643 -4.1756906423784735e-5
 u_3_643 dda_3_643 6.041613073085129e1
 u_3_644 COST 1e0
 u_3_644 dth_3_644 -4.1756906423784735e-5
 u_3_644 dda_3_644 6.041613073085129e1
 u_3_645 COST 1e0
 u_3_645 dth_3_645 -4.1756906423784735e-5
 u_3_645 dda_3_645 6.041613073085129e1
 u_3_646 COST 1e0
 u_3_646 dth_3_646 -4.1756906423784735e-5
 u_3_646 dda_3_646 6.041613073085129e1
 u_3_647 COST 1e0
 u_3_647 dth_3_647 -4.1756906423784735e-5
 u_3_647 dda_3_647 6.041613073085129e1
 u_3_648 COST 1e0
 u_3_648 dth_3_648 -4.1756906423784735e-5
 u_3_648 dda_3_648 6.041613073085129e1
 u_3_649 COST 1e0
 u_3_649 dth_3_649 -4.1756906423784735e-5
 u_3_649 dda_3_649 6.041613073085129e1
 u_3_650 COST 1e0
 u_3_650 dth_3_650 -4.1756906423784735e-5
 u_3_650 dda_3_650 6.041613073085129e1
 u_3_651 COST 1e0
 u_3_651 dth_3_651 -4.1756906423784735e-5
 u_3_651 dda_3_651 6.041613073085129e1
 u_3_652 COST 1e0
 u_3_652 dth_3_652 -4.1756906423784735e-5
 u_3_652 dda_3_652 6.041613073085129e1
 u_3_653 COST 1e0
 u_3_653 dth_3_653 -4.1756906423784735e-5
 u_3_653 dda_3_653 6.041613073085129e1
 u_3_654 COST 1e0
 u_3_654 dth_3_654 -4.1756906423784735e-5
 u_3_654 dda_3_654 6.041613073085129e1
 u_3_655 COST 1e0
 u_3_655 dth_3_655 -4.1756906423784735e-5
 u_3_655 dda_3_655 6.041613073085129e1
 u_3_656 COST 1e0
 u_3_656 dth_3_656 -4.1756906423784735e-5
 u_3_656 dda_3_656 6.041613073085129e1
 u_3_657 COST 1e0
 u_3_657 dth_3_657 -4.1756906423784735e-5
 u_3_657 dda_3_657 6.041613073085129e1
 u_3_658 COST 1e0
 u_3_658 dth_3_658 -4.1756906423784735e-5
 u_3_658 dda_3_658 6.041613073085129e1
 u_3_659 COST 1e0
 u_3_659 dth_3_659 -4.1756906423784735e-5
 u_3_659 dda_3_659 6.041613073085129e1
 u_3_660 COST 1e0
 u_3_660 dth_3_660 -4.1756906423784735e-5
 u_3_660 dda_3_660 6.041613073085129e1
 u_3_661 COST 1e0
 u_3_661 dth_3_661 -4.1756906423784735e-5
 u_3_661 dda_3_661 6.041613073085129e1
 u_3_662 COST 1e0
 u_3_662 dth_3_662 -4.1756906423784735e-5
 u_3_662 dda_3_662 6.041613073085129e1
 u_3_663 COST 1e0
 u_3_663 dth_3_663 -4.1756906423784735e-5
 u_3_663 dda_3_663 6.041613073085129e1
 u_3_664 COST 1e0
 u_3_664 dth_3_664 -4.1756906423784735e-5
 u_3_664 dda_3_664 6.041613073085129e1
 u_3_665 COST 1e0
 u_3_665 dth_3_665 -4.1756906423784735e-5
 u_3_665 dda_3_665 6.041613073085129e1
 u_3_666 COST 1e0
 u_3_666 dth_3_666 -4.1756906423784735e-5
 u_3_666 dda_3_666 6.041613073085129e1
 u_3_667 COST 1e0
 u_3_667 dth_3_667 -4.1756906423784735e-5
 u_3_667 dda_3_667 6.041613073085129e1
 u_3_668 COST 1e0
 u_3_668 dth_3_668 -4.1756906423784735e-5
 u_3_668 dda_3_668 6.041613073085129e1
 u_3_669 COST 1e0
 u_3_669 dth_3_669 -4.1756906423784735e-5
 u_3_669 dda_3_669 6.041613073085129e1
 u_3_670 COST 1e0
 u_3_670 dth_3_670 -4.1756906423784735e-5
 u_3_670 dda_3_670 6.041613073085129e1
 u_3_671 COST 1e0
 u_3_671 dth_3_671 -4.1756906423784735e-5
 u_3_671 dda_3_671 6.041613073085129e1
 u_3_672 COST 1e0
 u_3_672 dth_3_672 -4.1756906423784735e-5
 u_3_672 dda_3_672 6.041613073085129e1
 u_3_673 COST 1e0
 u_3_673 dth_3_673 -4.1756906423784735e-5
 u_3_673 dda_3_673 6.041613073085129e1
 u_3_674 COST 1e0
 u_3_674 dth_3_674 -4.1756906423784735e-5
 u_3_674 dda_3_674 6.041613073085129e1
 u_3_675 COST 1e0
 u_3_675 dth_3_675 -4.1756906423784735e-5
 u_3_675 dda_3_675 6.041613073085129e1
 u_3_676 COST 1e0
 u_3_676 dth_3_676 -4.1756906423784735e-5
 u_3_676 dda_3_676 6.041613073085129e1
 u_3_677 COST 1e0
 u_3_677 dth_3_677 -4.1756906423784735e-5
 u_3_677 dda_3_677 6.041613073085129e1
 u_3_678 COST 1e0
 u_3_678 dth_3_678 -4.1756906423784735e-5
 u_3_678 dda_3_678 6.041613073085129e1
 u_3_679 COST 1e0
 u_3_679 dth_3_679 -4.1756906423784735e-5
 u_3_679 dda_3_679 6.041613073085129e1
 u_3_680 COST 1e0
 u_3_680 dth_3_680 -4.1756906423784735e-5
 u_3_680 dda_3_680 6.041613073085129e1
 u_3_681 COST 1e0
 u_3_681 dth_3_681 -4.1756906423784735e-5
 u_3_681 dda_3_681 6.041613073085129e1
 u_3_682 COST 1e0
 u_3_682 dth_3_682 -4.1756906423784735e-5
 u_3_682 dda_3_682 6.041613073085129e1
 u_3_683 COST 1e0
 u_3_683 dth_3_683 -4.1756906423784735e-5
 u_3_683 dda_3_683 6.041613073085129e1
 u_3_684 COST 1e0
 u_3_684 dth_3_684 -4.1756906423784735e-5
 u_3_684 dda_3_684 6.041613073085129e1
 u_3_685 COST 1e0
 u_3_685 dth_3_685 -4.1756906423784735e-5
 u_3_685 dda_3_685 6.041613073085129e1
 u_3_686 COST 1e0
 u_3_686 dth_3_686 -4.1756906423784735e-5
 u_3_686 dda_3_686 6.041613073085129e1
 u_3_687 COST 1e0
 u_3_687 dth_3_687 -4.1756906423784735e-5
 u_3_687 dda_3_687 6.041613073085129e1
 u_3_688 COST 1e0
 u_3_688 dth_3_688 -4.1756906423784735e-5
 u_3_688 dda_3_688 6.041613073085129e1
 u_3_689 COST 1e0
 u_3_689 dth_3_689 -4.1756906423784735e-5
 u_3_689 dda_3_689 6.041613073085129e1
 u_3_690 COST 1e0
 u_3_690 dth_3_690 -4.1756906423784735e-5
 u_3_690 dda_3_690 6.041613073085129e1
 u_3_691 COST 1e0
 u_3_691 dth_3_691 -4.1756906423784735e-5
 u_3_691 dda_3_691 6.041613073085129e1
 u_3_692 COST 1e0
 u_3_692 dth_3_692 -4.1756906423784735e-5
 u_3_692 dda_3_692 6.041613073085129e1
 u_3_693 COST 1e0
 u_3_693 dth_3_693 -4.1756906423784735e-5
 u_3_693 dda_3_693 6.041613073085129e1
 u_3_694 COST 1e0
 u_3_694 dth_3_694 -4.1756906423784735e-5
 u_3_694 dda_3_694 6.041613073085129e1
 u_3_695 COST 1e0
 u_3_695 dth_3_695 -4.1756906423784735e-5
 u_3_695 dda_3_695 6.041613073085129e1
 u_3_696 COST 1e0
 u_3_696 dth_3_696 -4.1756906423784735e-5
 u_3_696 dda_3_696 6.041613073085129e1
 u_3_697 COST 1e0
 u_3_697 dth_3_697 -4.1756906423784735e-5
 u_3_697 dda_3_697 6.041613073085129e1
 u_3_698 COST 1e0
 u_3_698 dth_3_698 -4.1756906423784735e-5
 u_3_698 dda_3_698 6.041613073085129e1
 u_3_699 COST 1e0
 u_3_699 dth_3_699 -4.1756906423784735e-5
 u_3_699 dda_3_699 6.041613073085129e1
 th_2_2 dth_2_1 1e0
 th_2_2 dth_2_2 -1e0
 th_2_2 absp_2_2 1e0
 th_2_2 absm_2_2 -1e0
 da_2_2 dda_2_1 1e0
 da_2_2 dth_2_2 1.382309853962949e-6
 da_2_2 dda_2_2 -1e0
 t_2_2 COST 1e0
 t_2_2 absp_2_2 -1e0
 t_2_2 absm_2_2 -1e0
 th_2_3 dth_2_2 1e0
 th_2_3 dth_2_3 -1e0
 th_2_3 absp_2_3 1e0
 th_2_3 absm_2_3 -1e0
 da_2_3 dda_2_2 1e0
 da_2_3 dth_2_3 1.382309853962949e-6
 da_2_3 dda_2_3 -1e0
 t_2_3 COST 1e0
 t_2_3 absp_2_3 -1e0
 t_2_3 absm_2_3 -1e0
 th_2_4 dth_2_3 1e0
 th_2_4 dth_2_4 -1e0
 th_2_4 absp_2_4 1e0
 th_2_4 absm_2_4 -1e0
 da_2_4 dda_2_3 1e0
 da_2_4 dth_2_4 1.382309853962949e-6
 da_2_4 dda_2_4 -1e0
 t_2_4 COST 1e0
 t_2_4 absp_2_4 -1e0
 t_2_4 absm_2_4 -1e0
 th_2_5 dth_2_4 1e0
 th_2_5 dth_2_5 -1e0
 th_2_5 absp_2_5 1e0
 th_2_5 absm_2_5 -1e0
 da_2_5 dda_2_4 1e0
 da_2_5 dth_2_5 1.382309853962949e-6
 da_2_5 dda_2_5 -1e0
 t_2_5 COST 1e0
 t_2_5 absp_2_5 -1e0
 t_2_5 absm_2_5 -1e0
 th_2_6 dth_2_5 1e0
 th_2_6 dth_2_6 -1e0
 th_2_6 absp_2_6 1e0
 th_2_6 absm_2_6 -1e0
 da_2_6 dda_2_5 1e0
 da_2_6 dth_2_6 1.382309853962949e-6
 da_2_6 dda_2_6 -1e0
 t_2_6 COST 1e0
 t_2_6 absp_2_6 -1e0
 t_2_6 absm_2_6 -1e0
 th_2_7 dth_2_6 1e0
 th_2_7 dth_2_7 -1e0
 th_2_7 absp_2_7 1e0
 th_2_7 absm_2_7 -1e0
 da_2_7 dda_2_6 1e0
 da_2_7 dth_2_7 1.382309853962949e-6
 da_2_7 dda_2_7 -1e0
 t_2_7 COST 1e0
 t_2_7 absp_2_7 -1e0
 t_2_7 absm_2_7 -1e0
 th_2_8 dth_2_7 1e0
 th_2_8 dth_2_8 -1e0
 th_2_8 absp_2_8 1e0
 th_2_8 absm_2_8 -1e0
 da_2_8 dda_2_7 1e0
 da_2_8 dth_2_8 1.382309853962949e-6
 da_2_8 dda_2_8 -1e0
 t_2_8 COST 1e0
 t_2_8 absp_2_8 -1e0
 t_2_8 absm_2_8 -1e0
 th_2_9 dth_2_8 1e0
 th_2_9 dth_2_9 -1e0
 th_2_9 absp_2_9 1e0
 th_2_9 absm_2_9 -1e0
 da_2_9 dda_2_8 1e0
 da_2_9 dth_2_9 1.382309853962949e-6
 da_2_9 dda_2_9 -1e0
 t_2_9 COST 1e0
 t_2_9 absp_2_9 -1e0
 t_2_9 absm_2_9 -1e0
 th_2_10 dth_2_9 1e0
 th_2_10 dth_2_10 -1e0
 th_2_10 absp_2_10 1e0
 th_2_10 absm_2_10 -1e0
 da_2_10 dda_2_9 1e0
 da_2_10 dth_2_10 1.382309853962949e-6
 da_2_10 dda_2_10 -1e0
 t_2_10 COST 1e0
 t_2_10 absp_2_10 -1e0
 t_2_10 absm_2_10 -1e0
 th_2_11 dth_2_10 1e0
 th_2_11 dth_2_11 -1e0
 th_2_11 absp_2_11 1e0
 th_2_11 absm_2_11 -1e0
 da_2_11 dda_2_10 1e0
 da_2_11 dth_2_11 1.382309853962949e-6
 da_2_11 dda_2_11 -1e0
 t_2_11 COST 1e0
 t_2_11 absp_2_11 -1e0
 t_2_11 absm_2_11 -1e0
 th_2_12 dth_2_11 1e0
 th_2_12 dth_2_12 -1e0
 th_2_12 absp_2_12 1e0
 th_2_12 absm_2_12 -1e0
 da_2_12 dda_2_11 1e0
 da_2_12 dth_2_12 1.382309853962949e-6
 da_2_12 dda_2_12 -1e0
 t_2_12 COST 1e0
 t_2_12 absp_2_12 -1e0
 t_2_12 absm_2_12 -1e0
 th_2_13 dth_2_12 1e0
 th_2_13 dth_2_13 -1e0
 th_2_13 absp_2_13 1e0
 th_2_13 absm_2_13 -1e0
 da_2_13 dda_2_12 1e0
 da_2_13 dth_2_13 1.382309853962949e-6
 da_2_13 dda_2_13 -1e0
 t_2_13 COST 1e0
 t_2_13 absp_2_13 -1e0
 t_2_13 absm_2_13 -1e0
 th_2_14 dth_2_13 1e0
 th_2_14 dth_2_14 -1e0
 th_2_14 absp_2_14 1e0
 th_2_14 absm_2_14 -1e0
 da_2_14 dda_2_13 1e0
 da_2_14 dth_2_14 1.382309853962949e-6
 da_2_14 dda_2_14 -1e0
 t_2_14 COST 1e0
 t_2_14 absp_2_14 -1e0
 t_2_14 absm_2_14 -1e0
 th_2_15 dth_2_14 1e0
 th_2_15 dth_2_15 -1e0
 th_2_15 absp_2_15 1e0
 th_2_15 absm_2_15 -1e0
 da_2_15 dda_2_14 1e0
 da_2_15 dth_2_15 1.382309853962949e-6
 da_2_15 dda_2_15 -1e0
 t_2_15 COST 1e0
 t_2_15 absp_2_15 -1e0
 t_2_15 absm_2_15 -1e0
 th_2_16 dth_2_15 1e0
 th_2_16 dth_2_16 -1e0
 th_2_16 absp_2_16 1e0
 th_2_16 absm_2_16 -1e0
 da_2_16 dda_2_15 1e0
 da_2_16 dth_2_16 1.382309853962949e-6
 da_2_16 dda_2_16 -1e0
 t_2_16 COST 1e0
 t_2_16 absp_2_16 -1e0
 t_2_16 absm_2_16 -1e0
 th_2_17 dth_2_16 1e0
 th_2_17 dth_2_17 -1e0
 th_2_17 absp_2_17 1e0
 th_2_17 absm_2_17 -1e0
 da_2_17 dda_2_16 1e0
 da_2_17 dth_2_17 1.382309853962949e-6
 da_2_17 dda_2_17 -1e0
 t_2_17 COST 1e0
 t_2_17 absp_2_17 -1e0
 t_2_17 absm_2_17 -1e0
 th_2_18 dth_2_17 1e0
 th_2_18 dth_2_18 -1e0
 th_2_18 absp_2_18 1e0
 th_2_18 absm_2_18 -1e0
 da_2_18 dda_2_17 1e0
 da_2_18 dth_2_18 1.382309853962949e-6
 da_2_18 dda_2_18 -1e0
 t_2_18 COST 1e0
 t_2_18 absp_2_18 -1e0
 t_2_18 absm_2_18 -1e0
 th_2_19 dth_2_18 1e0
 th_2_19 dth_2_19 -1e0
 th_2_19 absp_2_19 1e0
 th_2_19 absm_2_19 -1e0
 da_2_19 dda_2_18 1e0
 da_2_19 dth_2_19 1.382309853962949e-6
 da_2_19 dda_2_19 -1e0
 t_2_19 COST 1e0
 t_2_19 absp_2_19 -1e0
 t_2_19 absm_2_19 -1e0
 th_2_20 dth_2_19 1e0
 th_2_20 dth_2_20 -1e0
 th_2_20 absp_2_20 1e0
 th_2_20 absm_2_20 -1e0
 da_2_20 dda_2_19 1e0
 da_2_20 dth_2_20 1.382309853962949e-6
 da_2_20 dda_2_20 -1e0
 t_2_20 COST 1e0
 t_2_20 absp_2_20 -1e0
 t_2_20 absm_2_20 -1e0
 th_2_21 dth_2_20 1e0
 th_2_21 dth_2_21 -1e0
 th_2_21 absp_2_21 1e0
 th_2_21 absm_2_21 -1e0
 da_2_21 dda_2_20 1e0
 da_2_21 dth_2_21 1.382309853962949e-6
 da_2_21 dda_2_21 -1e0
 t_2_21 COST 1e0
 t_2_21 absp_2_21 -1e0
 t_2_21 absm_2_21 -1e0
 th_2_22 dth_2_21 1e0
 th_2_22 dth_2_22 -1e0
 th_2_22 absp_2_22 1e0
 th_2_22 absm_2_22 -1e0
 da_2_22 dda_2_21 1e0
 da_2_22 dth_2_22 1.382309853962949e-6
 da_2_22 dda_2_22 -1e0
 t_2_22 COST 1e0
 t_2_22 absp_2_22 -1e0
 t_2_22 absm_2_22 -1e0
 th_2_23 dth_2_22 1e0
 th_2_23 dth_2_23 -1e0
 th_2_23 absp_2_23 1e0
 th_2_23 absm_2_23 -1e0
 da_2_23 dda_2_22 1e0
 da_2_23 dth_2_23 1.382309853962949e-6
 da_2_23 dda_2_23 -1e0
 t_2_23 COST 1e0
 t_2_23 absp_2_23 -1e0
 t_2_23 absm_2_23 -1e0
 th_2_24 dth_2_23 1e0
 th_2_24 dth_2_24 -1e0
 th_2_24 absp_2_24 1e0
 th_2_24 absm_2_24 -1e0
 da_2_24 dda_2_23 1e0
 da_2_24 dth_2_24 1.382309853962949e-6
 da_2_24 dda_2_24 -1e0
 t_2_24 COST 1e0
 t_2_24 absp_2_24 -1e0
 t_2_24 absm_2_24 -1e0
 th_2_25 dth_2_24 1e0
 th_2_25 dth_2_25 -1e0
 th_2_25 absp_2_25 1e0
 th_2_25 absm_2_25 -1e0
 da_2_25 dda_2_24 1e0
 da_2_25 dth_2_25 1.382309853962949e-6
 da_2_25 dda_2_25 -1e0
 t_2_25 COST 1e0
 t_2_25 absp_2_25 -1e0
 t_2_25 absm_2_25 -1e0
 th_2_26 dth_2_25 1e0
 th_2_26 dth_2_26 -1e0
 th_2_26 absp_2_26 1e0
 th_2_26 absm_2_26 -1e0
 da_2_26 dda_2_25 1e0
 da_2_26 dth_2_26 1.382309853962949e-6
 da_2_26 dda_2_26 -1e0
 t_2_26 COST 1e0
 t_2_26 absp_2_26 -1e0
 t_2_26 absm_2_26 -1e0
 th_2_27 dth_2_26 1e0
 th_2_27 dth_2_27 -1e0
 th_2_27 absp_2_27 1e0
 th_2_27 absm_2_27 -1e0
 da_2_27 dda_2_26 1e0
 da_2_27 dth_2_27 1.382309853962949e-6
 da_2_27 dda_2_27 -1e0
 t_2_27 COST 1e0
 t_2_27 absp_2_27 -1e0
 t_2_27 absm_2_27 -1e0
 th_2_28 dth_2_27 1e0
 th_2_28 dth_2_28 -1e0
 th_2_28 absp_2_28 1e0
 th_2_28 absm_2_28 -1e0
 da_2_28 dda_2_27 1e0
 da_2_28 dth_2_28 1.382309853962949e-6
 da_2_28 dda_2_28 -1e0
 t_2_28 COST 1e0
 t_2_28 absp_2_28 -1e0
 t_2_28 absm_2_28 -1e0
 th_2_29 dth_2_28 1e0
 th_2_29 dth_2_29 -1e0
 th_2_29 absp_2_29 1e0
 th_2_29 absm_2_29 -1e0
 da_2_29 dda_2_28 1e0
 da_2_29 dth_2_29 1.382309853962949e-6
 da_2_29 dda_2_29 -1e0
 t_2_29 COST 1e0
 t_2_29 absp_2_29 -1e0
 t_2_29 absm_2_29 -1e0
 th_2_30 dth_2_29 1e0
 th_2_30 dth_2_30 -1e0
 th_2_30 absp_2_30 1e0
 th_2_30 absm_2_30 -1e0
 da_2_30 dda_2_29 1e0
 da_2_30 dth_2_30 1.382309853962949e-6
 da_2_30 dda_2_30 -1e0
 t_2_30 COST 1e0
 t_2_30 absp_2_30 -1e0
 t_2_30 absm_2_30 -1e0
 th_2_31 dth_2_30 1e0
 th_2_31 dth_2_31 -1e0
 th_2_31 absp_2_31 1e0
 th_2_31 absm_2_31 -1e0
 da_2_31 dda_2_30 1e0
 da_2_31 dth_2_31 1.382309853962949e-6
 da_2_31 dda_2_31 -1e0
 t_2_31 COST 1e0
 t_2_31 absp_2_31 -1e0
 t_2_31 absm_2_31 -1e0
 th_2_32 dth_2_31 1e0
 th_2_32 dth_2_32 -1e0
 th_2_32 absp_2_32 1e0
 th_2_32 absm_2_32 -1e0
 da_2_32 dda_2_31 1e0
 da_2_32 dth_2_32 1.382309853962949e-6
 da_2_32 dda_2_32 -1e0
 t_2_32 COST 1e0
 t_2_32 absp_2_32 -1e0
 t_2_32 absm_2_32 -1e0
 th_2_33 dth_2_32 1e0
 th_2_33 dth_2_33 -1e0
 th_2_33 absp_2_33 1e0
 th_2_33 absm_2_33 -1e0
 da_2_33 dda_2_32 1e0
 da_2_33 dth_2_33 1.382309853962949e-6
 da_2_33 dda_2_33 -1e0
 t_2_33 COST 1e0
 t_2_33 absp_2_33 -1e0
 t_2_33 absm_2_33 -1e0
 th_2_34 dth_2_33 1e0
 th_2_34 dth_2_34 -1e0
 th_2_34 absp_2_34 1e0
 th_2_34 absm_2_34 -1e0
 da_2_34 dda_2_33 1e0
 da_2_34 dth_2_34 1.382309853962949e-6
 da_2_34 dda_2_34 -1e0
 t_2_34 COST 1e0
 t_2_34 absp_2_34 -1e0
 t_2_34 absm_2_34 -1e0
 th_2_35 dth_2_34 1e0
 th_2_35 dth_2_35 -1e0
 th_2_35 absp_2_35 1e0
 th_2_35 absm_2_35 -1e0
 da_2_35 dda_2_34 1e0
 da_2_35 dth_2_35 1.382309853962949e-6
 da_2_35 dda_2_35 -1e0
 t_2_35 COST 1e0
 t_2_35 absp_2_35 -1e0
 t_2_35 absm_2_35 -1e0
 th_2_36 dth_2_35 1e0
 th_2_36 dth_2_36 -1e0
 th_2_36 absp_2_36 1e0
 th_2_36 absm_2_36 -1e0
 da_2_36 dda_2_35 1e0
 da_2_36 dth_2_36 1.382309853962949e-6
 da_2_36 dda_2_36 -1e0
 t_2_36 COST 1e0
 t_2_36 absp_2_36 -1e0
 t_2_36 absm_2_36 -1e0
 th_2_37 dth_2_36 1e0
 th_2_37 dth_2_37 -1e0
 th_2_37 absp_2_37 1e0
 th_2_37 absm_2_37 -1e0
 da_2_37 dda_2_36 1e0
 da_2_37 dth_2_37 1.382309853962949e-6
 da_2_37 dda_2_37 -1e0
 t_2_37 COST 1e0
 t_2_37 absp_2_37 -1e0
 t_2_37 absm_2_37 -1e0
 th_2_38 dth_2_37 1e0
 th_2_38 dth_2_38 -1e0
 th_2_38 absp_2_38 1e0
 th_2_38 absm_2_38 -1e0
 da_2_38 dda_2_37 1e0
 da_2_38 dth_2_38 1.382309853962949e-6
 da_2_38 dda_2_38 -1e0
 t_2_38 COST 1e0
 t_2_38 absp_2_38 -1e0
 t_2_38 absm_2_38 -1e0
 th_2_39 dth_2_38 1e0
 th_2_39 dth_2_39 -1e0
 th_2_39 absp_2_39 1e0
 th_2_39 absm_2_39 -1e0
 da_2_39 dda_2_38 1e0
 da_2_39 dth_2_39 1.382309853962949e-6
 da_2_39 dda_2_39 -1e0
 t_2_39 COST 1e0
 t_2_39 absp_2_39 -1e0
 t_2_39 absm_2_39 -1e0
 th_2_40 dth_2_39 1e0
 th_2_40 dth_2_40 -1e0
 th_2_40 absp_2_40 1e0
 th_2_40 absm_2_40 -1e0
 da_2_40 dda_2_39 1e0
 da_2_40 dth_2_40 1.382309853962949e-6
 da_2_40 dda_2_40 -1e0
 t_2_40 COST 1e0
 t_2_40 absp_2_40 -1e0
 t_2_40 absm_2_40 -1e0
 th_2_41 dth_2_40 1e0
 th_2_41 dth_2_41 -1e0
 th_2_41 absp_2_41 1e0
 th_2_41 absm_2_41 -1e0
 da_2_41 dda_2_40 1e0
 da_2_41 dth_2_41 1.382309853962949e-6
 da_2_41 dda_2_41 -1e0
 t_2_41 COST 1e0
 t_2_41 absp_2_41 -1e0
 t_2_41 absm_2_41 -1e0
 th_2_42 dth_2_41 1e0
 th_2_42 dth_2_42 -1e0
 th_2_42 absp_2_42 1e0
 th_2_42 absm_2_42 -1e0
 da_2_42 dda_2_41 1e0
 da_2_42 dth_2_42 1.382309853962949e-6
 da_2_42 dda_2_42 -1e0
 t_2_42 COST 1e0
 t_2_42 absp_2_42 -1e0
 t_2_42 absm_2_42 -1e0
 th_2_43 dth_2_42 1e0
 th_2_43 dth_2_43 -1e0
 th_2_43 absp_2_43 1e0
 th_2_43 absm_2_43 -1e0
 da_2_43 dda_2_42 1e0
 da_2_43 dth_2_43 1.382309853962949e-6
 da_2_43 dda_2_43 -1e0
 t_2_43 COST 1e0
 t_2_43 absp_2_43 -1e0
 t_2_43 absm_2_43 -1e0
 th_2_44 dth_2_43 1e0
 th_2_44 dth_2_44 -1e0
 th_2_44 absp_2_44 1e0
 th_2_44 absm_2_44 -1e0
 da_2_44 dda_2_43 1e0
 da_2_44 dth_2_44 1.382309853962949e-6
 da_2_44 dda_2_44 -1e0
 t_2_44 COST 1e0
 t_2_44 absp_2_44 -1e0
 t_2_44 absm_2_44 -1e0
 th_2_45 dth_2_44 1e0
 th_2_45 dth_2_45 -1e0
 th_2_45 absp_2_45 1e0
 th_2_45 absm_2_45 -1e0
 da_2_45 dda_2_44 1e0
 da_2_45 dth_2_45 1.382309853962949e-6
 da_2_45 dda_2_45 -1e0
 t_2_45 COST 1e0
 t_2_45 absp_2_45 -1e0
 t_2_45 absm_2_45 -1e0
 th_2_46 dth_2_45 1e0
 th_2_46 dth_2_46 -1e0
 th_2_46 absp_2_46 1e0
 th_2_46 absm_2_46 -1e0
 da_2_46 dda_2_45 1e0
 da_2_46 dth_2_46 1.382309853962949e-6
 da_2_46 dda_2_46 -1e0
 t_2_46 COST 1e0
 t_2_46 absp_2_46 -1e0
 t_2_46 absm_2_46 -1e0
 th_2_47 dth_2_46 1e0
 th_2_47 dth_2_47 -1e0
 th_2_47 absp_2_47 1e0
 th_2_47 absm_2_47 -1e0
 da_2_47 dda_2_46 1e0
 da_2_47 dth_2_47 1.382309853962949e-6
 da_2_47 dda_2_47 -1e0
 t_2_47 COST 1e0
 t_2_47 absp_2_47 -1e0
 t_2_47 absm_2_47 -1e0
 th_2_48 dth_2_47 1e0
 th_2_48 dth_2_48 -1e0
 th_2_48 absp_2_48 1e0
 th_2_48 absm_2_48 -1e0
 da_2_48 dda_2_47 1e0
 da_2_48 dth_2_48 1.382309853962949e-6
 da_2_48 dda_2_48 -1e0
 t_2_48 COST 1e0
 t_2_48 absp_2_48 -1e0
 t_2_48 absm_2_48 -1e0
 th_2_49 dth_2_48 1e0
 th_2_49 dth_2_49 -1e0
 th_2_49 absp_2_49 1e0
 th_2_49 absm_2_49 -1e0
 da_2_49 dda_2_48 1e0
 da_2_49 dth_2_49 1.382309853962949e-6
 da_2_49 dda_2_49 -1e0
 t_2_49 COST 1e0
 t_2_49 absp_2_49 -1e0
 t_2_49 absm_2_49 -1e0
 th_2_50 dth_2_49 1e0
 th_2_50 dth_2_50 -1e0
 th_2_50 absp_2_50 1e0
 th_2_50 absm_2_50 -1e0
 da_2_50 dda_2_49 1e0
 da_2_50 dth_2_50 1.382309853962949e-6
 da_2_50 dda_2_50 -1e0
 t_2_50 COST 1e0
 t_2_50 absp_2_50 -1e0
 t_2_50 absm_2_50 -1e0
 th_2_51 dth_2_50 1e0
 th_2_51 dth_2_51 -1e0
 th_2_51 absp_2_51 1e0
 th_2_51 absm_2_51 -1e0
 da_2_51 dda_2_50 1e0
 da_2_51 dth_2_51 1.382309853962949e-6
 da_2_51 dda_2_51 -1e0
 t_2_51 COST 1e0
 t_2_51 absp_2_51 -1e0
 t_2_51 absm_2_51 -1e0
 th_2_52 dth_2_51 1e0
 th_2_52 dth_2_52 -1e0
 th_2_52 absp_2_52 1e0
 th_2_52 absm_2_52 -1e0
 da_2_52 dda_2_51 1e0
 da_2_52 dth_2_52 1.382309853962949e-6
 da_2_52 dda_2_52 -1e0
 t_2_52 COST 1e0
 t_2_52 absp_2_52 -1e0
 t_2_52 absm_2_52 -1e0
 th_2_53 dth_2_52 1e0
 th_2_53 dth_2_53 -1e0
 th_2_53 absp_2_53 1e0
 th_2_53 absm_2_53 -1e0
 da_2_53 dda_2_52 1e0
 da_2_53 dth_2_53 1.382309853962949e-6
 da_2_53 dda_2_53 -1e0
 t_2_53 COST 1e0
 t_2_53 absp_2_53 -1e0
 t_2_53 absm_2_53 -1e0
 th_2_54 dth_2_53 1e0
 th_2_54 dth_2_54 -1e0
 th_2_54 absp_2_54 1e0
 th_2_54 absm_2_54 -1e0
 da_2_54 dda_2_53 1e0
 da_2_54 dth_2_54 1.382309853962949e-6
 da_2_54 dda_2_54 -1e0
 t_2_54 COST 1e0
 t_2_54 absp_2_54 -1e0
 t_2_54 absm_2_54 -1e0
 th_2_55 dth_2_54 1e0
 th_2_55 dth_2_55 -1e0
 th_2_55 absp_2_55 1e0
 th_2_55 absm_2_55 -1e0
 da_2_55 dda_2_54 1e0
 da_2_55 dth_2_55 1.382309853962949e-6
 da_2_55 dda_2_55 -1e0
 t_2_55 COST 1e0
 t_2_55 absp_2_55 -1e0
 t_2_55 absm_2_55 -1e0
 th_2_56 dth_2_55 1e0
 th_2_56 dth_2_56 -1e0
 th_2_56 absp_2_56 1e0
 th_2_56 absm_2_56 -1e0
 da_2_56 dda_2_55 1e0
 da_2_56 dth_2_56 1.382309853962949e-6
 da_2_56 dda_2_56 -1e0
 t_2_56 COST 1e0
 t_2_56 absp_2_56 -1e0
 t_2_56 absm_2_56 -1e0
 th_2_57 dth_2_56 1e0
 th_2_57 dth_2_57 -1e0
 th_2_57 absp_2_57 1e0
 th_2_57 absm_2_57 -1e0
 da_2_57 dda_2_56 1e0
 da_2_57 dth_2_57 1.382309853962949e-6
 da_2_57 dda_2_57 -1e0
 t_2_57 COST 1e0
 t_2_57 absp_2_57 -1e0
 t_2_57 absm_2_57 -1e0
 th_2_58 dth_2_57 1e0
 th_2_58 dth_2_58 -1e0
 th_2_58 absp_2_58 1e0
 th_2_58 absm_2_58 -1e0
 da_2_58 dda_2_57 1e0
 da_2_58 dth_2_58 1.382309853962949e-6
 da_2_58 dda_2_58 -1e0
 t_2_58 COST 1e0
 t_2_58 absp_2_58 -1e0
 t_2_58 absm_2_58 -1e0
 th_2_59 dth_2_58 1e0
 th_2_59 dth_2_59 -1e0
 th_2_59 absp_2_59 1e0
 th_2_59 absm_2_59 -1e0
 da_2_59 dda_2_58 1e0
 da_2_59 dth_2_59 1.382309853962949e-6
 da_2_59 dda_2_59 -1e0
 t_2_59 COST 1e0
 t_2_59 absp_2_59 -1e0
 t_2_59 absm_2_59 -1e0
 th_2_60 dth_2_59 1e0
 th_2_60 dth_2_60 -1e0
 th_2_60 absp_2_60 1e0
 th_2_60 absm_2_60 -1e0
 da_2_60 dda_2_59 1e0
 da_2_60 dth_2_60 1.382309853962949e-6
 da_2_60 dda_2_60 -1e0
 t_2_60 COST 1e0
 t_2_60 absp_2_60 -1e0
 t_2_60 absm_2_60 -1e0
 th_2_61 dth_2_60 1e0
 th_2_61 dth_2_61 -1e0
 th_2_61 absp_2_61 1e0
 th_2_61 absm_2_61 -1e0
 da_2_61 dda_2_60 1e0
 da_2_61 dth_2_61 1.382309853962949e-6
 da_2_61 dda_2_61 -1e0
 t_2_61 COST 1e0
 t_2_61 absp_2_61 -1e0
 t_2_61 absm_2_61 -1e0
 th_2_62 dth_2_61 1e0
 th_2_62 dth_2_62 -1e0
 th_2_62 absp_2_62 1e0
 th_2_62 absm_2_62 -1e0
 da_2_62 dda_2_61 1e0
 da_2_62 dth_2_62 1.382309853962949e-6
 da_2_62 dda_2_62 -1e0
 t_2_62 COST 1e0
 t_2_62 absp_2_62 -1e0
 t_2_62 absm_2_62 -1e0
 th_2_63 dth_2_62 1e0
 th_2_63 dth_2_63 -1e0
 th_2_63 absp_2_63 1e0
 th_2_63 absm_2_63 -1e0
 da_2_63 dda_2_62 1e0
 da_2_63 dth_2_63 1.382309853962949e-6
 da_2_63 dda_2_63 -1e0
 t_2_63 COST 1e0
 t_2_63 absp_2_63 -1e0
 t_2_63 absm_2_63 -1e0
 th_2_64 dth_2_63 1e0
 th_2_64 dth_2_64 -1e0
 th_2_64 absp_2_64 1e0
 th_2_64 absm_2_64 -1e0
 da_2_64 dda_2_63 1e0
 da_2_64 dth_2_64 1.382309853962949e-6
 da_2_64 dda_2_64 -1e0
 t_2_64 COST 1e0
 t_2_64 absp_2_64 -1e0
 t_2_64 absm_2_64 -1e0
 th_2_65 dth_2_64 1e0
 th_2_65 dth_2_65 -1e0
 th_2_65 absp_2_65 1e0
 th_2_65 absm_2_65 -1e0
 da_2_65 dda_2_64 1e0
 da_2_65 dth_2_65 1.382309853962949e-6
 da_2_65 dda_2_65 -1e0
 t_2_65 COST 1e0
 t_2_65 absp_2_65 -1e0
 t_2_65 absm_2_65 -1e0
 th_2_66 dth_2_65 1e0
 th_2_66 dth_2_66 -1e0
 th_2_66 absp_2_66 1e0
 th_2_66 absm_2_66 -1e0
 da_2_66 dda_2_65 1e0
 da_2_66 dth_2_66 1.382309853962949e-6
 da_2_66 dda_2_66 -1e0
 t_2_66 COST 1e0
 t_2_66 absp_2_66 -1e0
 t_2_66 absm_2_66 -1e0
 th_2_67 dth_2_66 1e0
 th_2_67 dth_2_67 -1e0
 th_2_67 absp_2_67 1e0
 th_2_67 absm_2_67 -1e0
 da_2_67 dda_2_66 1e0
 da_2_67 dth_2_67 1.382309853962949e-6
 da_2_67 dda_2_67 -1e0
 t_2_67 COST 1e0
 t_2_67 absp_2_67 -1e0
 t_2_67 absm_2_67 -1e0
 th_2_68 dth_2_67 1e0
 th_2_68 dth_2_68 -1e0
 th_2_68 absp_2_68 1e0
 th_2_68 absm_2_68 -1e0
 da_2_68 dda_2_67 1e0
 da_2_68 dth_2_68 1.382309853962949e-6
 da_2_68 dda_2_68 -1e0
 t_2_68 COST 1e0
 t_2_68 absp_2_68 -1e0
 t_2_68 absm_2_68 -1e0
 th_2_69 dth_2_68 1e0
 th_2_69 dth_2_69 -1e0
 th_2_69 absp_2_69 1e0
 th_2_69 absm_2_69 -1e0
 da_2_69 dda_2_68 1e0
 da_2_69 dth_2_69 1.382309853962949e-6
 da_2_69 dda_2_69 -1e0
 t_2_69 COST 1e0
 t_2_69 absp_2_69 -1e0
 t_2_69 absm_2_69 -1e0
 th_2_70 dth_2_69 1e0
 th_2_70 dth_2_70 -1e0
 th_2_70 absp_2_70 1e0
 th_2_70 absm_2_70 -1e0
 da_2_70 dda_2_69 1e0
 da_2_70 dth_2_70 1.382309853962949e-6
 da_2_70 dda_2_70 -1e0
 t_2_70 COST 1e0
 t_2_70 absp_2_70 -1e0
 t_2_70 absm_2_70 -1e0
 th_2_71 dth_2_70 1e0
 th_2_71 dth_2_71 -1e0
 th_2_71 absp_2_71 1e0
 th_2_71 absm_2_71 -1e0
 da_2_71 dda_2_70 1e0
 da_2_71 dth_2_71 1.382309853962949e-6
 da_2_71 dda_2_71 -1e0
 t_2_71 COST 1e0
 t_2_71 absp_2_71 -1e0
 t_2_71 absm_2_71 -1e0
 th_2_72 dth_2_71 1e0
 th_2_72 dth_2_72 -1e0
 th_2_72 absp_2_72 1e0
 th_2_72 absm_2_72 -1e0
 da_2_72 dda_2_71 1e0
 da_2_72 dth_2_72 1.382309853962949e-6
 da_2_72 dda_2_72 -1e0
 t_2_72 COST 1e0
 t_2_72 absp_2_72 -1e0
 t_2_72 absm_2_72 -1e0
 th_2_73 dth_2_72 1e0
 th_2_73 dth_2_73 -1e0
 th_2_73 absp_2_73 1e0
 th_2_73 absm_2_73 -1e0
 da_2_73 dda_2_72 1e0
 da_2_73 dth_2_73 1.382309853962949e-6
 da_2_73 dda_2_73 -1e0
 t_2_73 COST 1e0
 t_2_73 absp_2_73 -1e0
 t_2_73 absm_2_73 -1e0
 th_2_74 dth_2_73 1e0
 th_2_74 dth_2_74 -1e0
 th_2_74 absp_2_74 1e0
 th_2_74 absm_2_74 -1e0
 da_2_74 dda_2_73 1e0
 da_2_74 dth_2_74 1.382309853962949e-6
 da_2_74 dda_2_74 -1e0
 t_2_74 COST 1e0
 t_2_74 absp_2_74 -1e0
 t_2_74 absm_2_74 -1e0
 th_2_75 dth_2_74 1e0
 th_2_75 dth_2_75 -1e0
 th_2_75 absp_2_75 1e0
 th_2_75 absm_2_75 -1e0
 da_2_75 dda_2_74 1e0
 da_2_75 dth_2_75 1.382309853962949e-6
 da_2_75 dda_2_75 -1e0
 t_2_75 COST 1e0
 t_2_75 absp_2_75 -1e0
 t_2_75 absm_2_75 -1e0
 th_2_76 dth_2_75 1e0
 th_2_76 dth_2_76 -1e0
 th_2_76 absp_2_76 1e0
 th_2_76 absm_2_76 -1e0
 da_2_76 dda_2_75 1e0
 da_2_76 dth_2_76 1.382309853962949e-6
 da_2_76 dda_2_76 -1e0
 t_2_76 COST 1e0
 t_2_76 absp_2_76 -1e0
 t_2_76 absm_2_76 -1e0
 th_2_77 dth_2_76 1e0
 th_2_77 dth_2_77 -1e0
 th_2_77 absp_2_77 1e0
 th_2_77 absm_2_77 -1e0
 da_2_77 dda_2_76 1e0
 da_2_77 dth_2_77 1.382309853962949e-6
 da_2_77 dda_2_77 -1e0
 t_2_77 COST 1e0
 t_2_77 absp_2_77 -1e0
 t_2_77 absm_2_77 -1e0
 th_2_78 dth_2_77 1e0
 th_2_78 dth_2_78 -1e0
 th_2_78 absp_2_78 1e0
 th_2_78 absm_2_78 -1e0
 da_2_78 dda_2_77 1e0
 da_2_78 dth_2_78 1.382309853962949e-6
 da_2_78 dda_2_78 -1e0
 t_2_78 COST 1e0
 t_2_78 absp_2_78 -1e0
 t_2_78 absm_2_78 -1e0
 th_2_79 dth_2_78 1e0
 th_2_79 dth_2_79 -1e0
 th_2_79 absp_2_79 1e0
 th_2_79 absm_2_79 -1e0
 da_2_79 dda_2_78 1e0
 da_2_79 dth_2_79 1.382309853962949e-6
 da_2_79 dda_2_79 -1e0
 t_2_79 COST 1e0
 t_2_79 absp_2_79 -1e0
 t_2_79 absm_2_79 -1e0
 th_2_80 dth_2_79 1e0
 th_2_80 dth_2_80 -1e0
 th_2_80 absp_2_80 1e0
 th_2_80 absm_2_80 -1e0
 da_2_80 dda_2_79 1e0
 da_2_80 dth_2_80 1.382309853962949e-6
 da_2_80 dda_2_80 -1e0
 t_2_80 COST 1e0
 t_2_80 absp_2_80 -1e0
 t_2_80 absm_2_80 -1e0
 th_2_81 dth_2_80 1e0
 th_2_81 dth_2_81 -1e0
 th_2_81 absp_2_81 1e0
 th_2_81 absm_2_81 -1e0
 da_2_81 dda_2_80 1e0
 da_2_81 dth_2_81 1.382309853962949e-6
 da_2_81 dda_2_81 -1e0
 t_2_81 COST 1e0
 t_2_81 absp_2_81 -1e0
 t_2_81 absm_2_81 -1e0
 th_2_82 dth_2_81 1e0
 th_2_82 dth_2_82 -1e0
 th_2_82 absp_2_82 1e0
 th_2_82 absm_2_82 -1e0
 da_2_82 dda_2_81 1e0
 da_2_82 dth_2_82 1.382309853962949e-6
 da_2_82 dda_2_82 -1e0
 t_2_82 COST 1e0
 t_2_82 absp_2_82 -1e0
 t_2_82 absm_2_82 -1e0
 th_2_83 dth_2_82 1e0
 th_2_83 dth_2_83 -1e0
 th_2_83 absp_2_83 1e0
 th_2_83 absm_2_83 -1e0
 da_2_83 dda_2_82 1e0
 da_2_83 dth_2_83 1.382309853962949e-6
 da_2_83 dda_2_83 -1e0
 t_2_83 COST 1e0
 t_2_83 absp_2_83 -1e0
 t_2_83 absm_2_83 -1e0
 th_2_84 dth_2_83 1e0
 th_2_84 dth_2_84 -1e0
 th_2_84 absp_2_84 1e0
 th_2_84 absm_2_84 -1e0
 da_2_84 dda_2_83 1e0
 da_2_84 dth_2_84 1.382309853962949e-6
 da_2_84 dda_2_84 -1e0
 t_2_84 COST 1e0
 t_2_84 absp_2_84 -1e0
 t_2_84 absm_2_84 -1e0
 th_2_85 dth_2_84 1e0
 th_2_85 dth_2_85 -1e0
 th_2_85 absp_2_85 1e0
 th_2_85 absm_2_85 -1e0
 da_2_85 dda_2_84 1e0
 da_2_85 dth_2_85 1.382309853962949e-6
 da_2_85 dda_2_85 -1e0
 t_2_85 COST 1e0
 t_2_85 absp_2_85 -1e0
 t_2_85 absm_2_85 -1e0
 th_2_86 dth_2_85 1e0
 th_2_86 dth_2_86 -1e0
 th_2_86 absp_2_86 1e0
 th_2_86 absm_2_86 -1e0
 da_2_86 dda_2_85 1e0
 da_2_86 dth_2_86 1.382309853962949e-6
 da_2_86 dda_2_86 -1e0
 t_2_86 COST 1e0
 t_2_86 absp_2_86 -1e0
 t_2_86 absm_2_86 -1e0
 th_2_87 dth_2_86 1e0
 th_2_87 dth_2_87 -1e0
 th_2_87 absp_2_87 1e0
 th_2_87 absm_2_87 -1e0
 da_2_87 dda_2_86 1e0
 da_2_87 dth_2_87 1.382309853962949e-6
 da_2_87 dda_2_87 -1e0
 t_2_87 COST 1e0
 t_2_87 absp_2_87 -1e0
 t_2_87 absm_2_87 -1e0
 th_2_88 dth_2_87 1e0
 th_2_88 dth_2_88 -1e0
 th_2_88 absp_2_88 1e0
 th_2_88 absm_2_88 -1e0
 da_2_88 dda_2_87 1e0
 da_2_88 dth_2_88 1.382309853962949e-6
 da_2_88 dda_2_88 -1e0
 t_2_88 COST 1e0
 t_2_88 absp_2_88 -1e0
 t_2_88 absm_2_88 -1e0
 th_2_89 dth_2_88 1e0
 th_2_89 dth_2_89 -1e0
 th_2_89 absp_2_89 1e0
 th_2_89 absm_2_89 -1e0
 da_2_89 dda_2_88 1e0
 da_2_89 dth_2_89 1.382309853962949e-6
 da_2_89 dda_2_89 -1e0
 t_2_89 COST 1e0
 t_2_89 absp_2_89 -1e0
 t_2_89 absm_2_89 -1e0
 th_2_90 dth_2_89 1e0
 th_2_90 dth_2_90 -1e0
 th_2_90 absp_2_90 1e0
 th_2_90 absm_2_90 -1e0
 da_2_90 dda_2_89 1e0
 da_2_90 dth_2_90 1.382309853962949e-6
 da_2_90 dda_2_90 -1e0
 t_2_90 COST 1e0
 t_2_90 absp_2_90 -1e0
 t_2_90 absm_2_90 -1e0
 th_2_91 dth_2_90 1e0
 th_2_91 dth_2_91 -1e0
 th_2_91 absp_2_91 1e0
 th_2_91 absm_2_91 -1e0
 da_2_91 dda_2_90 1e0
 da_2_91 dth_2_91 1.382309853962949e-6
 da_2_91 dda_2_91 -1e0
 t_2_91 COST 1e0
 t_2_91 absp_2_91 -1e0
 t_2_91 absm_2_91 -1e0
 th_2_92 dth_2_91 1e0
 th_2_92 dth_2_92 -1e0
 th_2_92 absp_2_92 1e0
 th_2_92 absm_2_92 -1e0
 da_2_92 dda_2_91 1e0
 da_2_92 dth_2_92 1.382309853962949e-6
 da_2_92 dda_2_92 -1e0
 t_2_92 COST 1e0
 t_2_92 absp_2_92 -1e0
 t_2_92 absm_2_92 -1e0
 th_2_93 dth_2_92 1e0
 th_2_93 dth_2_93 -1e0
 th_2_93 absp_2_93 1e0
 th_2_93 absm_2_93 -1e0
 da_2_93 dda_2_92 1e0
 da_2_93 dth_2_93 1.382309853962949e-6
 da_2_93 dda_2_93 -1e0
 t_2_93 COST 1e0
 t_2_93 absp_2_93 -1e0
 t_2_93 absm_2_93 -1e0
 th_2_94 dth_2_93 1e0
 th_2_94 dth_2_94 -1e0
 th_2_94 absp_2_94 1e0
 th_2_94 absm_2_94 -1e0
 da_2_94 dda_2_93 1e0
 da_2_94 dth_2_94 1.382309853962949e-6
 da_2_94 dda_2_94 -1e0
 t_2_94 COST 1e0
 t_2_94 absp_2_94 -1e0
 t_2_94 absm_2_94 -1e0
 th_2_95 dth_2_94 1e0
 th_2_95 dth_2_95 -1e0
 th_2_95 absp_2_95 1e0
 th_2_95 absm_2_95 -1e0
 da_2_95 dda_2_94 1e0
 da_2_95 dth_2_95 1.382309853962949e-6
 da_2_95 dda_2_95 -1e0
 t_2_95 COST 1e0
 t_2_95 absp_2_95 -1e0
 t_2_95 absm_2_95 -1e0
 th_2_96 dth_2_95 1e0
 th_2_96 dth_2_96 -1e0
 th_2_96 absp_2_96 1e0
 th_2_96 absm_2_96 -1e0
 da_2_96 dda_2_95 1e0
 da_2_96 dth_2_96 1.382309853962949e-6
 da_2_96 dda_2_96 -1e0
 t_2_96 COST 1e0
 t_2_96 absp_2_96 -1e0
 t_2_96 absm_2_96 -1e0
 th_2_97 dth_2_96 1e0
 th_2_97 dth_2_97 -1e0
 th_2_97 absp_2_97 1e0
 th_2_97 absm_2_97 -1e0
 da_2_97 dda_2_96 1e0
 da_2_97 dth_2_97 1.382309853962949e-6
 da_2_97 dda_2_97 -1e0
 t_2_97 COST 1e0
 t_2_97 absp_2_97 -1e0
 t_2_97 absm_2_97 -1e0
 th_2_98 dth_2_97 1e0
 th_2_98 dth_2_98 -1e0
 th_2_98 absp_2_98 1e0
 th_2_98 absm_2_98 -1e0
 da_2_98 dda_2_97 1e0
 da_2_98 dth_2_98 1.382309853962949e-6
 da_2_98 dda_2_98 -1e0
 t_2_98 COST 1e0
 t_2_98 absp_2_98 -1e0
 t_2_98 absm_2_98 -1e0
 th_2_99 dth_2_98 1e0
 th_2_99 dth_2_99 -1e0
 th_2_99 absp_2_99 1e0
 th_2_99 absm_2_99 -1e0
 da_2_99 dda_2_98 1e0
 da_2_99 dth_2_99 1.382309853962949e-6
 da_2_99 dda_2_99 -1e0
 t_2_99 COST 1e0
 t_2_99 absp_2_99 -1e0
 t_2_99 absm_2_99 -1e0
 th_2_100 dth_2_99 1e0
 th_2_100 dth_2_100 -1e0
 th_2_100 absp_2_100 1e0
 th_2_100 absm_2_100 -1e0
 da_2_100 dda_2_99 1e0
 da_2_100 dth_2_100 1.382309853962949e-6
 da_2_100 dda_2_100 -1e0
 t_2_100 COST 1e0
 t_2_100 absp_2_100 -1e0
 t_2_100 absm_2_100 -1e0
 th_2_101 dth_2_100 1e0
 th_2_101 dth_2_101 -1e0
 th_2_101 absp_2_101 1e0
 th_2_101 absm_2_101 -1e0
 da_2_101 dda_2_100 1e0
 da_2_101 dth_2_101 1.382309853962949e-6
 da_2_101 dda_2_101 -1e0
 t_2_101 COST 1e0
 t_2_101 absp_2_101 -1e0
 t_2_101 absm_2_101 -1e0
 th_2_102 dth_2_101 1e0
 th_2_102 dth_2_102 -1e0
 th_2_102 absp_2_102 1e0
 th_2_102 absm_2_102 -1e0
 da_2_102 dda_2_101 1e0
 da_2_102 dth_2_102 1.382309853962949e-6
 da_2_102 dda_2_102 -1e0
 t_2_102 COST 1e0
 t_2_102 absp_2_102 -1e0
 t_2_102 absm_2_102 -1e0
 th_2_103 dth_2_102 1e0
 th_2_103 dth_2_103 -1e0
 th_2_103 absp_2_103 1e0
 th_2_103 absm_2_103 -1e0
 da_2_103 dda_2_102 1e0
 da_2_103 dth_2_103 1.382309853962949e-6
 da_2_103 dda_2_103 -1e0
 t_2_103 COST 1e0
 t_2_103 absp_2_103 -1e0
 t_2_103 absm_2_103 -1e0
 th_2_104 dth_2_103 1e0
 th_2_104 dth_2_104 -1e0
 th_2_104 absp_2_104 1e0
 th_2_104 absm_2_104 -1e0
 da_2_104 dda_2_103 1e0
 da_2_104 dth_2_104 1.382309853962949e-6
 da_2_104 dda_2_104 -1e0
 t_2_104 COST 1e0
 t_2_104 absp_2_104 -1e0
 t_2_104 absm_2_104 -1e0
 th_2_105 dth_2_104 1e0
 th_2_105 dth_2_105 -1e0
 th_2_105 absp_2_105 1e0
 th_2_105 absm_2_105 -1e0
 da_2_105 dda_2_104 1e0
 da_2_105 dth_2_105 1.382309853962949e-6
 da_2_105 dda_2_105 -1e0
 t_2_105 COST 1e0
 t_2_105 absp_2_105 -1e0
 t_2_105 absm_2_105 -1e0
 th_2_106 dth_2_105 1e0
 th_2_106 dth_2_106 -1e0
 th_2_106 absp_2_106 1e0
 th_2_106 absm_2_106 -1e0
 da_2_106 dda_2_105 1e0
 da_2_106 dth_2_106 1.382309853962949e-6
 da_2_106 dda_2_106 -1e0
 t_2_106 COST 1e0
 t_2_106 absp_2_106 -1e0
 t_2_106 absm_2_106 -1e0
 th_2_107 dth_2_106 1e0
 th_2_107 dth_2_107 -1e0
 th_2_107 absp_2_107 1e0
 th_2_107 absm_2_107 -1e0
 da_2_107 dda_2_106 1e0
 da_2_107 dth_2_107 1.382309853962949e-6
 da_2_107 dda_2_107 -1e0
 t_2_107 COST 1e0
 t_2_107 absp_2_107 -1e0
 t_2_107 absm_2_107 -1e0
 th_2_108 dth_2_107 1e0
 th_2_108 dth_2_108 -1e0
 th_2_108 absp_2_108 1e0
 th_2_108 absm_2_108 -1e0
 da_2_108 dda_2_107 1e0
 da_2_108 dth_2_108 1.382309853962949e-6
 da_2_108 dda_2_108 -1e0
 t_2_108 COST 1e0
 t_2_108 absp_2_108 -1e0
 t_2_108 absm_2_108 -1e0
 th_2_109 dth_2_108 1e0
 th_2_109 dth_2_109 -1e0
 th_2_109 absp_2_109 1e0
 th_2_109 absm_2_109 -1e0
 da_2_109 dda_2_108 1e0
 da_2_109 dth_2_109 1.382309853962949e-6
 da_2_109 dda_2_109 -1e0
 t_2_109 COST 1e0
 t_2_109 absp_2_109 -1e0
 t_2_109 absm_2_109 -1e0
 th_2_110 dth_2_109 1e0
 th_2_110 dth_2_110 -1e0
 th_2_110 absp_2_110 1e0
 th_2_110 absm_2_110 -1e0
 da_2_110 dda_2_109 1e0
 da_2_110 dth_2_110 1.382309853962949e-6
 da_2_110 dda_2_110 -1e0
 t_2_110 COST 1e0
 t_2_110 absp_2_110 -1e0
 t_2_110 absm_2_110 -1e0
 th_2_111 dth_2_110 1e0
 th_2_111 dth_2_111 -1e0
 th_2_111 absp_2_111 1e0
 th_2_111 absm_2_111 -1e0
 da_2_111 dda_2_110 1e0
 da_2_111 dth_2_111 1.382309853962949e-6
 da_2_111 dda_2_111 -1e0
 t_2_111 COST 1e0
 t_2_111 absp_2_111 -1e0
 t_2_111 absm_2_111 -1e0
 th_2_112 dth_2_111 1e0
 th_2_112 dth_2_112 -1e0
 th_2_112 absp_2_112 1e0
 th_2_112 absm_2_112 -1e0
 da_2_112 dda_2_111 1e0
 da_2_112 dth_2_112 1.382309853962949e-6
 da_2_112 dda_2_112 -1e0
 t_2_112 COST 1e0
 t_2_112 absp_2_112 -1e0
 t_2_112 absm_2_112 -1e0
 th_2_113 dth_2_112 1e0
 th_2_113 dth_2_113 -1e0
 th_2_113 absp_2_113 1e0
 th_2_113 absm_2_113 -1e0
 da_2_113 dda_2_112 1e0
 da_2_113 dth_2_113 1.382309853962949e-6
 da_2_113 dda_2_113 -1e0
 t_2_113 COST 1e0
 t_2_113 absp_2_113 -1e0
 t_2_113 absm_2_113 -1e0
 th_2_114 dth_2_113 1e0
 th_2_114 dth_2_114 -1e0
 th_2_114 absp_2_114 1e0
 th_2_114 absm_2_114 -1e0
 da_2_114 dda_2_113 1e0
 da_2_114 dth_2_114 1.382309853962949e-6
 da_2_114 dda_2_114 -1e0
 t_2_114 COST 1e0
 t_2_114 absp_2_114 -1e0
 t_2_114 absm_2_114 -1e0
 th_2_115 dth_2_114 1e0
 th_2_115 dth_2_115 -1e0
 th_2_115 absp_2_115 1e0
 th_2_115 absm_2_115 -1e0
 da_2_115 dda_2_114 1e0
 da_2_115 dth_2_115 1.382309853962949e-6
 da_2_115 dda_2_115 -1e0
 t_2_115 COST 1e0
 t_2_115 absp_2_115 -1e0
 t_2_115 absm_2_115 -1e0
 th_2_116 dth_2_115 1e0
 th_2_116 dth_2_116 -1e0
 th_2_116 absp_2_116 1e0
 th_2_116 absm_2_116 -1e0
 da_2_116 dda_2_115 1e0
 da_2_116 dth_2_116 1.382309853962949e-6
 da_2_116 dda_2_116 -1e0
 t_2_116 COST 1e0
 t_2_116 absp_2_116 -1e0
 t_2_116 absm_2_116 -1e0
 th_2_117 dth_2_116 1e0
 th_2_117 dth_2_117 -1e0
 th_2_117 absp_2_117 1e0
 th_2_117 absm_2_117 -1e0
 da_2_117 dda_2_116 1e0
 da_2_117 dth_2_117 1.382309853962949e-6
 da_2_117 dda_2_117 -1e0
 t_2_117 COST 1e0
 t_2_117 absp_2_117 -1e0
 t_2_117 absm_2_117 -1e0
 th_2_118 dth_2_117 1e0
 th_2_118 dth_2_118 -1e0
 th_2_118 absp_2_118 1e0
 th_2_118 absm_2_118 -1e0
 da_2_118 dda_2_117 1e0
 da_2_118 dth_2_118 1.382309853962949e-6
 da_2_118 dda_2_118 -1e0
 t_2_118 COST 1e0
 t_2_118 absp_2_118 -1e0
 t_2_118 absm_2_118 -1e0
 th_2_119 dth_2_118 1e0
 th_2_119 dth_2_119 -1e0
 th_2_119 absp_2_119 1e0
 th_2_119 absm_2_119 -1e0
 da_2_119 dda_2_118 1e0
 da_2_119 dth_2_119 1.382309853962949e-6
 da_2_119 dda_2_119 -1e0
 t_2_119 COST 1e0
 t_2_119 absp_2_119 -1e0
 t_2_119 absm_2_119 -1e0
 th_2_120 dth_2_119 1e0
 th_2_120 dth_2_120 -1e0
 th_2_120 absp_2_120 1e0
 th_2_120 absm_2_120 -1e0
 da_2_120 dda_2_119 1e0
 da_2_120 dth_2_120 1.382309853962949e-6
 da_2_120 dda_2_120 -1e0
 t_2_120 COST 1e0
 t_2_120 absp_2_120 -1e0
 t_2_120 absm_2_120 -1e0
 th_2_121 dth_2_120 1e0
 th_2_121 dth_2_121 -1e0
 th_2_121 absp_2_121 1e0
 th_2_121 absm_2_121 -1e0
 da_2_121 dda_2_120 1e0
 da_2_121 dth_2_121 1.382309853962949e-6
 da_2_121 dda_2_121 -1e0
 t_2_121 COST 1e0
 t_2_121 absp_2_121 -1e0
 t_2_121 absm_2_121 -1e0
 th_2_122 dth_2_121 1e0
 th_2_122 dth_2_122 -1e0
 th_2_122 absp_2_122 1e0
 th_2_122 absm_2_122 -1e0
 da_2_122 dda_2_121 1e0
 da_2_122 dth_2_122 1.382309853962949e-6
 da_2_122 dda_2_122 -1e0
 t_2_122 COST 1e0
 t_2_122 absp_2_122 -1e0
 t_2_122 absm_2_122 -1e0
 th_2_123 dth_2_122 1e0
 th_2_123 dth_2_123 -1e0
 th_2_123 absp_2_123 1e0
 th_2_123 absm_2_123 -1e0
 da_2_123 dda_2_122 1e0
 da_2_123 dth_2_123 1.382309853962949e-6
 da_2_123 dda_2_123 -1e0
 t_2_123 COST 1e0
 t_2_123 absp_2_123 -1e0
 t_2_123 absm_2_123 -1e0
 th_2_124 dth_2_123 1e0
 th_2_124 dth_2_124 -1e0
 th_2_124 absp_2_124 1e0
 th_2_124 absm_2_124 -1e0
 da_2_124 dda_2_123 1e0
 da_2_124 dth_2_124 1.382309853962949e-6
 da_2_124 dda_2_124 -1e0
 t_2_124 COST 1e0
 t_2_124 absp_2_124 -1e0
 t_2_124 absm_2_124 -1e0
 th_2_125 dth_2_124 1e0
 th_2_125 dth_2_125 -1e0
 th_2_125 absp_2_125 1e0
 th_2_125 absm_2_125 -1e0
 da_2_125 dda_2_124 1e0
 da_2_125 dth_2_125 1.382309853962949e-6
 da_2_125 dda_2_125 -1e0
 t_2_125 COST 1e0
 t_2_125 absp_2_125 -1e0
 t_2_125 absm_2_125 -1e0
 th_2_126 dth_2_125 1e0
 th_2_126 dth_2_126 -1e0
 th_2_126 absp_2_126 1e0
 th_2_126 absm_2_126 -1e0
 da_2_126 dda_2_125 1e0
 da_2_126 dth_2_126 1.382309853962949e-6
 da_2_126 dda_2_126 -1e0
 t_2_126 COST 1e0
 t_2_126 absp_2_126 -1e0
 t_2_126 absm_2_126 -1e0
 th_2_127 dth_2_126 1e0
 th_2_127 dth_2_127 -1e0
 th_2_127 absp_2_127 1e0
 th_2_127 absm_2_127 -1e0
 da_2_127 dda_2_126 1e0
 da_2_127 dth_2_127 1.382309853962949e-6
 da_2_127 dda_2_127 -1e0
 t_2_127 COST 1e0
 t_2_127 absp_2_127 -1e0
 t_2_127 absm_2_127 -1e0
 th_2_128 dth_2_127 1e0
 th_2_128 dth_2_128 -1e0
 th_2_128 absp_2_128 1e0
 th_2_128 absm_2_128 -1e0
 da_2_128 dda_2_127 1e0
 da_2_128 dth_2_128 1.382309853962949e-6
 da_2_128 dda_2_128 -1e0
 t_2_128 COST 1e0
 t_2_128 absp_2_128 -1e0
 t_2_128 absm_2_128 -1e0
 th_2_129 dth_2_128 1e0
 th_2_129 dth_2_129 -1e0
 th_2_129 absp_2_129 1e0
 th_2_129 absm_2_129 -1e0
 da_2_129 dda_2_128 1e0
 da_2_129 dth_2_129 1.382309853962949e-6
 da_2_129 dda_2_129 -1e0
 t_2_129 COST 1e0
 t_2_129 absp_2_129 -1e0
 t_2_129 absm_2_129 -1e0
 th_2_130 dth_2_129 1e0
 th_2_130 dth_2_130 -1e0
 th_2_130 absp_2_130 1e0
 th_2_130 absm_2_130 -1e0
 da_2_130 dda_2_129 1e0
 da_2_130 dth_2_130 1.382309853962949e-6
 da_2_130 dda_2_130 -1e0
 t_2_130 COST 1e0
 t_2_130 absp_2_130 -1e0
 t_2_130 absm_2_130 -1e0
 th_2_131 dth_2_130 1e0
 th_2_131 dth_2_131 -1e0
 th_2_131 absp_2_131 1e0
 th_2_131 absm_2_131 -1e0
 da_2_131 dda_2_130 1e0
 da_2_131 dth_2_131 1.382309853962949e-6
 da_2_131 dda_2_131 -1e0
 t_2_131 COST 1e0
 t_2_131 absp_2_131 -1e0
 t_2_131 absm_2_131 -1e0
 th_2_132 dth_2_131 1e0
 th_2_132 dth_2_132 -1e0
 th_2_132 absp_2_132 1e0
 th_2_132 absm_2_132 -1e0
 da_2_132 dda_2_131 1e0
 da_2_132 dth_2_132 1.382309853962949e-6
 da_2_132 dda_2_132 -1e0
 t_2_132 COST 1e0
 t_2_132 absp_2_132 -1e0
 t_2_132 absm_2_132 -1e0
 th_2_133 dth_2_132 1e0
 th_2_133 dth_2_133 -1e0
 th_2_133 absp_2_133 1e0
 th_2_133 absm_2_133 -1e0
 da_2_133 dda_2_132 1e0
 da_2_133 dth_2_133 1.382309853962949e-6
 da_2_133 dda_2_133 -1e0
 t_2_133 COST 1e0
 t_2_133 absp_2_133 -1e0
 t_2_133 absm_2_133 -1e0
 th_2_134 dth_2_133 1e0
 th_2_134 dth_2_134 -1e0
 th_2_134 absp_2_134 1e0
 th_2_134 absm_2_134 -1e0
 da_2_134 dda_2_133 1e0
 da_2_134 dth_2_134 1.382309853962949e-6
 da_2_134 dda_2_134 -1e0
 t_2_134 COST 1e0
 t_2_134 absp_2_134 -1e0
 t_2_134 absm_2_134 -1e0
 th_2_135 dth_2_134 1e0
 th_2_135 dth_2_135 -1e0
 th_2_135 absp_2_135 1e0
 th_2_135 absm_2_135 -1e0
 da_2_135 dda_2_134 1e0
 da_2_135 dth_2_135 1.382309853962949e-6
 da_2_135 dda_2_135 -1e0
 t_2_135 COST 1e0
 t_2_135 absp_2_135 -1e0
 t_2_135 absm_2_135 -1e0
 th_2_136 dth_2_135 1e0
 th_2_136 dth_2_136 -1e0
 th_2_136 absp_2_136 1e0
 th_2_136 absm_2_136 -1e0
 da_2_136 dda_2_135 1e0
 da_2_136 dth_2_136 1.382309853962949e-6
 da_2_136 dda_2_136 -1e0
 t_2_136 COST 1e0
 t_2_136 absp_2_136 -1e0
 t_2_136 absm_2_136 -1e0
 th_2_137 dth_2_136 1e0
 th_2_137 dth_2_137 -1e0
 th_2_137 absp_2_137 1e0
 th_2_137 absm_2_137 -1e0
 da_2_137 dda_2_136 1e0
 da_2_137 dth_2_137 1.382309853962949e-6
 da_2_137 dda_2_137 -1e0
 t_2_137 COST 1e0
 t_2_137 absp_2_137 -1e0
 t_2_137 absm_2_137 -1e0
 th_2_138 dth_2_137 1e0
 th_2_138 dth_2_138 -1e0
 th_2_138 absp_2_138 1e0
 th_2_138 absm_2_138 -1e0
 da_2_138 dda_2_137 1e0
 da_2_138 dth_2_138 1.382309853962949e-6
 da_2_138 dda_2_138 -1e0
 t_2_138 COST 1e0
 t_2_138 absp_2_138 -1e0
 t_2_138 absm_2_138 -1e0
 th_2_139 dth_2_138 1e0
 th_2_139 dth_2_139 -1e0
 th_2_139 absp_2_139 1e0
 th_2_139 absm_2_139 -1e0
 da_2_139 dda_2_138 1e0
 da_2_139 dth_2_139 1.382309853962949e-6
 da_2_139 dda_2_139 -1e0
 t_2_139 COST 1e0
 t_2_139 absp_2_139 -1e0
 t_2_139 absm_2_139 -1e0
 th_2_140 dth_2_139 1e0
 th_2_140 dth_2_140 -1e0
 th_2_140 absp_2_140 1e0
 th_2_140 absm_2_140 -1e0
 da_2_140 dda_2_139 1e0
 da_2_140 dth_2_140 1.382309853962949e-6
 da_2_140 dda_2_140 -1e0
 t_2_140 COST 1e0
 t_2_140 absp_2_140 -1e0
 t_2_140 absm_2_140 -1e0
 th_2_141 dth_2_140 1e0
 th_2_141 dth_2_141 -1e0
 th_2_141 absp_2_141 1e0
 th_2_141 absm_2_141 -1e0
 da_2_141 dda_2_140 1e0
 da_2_141 dth_2_141 1.382309853962949e-6
 da_2_141 dda_2_141 -1e0
 t_2_141 COST 1e0
 t_2_141 absp_2_141 -1e0
 t_2_141 absm_2_141 -1e0
 th_2_142 dth_2_141 1e0
 th_2_142 dth_2_142 -1e0
 th_2_142 absp_2_142 1e0
 th_2_142 absm_2_142 -1e0
 da_2_142 dda_2_141 1e0
 da_2_142 dth_2_142 1.382309853962949e-6
 da_2_142 dda_2_142 -1e0
 t_2_142 COST 1e0
 t_2_142 absp_2_142 -1e0
 t_2_142 absm_2_142 -1e0
 th_2_143 dth_2_142 1e0
 th_2_143 dth_2_143 -1e0
 th_2_143 absp_2_143 1e0
 th_2_143 absm_2_143 -1e0
 da_2_143 dda_2_142 1e0
 da_2_143 dth_2_143 1.382309853962949e-6
 da_2_143 dda_2_143 -1e0
 t_2_143 COST 1e0
 t_2_143 absp_2_143 -1e0
 t_2_143 absm_2_143 -1e0
 th_2_144 dth_2_143 1e0
 th_2_144 dth_2_144 -1e0
 th_2_144 absp_2_144 1e0
 th_2_144 absm_2_144 -1e0
 da_2_144 dda_2_143 1e0
 da_2_144 dth_2_144 1.382309853962949e-6
 da_2_144 dda_2_144 -1e0
 t_2_144 COST 1e0
 t_2_144 absp_2_144 -1e0
 t_2_144 absm_2_144 -1e0
 th_2_145 dth_2_144 1e0
 th_2_145 dth_2_145 -1e0
 th_2_145 absp_2_145 1e0
 th_2_145 absm_2_145 -1e0
 da_2_145 dda_2_144 1e0
 da_2_145 dth_2_145 1.382309853962949e-6
 da_2_145 dda_2_145 -1e0
 t_2_145 COST 1e0
 t_2_145 absp_2_145 -1e0
 t_2_145 absm_2_145 -1e0
 th_2_146 dth_2_145 1e0
 th_2_146 dth_2_146 -1e0
 th_2_146 absp_2_146 1e0
 th_2_146 absm_2_146 -1e0
 da_2_146 dda_2_145 1e0
 da_2_146 dth_2_146 1.382309853962949e-6
 da_2_146 dda_2_146 -1e0
 t_2_146 COST 1e0
 t_2_146 absp_2_146 -1e0
 t_2_146 absm_2_146 -1e0
 th_2_147 dth_2_146 1e0
 th_2_147 dth_2_147 -1e0
 th_2_147 absp_2_147 1e0
 th_2_147 absm_2_147 -1e0
 da_2_147 dda_2_146 1e0
 da_2_147 dth_2_147 1.382309853962949e-6
 da_2_147 dda_2_147 -1e0
 t_2_147 COST 1e0
 t_2_147 absp_2_147 -1e0
 t_2_147 absm_2_147 -1e0
 th_2_148 dth_2_147 1e0
 th_2_148 dth_2_148 -1e0
 th_2_148 absp_2_148 1e0
 th_2_148 absm_2_148 -1e0
 da_2_148 dda_2_147 1e0
 da_2_148 dth_2_148 1.382309853962949e-6
 da_2_148 dda_2_148 -1e0
 t_2_148 COST 1e0
 t_2_148 absp_2_148 -1e0
 t_2_148 absm_2_148 -1e0
 th_2_149 dth_2_148 1e0
 th_2_149 dth_2_149 -1e0
 th_2_149 absp_2_149 1e0
 th_2_149 absm_2_149 -1e0
 da_2_149 dda_2_148 1e0
 da_2_149 dth_2_149 1.382309853962949e-6
 da_2_149 dda_2_149 -1e0
 t_2_149 COST 1e0
 t_2_149 absp_2_149 -1e0
 t_2_149 absm_2_149 -1e0
 th_2_150 dth_2_149 1e0
 th_2_150 dth_2_150 -1e0
 th_2_150 absp_2_150 1e0
 th_2_150 absm_2_150 -1e0
 da_2_150 dda_2_149 1e0
 da_2_150 dth_2_150 1.382309853962949e-6
 da_2_150 dda_2_150 -1e0
 t_2_150 COST 1e0
 t_2_150 absp_2_150 -1e0
 t_2_150 absm_2_150 -1e0
 th_2_151 dth_2_150 1e0
 th_2_151 dth_2_151 -1e0
 th_2_151 absp_2_151 1e0
 th_2_151 absm_2_151 -1e0
 da_2_151 dda_2_150 1e0
 da_2_151 dth_2_151 1.382309853962949e-6
 da_2_151 dda_2_151 -1e0
 t_2_151 COST 1e0
 t_2_151 absp_2_151 -1e0
 t_2_151 absm_2_151 -1e0
 th_2_152 dth_2_151 1e0
 th_2_152 dth_2_152 -1e0
 th_2_152 absp_2_152 1e0
 th_2_152 absm_2_152 -1e0
 da_2_152 dda_2_151 1e0
 da_2_152 dth_2_152 1.382309853962949e-6
 da_2_152 dda_2_152 -1e0
 t_2_152 COST 1e0
 t_2_152 absp_2_152 -1e0
 t_2_152 absm_2_152 -1e0
 th_2_153 dth_2_152 1e0
 th_2_153 dth_2_153 -1e0
 th_2_153 absp_2_153 1e0
 th_2_153 absm_2_153 -1e0
 da_2_153 dda_2_152 1e0
 da_2_153 dth_2_153 1.382309853962949e-6
 da_2_153 dda_2_153 -1e0
 t_2_153 COST 1e0
 t_2_153 absp_2_153 -1e0
 t_2_153 absm_2_153 -1e0
 th_2_154 dth_2_153 1e0
 th_2_154 dth_2_154 -1e0
 th_2_154 absp_2_154 1e0
 th_2_154 absm_2_154 -1e0
 da_2_154 dda_2_153 1e0
 da_2_154 dth_2_154 1.382309853962949e-6
 da_2_154 dda_2_154 -1e0
 t_2_154 COST 1e0
 t_2_154 absp_2_154 -1e0
 t_2_154 absm_2_154 -1e0
 th_2_155 dth_2_154 1e0
 th_2_155 dth_2_155 -1e0
 th_2_155 absp_2_155 1e0
 th_2_155 absm_2_155 -1e0
 da_2_155 dda_2_154 1e0
 da_2_155 dth_2_155 1.382309853962949e-6
 da_2_155 dda_2_155 -1e0
 t_2_155 COST 1e0
 t_2_155 absp_2_155 -1e0
 t_2_155 absm_2_155 -1e0
 th_2_156 dth_2_155 1e0
 th_2_156 dth_2_156 -1e0
 th_2_156 absp_2_156 1e0
 th_2_156 absm_2_156 -1e0
 da_2_156 dda_2_155 1e0
 da_2_156 dth_2_156 1.382309853962949e-6
 da_2_156 dda_2_156 -1e0
 t_2_156 COST 1e0
 t_2_156 absp_2_156 -1e0
 t_2_156 absm_2_156 -1e0
 th_2_157 dth_2_156 1e0
 th_2_157 dth_2_157 -1e0
 th_2_157 absp_2_157 1e0
 th_2_157 absm_2_157 -1e0
 da_2_157 dda_2_156 1e0
 da_2_157 dth_2_157 1.382309853962949e-6
 da_2_157 dda_2_157 -1e0
 t_2_157 COST 1e0
 t_2_157 absp_2_157 -1e0
 t_2_157 absm_2_157 -1e0
 th_2_158 dth_2_157 1e0
 th_2_158 dth_2_158 -1e0
 th_2_158 absp_2_158 1e0
 th_2_158 absm_2_158 -1e0
 da_2_158 dda_2_157 1e0
 da_2_158 dth_2_158 1.382309853962949e-6
 da_2_158 dda_2_158 -1e0
 t_2_158 COST 1e0
 t_2_158 absp_2_158 -1e0
 t_2_158 absm_2_158 -1e0
 th_2_159 dth_2_158 1e0
 th_2_159 dth_2_159 -1e0
 th_2_159 absp_2_159 1e0
 th_2_159 absm_2_159 -1e0
 da_2_159 dda_2_158 1e0
 da_2_159 dth_2_159 1.382309853962949e-6
 da_2_159 dda_2_159 -1e0
 t_2_159 COST 1e0
 t_2_159 absp_2_159 -1e0
 t_2_159 absm_2_159 -1e0
 th_2_160 dth_2_159 1e0
 th_2_160 dth_2_160 -1e0
 th_2_160 absp_2_160 1e0
 th_2_160 absm_2_160 -1e0
 da_2_160 dda_2_159 1e0
 da_2_160 dth_2_160 1.382309853962949e-6
 da_2_160 dda_2_160 -1e0
 t_2_160 COST 1e0
 t_2_160 absp_2_160 -1e0
 t_2_160 absm_2_160 -1e0
 th_2_161 dth_2_160 1e0
 th_2_161 dth_2_161 -1e0
 th_2_161 absp_2_161 1e0
 th_2_161 absm_2_161 -1e0
 da_2_161 dda_2_160 1e0
 da_2_161 dth_2_161 1.382309853962949e-6
 da_2_161 dda_2_161 -1e0
 t_2_161 COST 1e0
 t_2_161 absp_2_161 -1e0
 t_2_161 absm_2_161 -1e0
 th_2_162 dth_2_161 1e0
 th_2_162 dth_2_162 -1e0
 th_2_162 absp_2_162 1e0
 th_2_162 absm_2_162 -1e0
 da_2_162 dda_2_161 1e0
 da_2_162 dth_2_162 1.382309853962949e-6
 da_2_162 dda_2_162 -1e0
 t_2_162 COST 1e0
 t_2_162 absp_2_162 -1e0
 t_2_162 absm_2_162 -1e0
 th_2_163 dth_2_162 1e0
 th_2_163 dth_2_163 -1e0
 th_2_163 absp_2_163 1e0
 th_2_163 absm_2_163 -1e0
 da_2_163 dda_2_162 1e0
 da_2_163 dth_2_163 1.382309853962949e-6
 da_2_163 dda_2_163 -1e0
 t_2_163 COST 1e0
 t_2_163 absp_2_163 -1e0
 t_2_163 absm_2_163 -1e0
 th_2_164 dth_2_163 1e0
 th_2_164 dth_2_164 -1e0
 th_2_164 absp_2_164 1e0
 th_2_164 absm_2_164 -1e0
 da_2_164 dda_2_163 1e0
 da_2_164 dth_2_164 1.382309853962949e-6
 da_2_164 dda_2_164 -1e0
 t_2_164 COST 1e0
 t_2_164 absp_2_164 -1e0
 t_2_164 absm_2_164 -1e0
 th_2_165 dth_2_164 1e0
 th_2_165 dth_2_165 -1e0
 th_2_165 absp_2_165 1e0
 th_2_165 absm_2_165 -1e0
 da_2_165 dda_2_164 1e0
 da_2_165 dth_2_165 1.382309853962949e-6
 da_2_165 dda_2_165 -1e0
 t_2_165 COST 1e0
 t_2_165 absp_2_165 -1e0
 t_2_165 absm_2_165 -1e0
 th_2_166 dth_2_165 1e0
 th_2_166 dth_2_166 -1e0
 th_2_166 absp_2_166 1e0
 th_2_166 absm_2_166 -1e0
 da_2_166 dda_2_165 1e0
 da_2_166 dth_2_166 1.382309853962949e-6
 da_2_166 dda_2_166 -1e0
 t_2_166 COST 1e0
 t_2_166 absp_2_166 -1e0
 t_2_166 absm_2_166 -1e0
 th_2_167 dth_2_166 1e0
 th_2_167 dth_2_167 -1e0
 th_2_167 absp_2_167 1e0
 th_2_167 absm_2_167 -1e0
 da_2_167 dda_2_166 1e0
 da_2_167 dth_2_167 1.382309853962949e-6
 da_2_167 dda_2_167 -1e0
 t_2_167 COST 1e0
 t_2_167 absp_2_167 -1e0
 t_2_167 absm_2_167 -1e0
 th_2_168 dth_2_167 1e0
 th_2_168 dth_2_168 -1e0
 th_2_168 absp_2_168 1e0
 th_2_168 absm_2_168 -1e0
 da_2_168 dda_2_167 1e0
 da_2_168 dth_2_168 1.382309853962949e-6
 da_2_168 dda_2_168 -1e0
 t_2_168 COST 1e0
 t_2_168 absp_2_168 -1e0
 t_2_168 absm_2_168 -1e0
 th_2_169 dth_2_168 1e0
 th_2_169 dth_2_169 -1e0
 th_2_169 absp_2_169 1e0
 th_2_169 absm_2_169 -1e0
 da_2_169 dda_2_168 1e0
 da_2_169 dth_2_169 1.382309853962949e-6
 da_2_169 dda_2_169 -1e0
 t_2_169 COST 1e0
 t_2_169 absp_2_169 -1e0
 t_2_169 absm_2_169 -1e0
 th_2_170 dth_2_169 1e0
 th_2_170 dth_2_170 -1e0
 th_2_170 absp_2_170 1e0
 th_2_170 absm_2_170 -1e0
 da_2_170 dda_2_169 1e0
 da_2_170 dth_2_170 1.382309853962949e-6
 da_2_170 dda_2_170 -1e0
 t_2_170 COST 1e0
 t_2_170 absp_2_170 -1e0
 t_2_170 absm_2_170 -1e0
 th_2_171 dth_2_170 1e0
 th_2_171 dth_2_171 -1e0
 th_2_171 absp_2_171 1e0
 th_2_171 absm_2_171 -1e0
 da_2_171 dda_2_170 1e0
 da_2_171 dth_2_171 1.382309853962949e-6
 da_2_171 dda_2_171 -1e0
 t_2_171 COST 1e0
 t_2_171 absp_2_171 -1e0
 t_2_171 absm_2_171 -1e0
 th_2_172 dth_2_171 1e0
 th_2_172 dth_2_172 -1e0
 th_2_172 absp_2_172 1e0
 th_2_172 absm_2_172 -1e0
 da_2_172 dda_2_171 1e0
 da_2_172 dth_2_172 1.382309853962949e-6
 da_2_172 dda_2_172 -1e0
 t_2_172 COST 1e0
 t_2_172 absp_2_172 -1e0
 t_2_172 absm_2_172 -1e0
 th_2_173 dth_2_172 1e0
 th_2_173 dth_2_173 -1e0
 th_2_173 absp_2_173 1e0
 th_2_173 absm_2_173 -1e0
 da_2_173 dda_2_172 1e0
 da_2_173 dth_2_173 1.382309853962949e-6
 da_2_173 dda_2_173 -1e0
 t_2_173 COST 1e0
 t_2_173 absp_2_173 -1e0
 t_2_173 absm_2_173 -1e0
 th_2_174 dth_2_173 1e0
 th_2_174 dth_2_174 -1e0
 th_2_174 absp_2_174 1e0
 th_2_174 absm_2_174 -1e0
 da_2_174 dda_2_173 1e0
 da_2_174 dth_2_174 1.382309853962949e-6
 da_2_174 dda_2_174 -1e0
 t_2_174 COST 1e0
 t_2_174 absp_2_174 -1e0
 t_2_174 absm_2_174 -1e0
 th_2_175 dth_2_174 1e0
 th_2_175 dth_2_175 -1e0
 th_2_175 absp_2_175 1e0
 th_2_175 absm_2_175 -1e0
 da_2_175 dda_2_174 1e0
 da_2_175 dth_2_175 1.382309853962949e-6
 da_2_175 dda_2_175 -1e0
 t_2_175 COST 1e0
 t_2_175 absp_2_175 -1e0
 t_2_175 absm_2_175 -1e0
 th_2_176 dth_2_175 1e0
 th_2_176 dth_2_176 -1e0
 th_2_176 absp_2_176 1e0
 th_2_176 absm_2_176 -1e0
 da_2_176 dda_2_175 1e0
 da_2_176 dth_2_176 1.382309853962949e-6
 da_2_176 dda_2_176 -1e0
 t_2_176 COST 1e0
 t_2_176 absp_2_176 -1e0
 t_2_176 absm_2_176 -1e0
 th_2_177 dth_2_176 1e0
 th_2_177 dth_2_177 -1e0
 th_2_177 absp_2_177 1e0
 th_2_177 absm_2_177 -1e0
 da_2_177 dda_2_176 1e0
 da_2_177 dth_2_177 1.382309853962949e-6
 da_2_177 dda_2_177 -1e0
 t_2_177 COST 1e0
 t_2_177 absp_2_177 -1e0
 t_2_177 absm_2_177 -1e0
 th_2_178 dth_2_177 1e0
 th_2_178 dth_2_178 -1e0
 th_2_178 absp_2_178 1e0
 th_2_178 absm_2_178 -1e0
 da_2_178 dda_2_177 1e0
 da_2_178 dth_2_178 1.382309853962949e-6
 da_2_178 dda_2_178 -1e0
 t_2_178 COST 1e0
 t_2_178 absp_2_178 -1e0
 t_2_178 absm_2_178 -1e0
 th_2_179 dth_2_178 1e0
 th_2_179 dth_2_179 -1e0
 th_2_179 absp_2_179 1e0
 th_2_179 absm_2_179 -1e0
 da_2_179 dda_2_178 1e0
 da_2_179 dth_2_179 1.382309853962949e-6
 da_2_179 dda_2_179 -1e0
 t_2_179 COST 1e0
 t_2_179 absp_2_179 -1e0
 t_2_179 absm_2_179 -1e0
 th_2_180 dth_2_179 1e0
 th_2_180 dth_2_180 -1e0
 th_2_180 absp_2_180 1e0
 th_2_180 absm_2_180 -1e0
 da_2_180 dda_2_179 1e0
 da_2_180 dth_2_180 1.382309853962949e-6
 da_2_180 dda_2_180 -1e0
 t_2_180 COST 1e0
 t_2_180 absp_2_180 -1e0
 t_2_180 absm_2_180 -1e0
 th_2_181 dth_2_180 1e0
 th_2_181 dth_2_181 -1e0
 th_2_181 absp_2_181 1e0
 th_2_181 absm_2_181 -1e0
 da_2_181 dda_2_180 1e0
 da_2_181 dth_2_181 1.382309853962949e-6
 da_2_181 dda_2_181 -1e0
 t_2_181 COST 1e0
 t_2_181 absp_2_181 -1e0
 t_2_181 absm_2_181 -1e0
 th_2_182 dth_2_181 1e0
 th_2_182 dth_2_182 -1e0
 th_2_182 absp_2_182 1e0
 th_2_182 absm_2_182 -1e0
 da_2_182 dda_2_181 1e0
 da_2_182 dth_2_182 1.382309853962949e-6
 da_2_182 dda_2_182 -1e0
 t_2_182 COST 1e0
 t_2_182 absp_2_182 -1e0
 t_2_182 absm_2_182 -1e0
 th_2_183 dth_2_182 1e0
 th_2_183 dth_2_183 -1e0
 th_2_183 absp_2_183 1e0
 th_2_183 absm_2_183 -1e0
 da_2_183 dda_2_182 1e0
 da_2_183 dth_2_183 1.382309853962949e-6
 da_2_183 dda_2_183 -1e0
 t_2_183 COST 1e0
 t_2_183 absp_2_183 -1e0
 t_2_183 absm_2_183 -1e0
 th_2_184 dth_2_183 1e0
 th_2_184 dth_2_184 -1e0
 th_2_184 absp_2_184 1e0
 th_2_184 absm_2_184 -1e0
 da_2_184 dda_2_183 1e0
 da_2_184 dth_2_184 1.382309853962949e-6
 da_2_184 dda_2_184 -1e0
 t_2_184 COST 1e0
 t_2_184 absp_2_184 -1e0
 t_2_184 absm_2_184 -1e0
 th_2_185 dth_2_184 1e0
 th_2_185 dth_2_185 -1e0
 th_2_185 absp_2_185 1e0
 th_2_185 absm_2_185 -1e0
 da_2_185 dda_2_184 1e0
 da_2_185 dth_2_185 1.382309853962949e-6
 da_2_185 dda_2_185 -1e0
 t_2_185 COST 1e0
 t_2_185 absp_2_185 -1e0
 t_2_185 absm_2_185 -1e0
 th_2_186 dth_2_185 1e0
 th_2_186 dth_2_186 -1e0
 th_2_186 absp_2_186 1e0
 th_2_186 absm_2_186 -1e0
 da_2_186 dda_2_185 1e0
 da_2_186 dth_2_186 1.382309853962949e-6
 da_2_186 dda_2_186 -1e0
 t_2_186 COST 1e0
 t_2_186 absp_2_186 -1e0
 t_2_186 absm_2_186 -1e0
 th_2_187 dth_2_186 1e0
 th_2_187 dth_2_187 -1e0
 th_2_187 absp_2_187 1e0
 th_2_187 absm_2_187 -1e0
 da_2_187 dda_2_186 1e0
 da_2_187 dth_2_187 1.382309853962949e-6
 da_2_187 dda_2_187 -1e0
 t_2_187 COST 1e0
 t_2_187 absp_2_187 -1e0
 t_2_187 absm_2_187 -1e0
 th_2_188 dth_2_187 1e0
 th_2_188 dth_2_188 -1e0
 th_2_188 absp_2_188 1e0
 th_2_188 absm_2_188 -1e0
 da_2_188 dda_2_187 1e0
 da_2_188 dth_2_188 1.382309853962949e-6
 da_2_188 dda_2_188 -1e0
 t_2_188 COST 1e0
 t_2_188 absp_2_188 -1e0
 t_2_188 absm_2_188 -1e0
 th_2_189 dth_2_188 1e0
 th_2_189 dth_2_189 -1e0
 th_2_189 absp_2_189 1e0
 th_2_189 absm_2_189 -1e0
 da_2_189 dda_2_188 1e0
 da_2_189 dth_2_189 1.382309853962949e-6
 da_2_189 dda_2_189 -1e0
 t_2_189 COST 1e0
 t_2_189 absp_2_189 -1e0
 t_2_189 absm_2_189 -1e0
 th_2_190 dth_2_189 1e0
 th_2_190 dth_2_190 -1e0
 th_2_190 absp_2_190 1e0
 th_2_190 absm_2_190 -1e0
 da_2_190 dda_2_189 1e0
 da_2_190 dth_2_190 1.382309853962949e-6
 da_2_190 dda_2_190 -1e0
 t_2_190 COST 1e0
 t_2_190 absp_2_190 -1e0
 t_2_190 absm_2_190 -1e0
 th_2_191 dth_2_190 1e0
 th_2_191 dth_2_191 -1e0
 th_2_191 absp_2_191 1e0
 th_2_191 absm_2_191 -1e0
 da_2_191 dda_2_190 1e0
 da_2_191 dth_2_191 1.382309853962949e-6
 da_2_191 dda_2_191 -1e0
 t_2_191 COST 1e0
 t_2_191 absp_2_191 -1e0
 t_2_191 absm_2_191 -1e0
 th_2_192 dth_2_191 1e0
 th_2_192 dth_2_192 -1e0
 th_2_192 absp_2_192 1e0
 th_2_192 absm_2_192 -1e0
 da_2_192 dda_2_191 1e0
 da_2_192 dth_2_192 1.382309853962949e-6
 da_2_192 dda_2_192 -1e0
 t_2_192 COST 1e0
 t_2_192 absp_2_192 -1e0
 t_2_192 absm_2_192 -1e0
 th_2_193 dth_2_192 1e0
 th_2_193 dth_2_193 -1e0
 th_2_193 absp_2_193 1e0
 th_2_193 absm_2_193 -1e0
 da_2_193 dda_2_192 1e0
 da_2_193 dth_2_193 1.382309853962949e-6
 da_2_193 dda_2_193 -1e0
 t_2_193 COST 1e0
 t_2_193 absp_2_193 -1e0
 t_2_193 absm_2_193 -1e0
 th_2_194 dth_2_193 1e0
 th_2_194 dth_2_194 -1e0
 th_2_194 absp_2_194 1e0
 th_2_194 absm_2_194 -1e0
 da_2_194 dda_2_193 1e0
 da_2_194 dth_2_194 1.382309853962949e-6
 da_2_194 dda_2_194 -1e0
 t_2_194 COST 1e0
 t_2_194 absp_2_194 -1e0
 t_2_194 absm_2_194 -1e0
 th_2_195 dth_2_194 1e0
 th_2_195 dth_2_195 -1e0
 th_2_195 absp_2_195 1e0
 th_2_195 absm_2_195 -1e0
 da_2_195 dda_2_194 1e0
 da_2_195 dth_2_195 1.382309853962949e-6
 da_2_195 dda_2_195 -1e0
 t_2_195 COST 1e0
 t_2_195 absp_2_195 -1e0
 t_2_195 absm_2_195 -1e0
 th_2_196 dth_2_195 1e0
 th_2_196 dth_2_196 -1e0
 th_2_196 absp_2_196 1e0
 th_2_196 absm_2_196 -1e0
 da_2_196 dda_2_195 1e0
 da_2_196 dth_2_196 1.382309853962949e-6
 da_2_196 dda_2_196 -1e0
 t_2_196 COST 1e0
 t_2_196 absp_2_196 -1e0
 t_2_196 absm_2_196 -1e0
 th_2_197 dth_2_196 1e0
 th_2_197 dth_2_197 -1e0
 th_2_197 absp_2_197 1e0
 th_2_197 absm_2_197 -1e0
 da_2_197 dda_2_196 1e0
 da_2_197 dth_2_197 1.382309853962949e-6
 da_2_197 dda_2_197 -1e0
 t_2_197 COST 1e0
 t_2_197 absp_2_197 -1e0
 t_2_197 absm_2_197 -1e0
 th_2_198 dth_2_197 1e0
 th_2_198 dth_2_198 -1e0
 th_2_198 absp_2_198 1e0
 th_2_198 absm_2_198 -1e0
 da_2_198 dda_2_197 1e0
 da_2_198 dth_2_198 1.382309853962949e-6
 da_2_198 dda_2_198 -1e0
 t_2_198 COST 1e0
 t_2_198 absp_2_198 -1e0
 t_2_198 absm_2_198 -1e0
 th_2_199 dth_2_198 1e0
 th_2_199 dth_2_199 -1e0
 th_2_199 absp_2_199 1e0
 th_2_199 absm_2_199 -1e0
 da_2_199 dda_2_198 1e0
 da_2_199 dth_2_199 1.382309853962949e-6
 da_2_199 dda_2_199 -1e0
 t_2_199 COST 1e0
 t_2_199 absp_2_199 -1e0
 t_2_199 absm_2_199 -1e0
 th_2_200 dth_2_199 1e0
 th_2_200 dth_2_200 -1e0
 th_2_200 absp_2_200 1e0
 th_2_200 absm_2_200 -1e0
 da_2_200 dda_2_199 1e0
 da_2_200 dth_2_200 1.382309853962949e-6
 da_2_200 dda_2_200 -1e0
 t_2_200 COST 1e0
 t_2_200 absp_2_200 -1e0
 t_2_200 absm_2_200 -1e0
 th_2_201 dth_2_200 1e0
 th_2_201 dth_2_201 -1e0
 th_2_201 absp_2_201 1e0
 th_2_201 absm_2_201 -1e0
 da_2_201 dda_2_200 1e0
 da_2_201 dth_2_201 1.382309853962949e-6
 da_2_201 dda_2_201 -1e0
 t_2_201 COST 1e0
 t_2_201 absp_2_201 -1e0
 t_2_201 absm_2_201 -1e0
 th_2_202 dth_2_201 1e0
 th_2_202 dth_2_202 -1e0
 th_2_202 absp_2_202 1e0
 th_2_202 absm_2_202 -1e0
 da_2_202 dda_2_201 1e0
 da_2_202 dth_2_202 1.382309853962949e-6
 da_2_202 dda_2_202 -1e0
 t_2_202 COST 1e0
 t_2_202 absp_2_202 -1e0
 t_2_202 absm_2_202 -1e0
 th_2_203 dth_2_202 1e0
 th_2_203 dth_2_203 -1e0
 th_2_203 absp_2_203 1e0
 th_2_203 absm_2_203 -1e0
 da_2_203 dda_2_202 1e0
 da_2_203 dth_2_203 1.382309853962949e-6
 da_2_203 dda_2_203 -1e0
 t_2_203 COST 1e0
 t_2_203 absp_2_203 -1e0
 t_2_203 absm_2_203 -1e0
 th_2_204 dth_2_203 1e0
 th_2_204 dth_2_204 -1e0
 th_2_204 absp_2_204 1e0
 th_2_204 absm_2_204 -1e0
 da_2_204 dda_2_203 1e0
 da_2_204 dth_2_204 1.382309853962949e-6
 da_2_204 dda_2_204 -1e0
 t_2_204 COST 1e0
 t_2_204 absp_2_204 -1e0
 t_2_204 absm_2_204 -1e0
 th_2_205 dth_2_204 1e0
 th_2_205 dth_2_205 -1e0
 th_2_205 absp_2_205 1e0
 th_2_205 absm_2_205 -1e0
 da_2_205 dda_2_204 1e0
 da_2_205 dth_2_205 1.382309853962949e-6
 da_2_205 dda_2_205 -1e0
 t_2_205 COST 1e0
 t_2_205 absp_2_205 -1e0
 t_2_205 absm_2_205 -1e0
 th_2_206 dth_2_205 1e0
 th_2_206 dth_2_206 -1e0
 th_2_206 absp_2_206 1e0
 th_2_206 absm_2_206 -1e0
 da_2_206 dda_2_205 1e0
 da_2_206 dth_2_206 1.382309853962949e-6
 da_2_206 dda_2_206 -1e0
 t_2_206 COST 1e0
 t_2_206 absp_2_206 -1e0
 t_2_206 absm_2_206 -1e0
 th_2_207 dth_2_206 1e0
 th_2_207 dth_2_207 -1e0
 th_2_207 absp_2_207 1e0
 th_2_207 absm_2_207 -1e0
 da_2_207 dda_2_206 1e0
 da_2_207 dth_2_207 1.382309853962949e-6
 da_2_207 dda_2_207 -1e0
 t_2_207 COST 1e0
 t_2_207 absp_2_207 -1e0
 t_2_207 absm_2_207 -1e0
 th_2_208 dth_2_207 1e0
 th_2_208 dth_2_208 -1e0
 th_2_208 absp_2_208 1e0
 th_2_208 absm_2_208 -1e0
 da_2_208 dda_2_207 1e0
 da_2_208 dth_2_208 1.382309853962949e-6
 da_2_208 dda_2_208 -1e0
 t_2_208 COST 1e0
 t_2_208 absp_2_208 -1e0
 t_2_208 absm_2_208 -1e0
 th_2_209 dth_2_208 1e0
 th_2_209 dth_2_209 -1e0
 th_2_209 absp_2_209 1e0
 th_2_209 absm_2_209 -1e0
 da_2_209 dda_2_208 1e0
 da_2_209 dth_2_209 1.382309853962949e-6
 da_2_209 dda_2_209 -1e0
 t_2_209 COST 1e0
 t_2_209 absp_2_209 -1e0
 t_2_209 absm_2_209 -1e0
 th_2_210 dth_2_209 1e0
 th_2_210 dth_2_210 -1e0
 th_2_210 absp_2_210 1e0
 th_2_210 absm_2_210 -1e0
 da_2_210 dda_2_209 1e0
 da_2_210 dth_2_210 1.382309853962949e-6
 da_2_210 dda_2_210 -1e0
 t_2_210 COST 1e0
 t_2_210 absp_2_210 -1e0
 t_2_210 absm_2_210 -1e0
 th_2_211 dth_2_210 1e0
 th_2_211 dth_2_211 -1e0
 th_2_211 absp_2_211 1e0
 th_2_211 absm_2_211 -1e0
 da_2_211 dda_2_210 1e0
 da_2_211 dth_2_211 1.382309853962949e-6
 da_2_211 dda_2_211 -1e0
 t_2_211 COST 1e0
 t_2_211 absp_2_211 -1e0
 t_2_211 absm_2_211 -1e0
 th_2_212 dth_2_211 1e0
 th_2_212 dth_2_212 -1e0
 th_2_212 absp_2_212 1e0
 th_2_212 absm_2_212 -1e0
 da_2_212 dda_2_211 1e0
 da_2_212 dth_2_212 1.382309853962949e-6
 da_2_212 dda_2_212 -1e0
 t_2_212 COST 1e0
 t_2_212 absp_2_212 -1e0
 t_2_212 absm_2_212 -1e0
 th_2_213 dth_2_212 1e0
 th_2_213 dth_2_213 -1e0
 th_2_213 absp_2_213 1e0
 th_2_213 absm_2_213 -1e0
 da_2_213 dda_2_212 1e0
 da_2_213 dth_2_213 1.382309853962949e-6
 da_2_213 dda_2_213 -1e0
 t_2_213 COST 1e0
 t_2_213 absp_2_213 -1e0
 t_2_213 absm_2_213 -1e0
 th_2_214 dth_2_213 1e0
 th_2_214 dth_2_214 -1e0
 th_2_214 absp_2_214 1e0
 th_2_214 absm_2_214 -1e0
 da_2_214 dda_2_213 1e0
 da_2_214 dth_2_214 1.382309853962949e-6
 da_2_214 dda_2_214 -1e0
 t_2_214 COST 1e0
 t_2_214 absp_2_214 -1e0
 t_2_214 absm_2_214 -1e0
 th_2_215 dth_2_214 1e0
 th_2_215 dth_2_215 -1e0
 th_2_215 absp_2_215 1e0
 th_2_215 absm_2_215 -1e0
 da_2_215 dda_2_214 1e0
 da_2_215 dth_2_215 1.382309853962949e-6
 da_2_215 dda_2_215 -1e0
 t_2_215 COST 1e0
 t_2_215 absp_2_215 -1e0
 t_2_215 absm_2_215 -1e0
 th_2_216 dth_2_215 1e0
 th_2_216 dth_2_216 -1e0
 th_2_216 absp_2_216 1e0
 th_2_216 absm_2_216 -1e0
 da_2_216 dda_2_215 1e0
 da_2_216 dth_2_216 1.382309853962949e-6
 da_2_216 dda_2_216 -1e0
 t_2_216 COST 1e0
 t_2_216 absp_2_216 -1e0
 t_2_216 absm_2_216 -1e0
 th_2_217 dth_2_216 1e0
 th_2_217 dth_2_217 -1e0
 th_2_217 absp_2_217 1e0
 th_2_217 absm_2_217 -1e0
 da_2_217 dda_2_216 1e0
 da_2_217 dth_2_217 1.382309853962949e-6
 da_2_217 dda_2_217 -1e0
 t_2_217 COST 1e0
 t_2_217 absp_2_217 -1e0
 t_2_217 absm_2_217 -1e0
 th_2_218 dth_2_217 1e0
 th_2_218 dth_2_218 -1e0
 th_2_218 absp_2_218 1e0
 th_2_218 absm_2_218 -1e0
 da_2_218 dda_2_217 1e0
 da_2_218 dth_2_218 1.382309853962949e-6
 da_2_218 dda_2_218 -1e0
 t_2_218 COST 1e0
 t_2_218 absp_2_218 -1e0
 t_2_218 absm_2_218 -1e0
 th_2_219 dth_2_218 1e0
 th_2_219 dth_2_219 -1e0
 th_2_219 absp_2_219 1e0
 th_2_219 absm_2_219 -1e0
 da_2_219 dda_2_218 1e0
 da_2_219 dth_2_219 1.382309853962949e-6
 da_2_219 dda_2_219 -1e0
 t_2_219 COST 1e0
 t_2_219 absp_2_219 -1e0
 t_2_219 absm_2_219 -1e0
 th_2_220 dth_2_219 1e0
 th_2_220 dth_2_220 -1e0
 th_2_220 absp_2_220 1e0
 th_2_220 absm_2_220 -1e0
 da_2_220 dda_2_219 1e0
 da_2_220 dth_2_220 1.382309853962949e-6
 da_2_220 dda_2_220 -1e0
 t_2_220 COST 1e0
 t_2_220 absp_2_220 -1e0
 t_2_220 absm_2_220 -1e0
 th_2_221 dth_2_220 1e0
 th_2_221 dth_2_221 -1e0
 th_2_221 absp_2_221 1e0
 th_2_221 absm_2_221 -1e0
 da_2_221 dda_2_220 1e0
 da_2_221 dth_2_221 1.382309853962949e-6
 da_2_221 dda_2_221 -1e0
 t_2_221 COST 1e0
 t_2_221 absp_2_221 -1e0
 t_2_221 absm_2_221 -1e0
 th_2_222 dth_2_221 1e0
 th_2_222 dth_2_222 -1e0
 th_2_222 absp_2_222 1e0
 th_2_222 absm_2_222 -1e0
 da_2_222 dda_2_221 1e0
 da_2_222 dth_2_222 1.382309853962949e-6
 da_2_222 dda_2_222 -1e0
 t_2_222 COST 1e0
 t_2_222 absp_2_222 -1e0
 t_2_222 absm_2_222 -1e0
 th_2_223 dth_2_222 1e0
 th_2_223 dth_2_223 -1e0
 th_2_223 absp_2_223 1e0
 th_2_223 absm_2_223 -1e0
 da_2_223 dda_2_222 1e0
 da_2_223 dth_2_223 1.382309853962949e-6
 da_2_223 dda_2_223 -1e0
 t_2_223 COST 1e0
 t_2_223 absp_2_223 -1e0
 t_2_223 absm_2_223 -1e0
 th_2_224 dth_2_223 1e0
 th_2_224 dth_2_224 -1e0
 th_2_224 absp_2_224 1e0
 th_2_224 absm_2_224 -1e0
 da_2_224 dda_2_223 1e0
 da_2_224 dth_2_224 1.382309853962949e-6
 da_2_224 dda_2_224 -1e0
 t_2_224 COST 1e0
 t_2_224 absp_2_224 -1e0
 t_2_224 absm_2_224 -1e0
 th_2_225 dth_2_224 1e0
 th_2_225 dth_2_225 -1e0
 th_2_225 absp_2_225 1e0
 th_2_225 absm_2_225 -1e0
 da_2_225 dda_2_224 1e0
 da_2_225 dth_2_225 1.382309853962949e-6
 da_2_225 dda_2_225 -1e0
 t_2_225 COST 1e0
 t_2_225 absp_2_225 -1e0
 t_2_225 absm_2_225 -1e0
 th_2_226 dth_2_225 1e0
 th_2_226 dth_2_226 -1e0
 th_2_226 absp_2_226 1e0
 th_2_226 absm_2_226 -1e0
 da_2_226 dda_2_225 1e0
 da_2_226 dth_2_226 1.382309853962949e-6
 da_2_226 dda_2_226 -1e0
 t_2_226 COST 1e0
 t_2_226 absp_2_226 -1e0
 t_2_226 absm_2_226 -1e0
 th_2_227 dth_2_226 1e0
 th_2_227 dth_2_227 -1e0
 th_2_227 absp_2_227 1e0
 th_2_227 absm_2_227 -1e0
 da_2_227 dda_2_226 1e0
 da_2_227 dth_2_227 1.382309853962949e-6
 da_2_227 dda_2_227 -1e0
 t_2_227 COST 1e0
 t_2_227 absp_2_227 -1e0
 t_2_227 absm_2_227 -1e0
 th_2_228 dth_2_227 1e0
 th_2_228 dth_2_228 -1e0
 th_2_228 absp_2_228 1e0
 th_2_228 absm_2_228 -1e0
 da_2_228 dda_2_227 1e0
 da_2_228 dth_2_228 1.382309853962949e-6
 da_2_228 dda_2_228 -1e0
 t_2_228 COST 1e0
 t_2_228 absp_2_228 -1e0
 t_2_228 absm_2_228 -1e0
 th_2_229 dth_2_228 1e0
 th_2_229 dth_2_229 -1e0
 th_2_229 absp_2_229 1e0
 th_2_229 absm_2_229 -1e0
 da_2_229 dda_2_228 1e0
 da_2_229 dth_2_229 1.382309853962949e-6
 da_2_229 dda_2_229 -1e0
 t_2_229 COST 1e0
 t_2_229 absp_2_229 -1e0
 t_2_229 absm_2_229 -1e0
 th_2_230 dth_2_229 1e0
 th_2_230 dth_2_230 -1e0
 th_2_230 absp_2_230 1e0
 th_2_230 absm_2_230 -1e0
 da_2_230 dda_2_229 1e0
 da_2_230 dth_2_230 1.382309853962949e-6
 da_2_230 dda_2_230 -1e0
 t_2_230 COST 1e0
 t_2_230 absp_2_230 -1e0
 t_2_230 absm_2_230 -1e0
 th_2_231 dth_2_230 1e0
 th_2_231 dth_2_231 -1e0
 th_2_231 absp_2_231 1e0
 th_2_231 absm_2_231 -1e0
 da_2_231 dda_2_230 1e0
 da_2_231 dth_2_231 1.382309853962949e-6
 da_2_231 dda_2_231 -1e0
 t_2_231 COST 1e0
 t_2_231 absp_2_231 -1e0
 t_2_231 absm_2_231 -1e0
 th_2_232 dth_2_231 1e0
 th_2_232 dth_2_232 -1e0
 th_2_232 absp_2_232 1e0
 th_2_232 absm_2_232 -1e0
 da_2_232 dda_2_231 1e0
 da_2_232 dth_2_232 1.382309853962949e-6
 da_2_232 dda_2_232 -1e0
 t_2_232 COST 1e0
 t_2_232 absp_2_232 -1e0
 t_2_232 absm_2_232 -1e0
 th_2_233 dth_2_232 1e0
 th_2_233 dth_2_233 -1e0
 th_2_233 absp_2_233 1e0
 th_2_233 absm_2_233 -1e0
 da_2_233 dda_2_232 1e0
 da_2_233 dth_2_233 1.382309853962949e-6
 da_2_233 dda_2_233 -1e0
 t_2_233 COST 1e0
 t_2_233 absp_2_233 -1e0
 t_2_233 absm_2_233 -1e0
 th_2_234 dth_2_233 1e0
 th_2_234 dth_2_234 -1e0
 th_2_234 absp_2_234 1e0
 th_2_234 absm_2_234 -1e0
 da_2_234 dda_2_233 1e0
 da_2_234 dth_2_234 1.382309853962949e-6
 da_2_234 dda_2_234 -1e0
 t_2_234 COST 1e0
 t_2_234 absp_2_234 -1e0
 t_2_234 absm_2_234 -1e0
 th_2_235 dth_2_234 1e0
 th_2_235 dth_2_235 -1e0
 th_2_235 absp_2_235 1e0
 th_2_235 absm_2_235 -1e0
 da_2_235 dda_2_234 1e0
 da_2_235 dth_2_235 1.382309853962949e-6
 da_2_235 dda_2_235 -1e0
 t_2_235 COST 1e0
 t_2_235 absp_2_235 -1e0
 t_2_235 absm_2_235 -1e0
 th_2_236 dth_2_235 1e0
 th_2_236 dth_2_236 -1e0
 th_2_236 absp_2_236 1e0
 th_2_236 absm_2_236 -1e0
 da_2_236 dda_2_235 1e0
 da_2_236 dth_2_236 1.382309853962949e-6
 da_2_236 dda_2_236 -1e0
 t_2_236 COST 1e0
 t_2_236 absp_2_236 -1e0
 t_2_236 absm_2_236 -1e0
 th_2_237 dth_2_236 1e0
 th_2_237 dth_2_237 -1e0
 th_2_237 absp_2_237 1e0
 th_2_237 absm_2_237 -1e0
 da_2_237 dda_2_236 1e0
 da_2_237 dth_2_237 1.382309853962949e-6
 da_2_237 dda_2_237 -1e0
 t_2_237 COST 1e0
 t_2_237 absp_2_237 -1e0
 t_2_237 absm_2_237 -1e0
 th_2_238 dth_2_237 1e0
 th_2_238 dth_2_238 -1e0
 th_2_238 absp_2_238 1e0
 th_2_238 absm_2_238 -1e0
 da_2_238 dda_2_237 1e0
 da_2_238 dth_2_238 1.382309853962949e-6
 da_2_238 dda_2_238 -1e0
 t_2_238 COST 1e0
 t_2_238 absp_2_238 -1e0
 t_2_238 absm_2_238 -1e0
 th_2_239 dth_2_238 1e0
 th_2_239 dth_2_239 -1e0
 th_2_239 absp_2_239 1e0
 th_2_239 absm_2_239 -1e0
 da_2_239 dda_2_238 1e0
 da_2_239 dth_2_239 1.382309853962949e-6
 da_2_239 dda_2_239 -1e0
 t_2_239 COST 1e0
 t_2_239 absp_2_239 -1e0
 t_2_239 absm_2_239 -1e0
 th_2_240 dth_2_239 1e0
 th_2_240 dth_2_240 -1e0
 th_2_240 absp_2_240 1e0
 th_2_240 absm_2_240 -1e0
 da_2_240 dda_2_239 1e0
 da_2_240 dth_2_240 1.382309853962949e-6
 da_2_240 dda_2_240 -1e0
 t_2_240 COST 1e0
 t_2_240 absp_2_240 -1e0
 t_2_240 absm_2_240 -1e0
 th_2_241 dth_2_240 1e0
 th_2_241 dth_2_241 -1e0
 th_2_241 absp_2_241 1e0
 th_2_241 absm_2_241 -1e0
 da_2_241 dda_2_240 1e0
 da_2_241 dth_2_241 1.382309853962949e-6
 da_2_241 dda_2_241 -1e0
 t_2_241 COST 1e0
 t_2_241 absp_2_241 -1e0
 t_2_241 absm_2_241 -1e0
 th_2_242 dth_2_241 1e0
 th_2_242 dth_2_242 -1e0
 th_2_242 absp_2_242 1e0
 th_2_242 absm_2_242 -1e0
 da_2_242 dda_2_241 1e0
 da_2_242 dth_2_242 1.382309853962949e-6
 da_2_242 dda_2_242 -1e0
 t_2_242 COST 1e0
 t_2_242 absp_2_242 -1e0
 t_2_242 absm_2_242 -1e0
 th_2_243 dth_2_242 1e0
 th_2_243 dth_2_243 -1e0
 th_2_243 absp_2_243 1e0
 th_2_243 absm_2_243 -1e0
 da_2_243 dda_2_242 1e0
 da_2_243 dth_2_243 1.382309853962949e-6
 da_2_243 dda_2_243 -1e0
 t_2_243 COST 1e0
 t_2_243 absp_2_243 -1e0
 t_2_243 absm_2_243 -1e0
 th_2_244 dth_2_243 1e0
 th_2_244 dth_2_244 -1e0
 th_2_244 absp_2_244 1e0
 th_2_244 absm_2_244 -1e0
 da_2_244 dda_2_243 1e0
 da_2_244 dth_2_244 1.382309853962949e-6
 da_2_244 dda_2_244 -1e0
 t_2_244 COST 1e0
 t_2_244 absp_2_244 -1e0
 t_2_244 absm_2_244 -1e0
 th_2_245 dth_2_244 1e0
 th_2_245 dth_2_245 -1e0
 th_2_245 absp_2_245 1e0
 th_2_245 absm_2_245 -1e0
 da_2_245 dda_2_244 1e0
 da_2_245 dth_2_245 1.382309853962949e-6
 da_2_245 dda_2_245 -1e0
 t_2_245 COST 1e0
 t_2_245 absp_2_245 -1e0
 t_2_245 absm_2_245 -1e0
 th_2_246 dth_2_245 1e0
 th_2_246 dth_2_246 -1e0
 th_2_246 absp_2_246 1e0
 th_2_246 absm_2_246 -1e0
 da_2_246 dda_2_245 1e0
 da_2_246 dth_2_246 1.382309853962949e-6
 da_2_246 dda_2_246 -1e0
 t_2_246 COST 1e0
 t_2_246 absp_2_246 -1e0
 t_2_246 absm_2_246 -1e0
 th_2_247 dth_2_246 1e0
 th_2_247 dth_2_247 -1e0
 th_2_247 absp_2_247 1e0
 th_2_247 absm_2_247 -1e0
 da_2_247 dda_2_246 1e0
 da_2_247 dth_2_247 1.382309853962949e-6
 da_2_247 dda_2_247 -1e0
 t_2_247 COST 1e0
 t_2_247 absp_2_247 -1e0
 t_2_247 absm_2_247 -1e0
 th_2_248 dth_2_247 1e0
 th_2_248 dth_2_248 -1e0
 th_2_248 absp_2_248 1e0
 th_2_248 absm_2_248 -1e0
 da_2_248 dda_2_247 1e0
 da_2_248 dth_2_248 1.382309853962949e-6
 da_2_248 dda_2_248 -1e0
 t_2_248 COST 1e0
 t_2_248 absp_2_248 -1e0
 t_2_248 absm_2_248 -1e0
 th_2_249 dth_2_248 1e0
 th_2_249 dth_2_249 -1e0
 th_2_249 absp_2_249 1e0
 th_2_249 absm_2_249 -1e0
 da_2_249 dda_2_248 1e0
 da_2_249 dth_2_249 1.382309853962949e-6
 da_2_249 dda_2_249 -1e0
 t_2_249 COST 1e0
 t_2_249 absp_2_249 -1e0
 t_2_249 absm_2_249 -1e0
 th_2_250 dth_2_249 1e0
 th_2_250 dth_2_250 -1e0
 th_2_250 absp_2_250 1e0
 th_2_250 absm_2_250 -1e0
 da_2_250 dda_2_249 1e0
 da_2_250 dth_2_250 1.382309853962949e-6
 da_2_250 dda_2_250 -1e0
 t_2_250 COST 1e0
 t_2_250 absp_2_250 -1e0
 t_2_250 absm_2_250 -1e0
 th_2_251 dth_2_250 1e0
 th_2_251 dth_2_251 -1e0
 th_2_251 absp_2_251 1e0
 th_2_251 absm_2_251 -1e0
 da_2_251 dda_2_250 1e0
 da_2_251 dth_2_251 1.382309853962949e-6
 da_2_251 dda_2_251 -1e0
 t_2_251 COST 1e0
 t_2_251 absp_2_251 -1e0
 t_2_251 absm_2_251 -1e0
 th_2_252 dth_2_251 1e0
 th_2_252 dth_2_252 -1e0
 th_2_252 absp_2_252 1e0
 th_2_252 absm_2_252 -1e0
 da_2_252 dda_2_251 1e0
 da_2_252 dth_2_252 1.382309853962949e-6
 da_2_252 dda_2_252 -1e0
 t_2_252 COST 1e0
 t_2_252 absp_2_252 -1e0
 t_2_252 absm_2_252 -1e0
 th_2_253 dth_2_252 1e0
 th_2_253 dth_2_253 -1e0
 th_2_253 absp_2_253 1e0
 th_2_253 absm_2_253 -1e0
 da_2_253 dda_2_252 1e0
 da_2_253 dth_2_253 1.382309853962949e-6
 da_2_253 dda_2_253 -1e0
 t_2_253 COST 1e0
 t_2_253 absp_2_253 -1e0
 t_2_253 absm_2_253 -1e0
 th_2_254 dth_2_253 1e0
 th_2_254 dth_2_254 -1e0
 th_2_254 absp_2_254 1e0
 th_2_254 absm_2_254 -1e0
 da_2_254 dda_2_253 1e0
 da_2_254 dth_2_254 1.382309853962949e-6
 da_2_254 dda_2_254 -1e0
 t_2_254 COST 1e0
 t_2_254 absp_2_254 -1e0
 t_2_254 absm_2_254 -1e0
 th_2_255 dth_2_254 1e0
 th_2_255 dth_2_255 -1e0
 th_2_255 absp_2_255 1e0
 th_2_255 absm_2_255 -1e0
 da_2_255 dda_2_254 1e0
 da_2_255 dth_2_255 1.382309853962949e-6
 da_2_255 dda_2_255 -1e0
 t_2_255 COST 1e0
 t_2_255 absp_2_255 -1e0
 t_2_255 absm_2_255 -1e0
 th_2_256 dth_2_255 1e0
 th_2_256 dth_2_256 -1e0
 th_2_256 absp_2_256 1e0
 th_2_256 absm_2_256 -1e0
 da_2_256 dda_2_255 1e0
 da_2_256 dth_2_256 1.382309853962949e-6
 da_2_256 dda_2_256 -1e0
 t_2_256 COST 1e0
 t_2_256 absp_2_256 -1e0
 t_2_256 absm_2_256 -1e0
 th_2_257 dth_2_256 1e0
 th_2_257 dth_2_257 -1e0
 th_2_257 absp_2_257 1e0
 th_2_257 absm_2_257 -1e0
 da_2_257 dda_2_256 1e0
 da_2_257 dth_2_257 1.382309853962949e-6
 da_2_257 dda_2_257 -1e0
 t_2_257 COST 1e0
 t_2_257 absp_2_257 -1e0
 t_2_257 absm_2_257 -1e0
 th_2_258 dth_2_257 1e0
 th_2_258 dth_2_258 -1e0
 th_2_258 absp_2_258 1e0
 th_2_258 absm_2_258 -1e0
 da_2_258 dda_2_257 1e0
 da_2_258 dth_2_258 1.382309853962949e-6
 da_2_258 dda_2_258 -1e0
 t_2_258 COST 1e0
 t_2_258 absp_2_258 -1e0
 t_2_258 absm_2_258 -1e0
 th_2_259 dth_2_258 1e0
 th_2_259 dth_2_259 -1e0
 th_2_259 absp_2_259 1e0
 th_2_259 absm_2_259 -1e0
 da_2_259 dda_2_258 1e0
 da_2_259 dth_2_259 1.382309853962949e-6
 da_2_259 dda_2_259 -1e0
 t_2_259 COST 1e0
 t_2_259 absp_2_259 -1e0
 t_2_259 absm_2_259 -1e0
 th_2_260 dth_2_259 1e0
 th_2_260 dth_2_260 -1e0
 th_2_260 absp_2_260 1e0
 th_2_260 absm_2_260 -1e0
 da_2_260 dda_2_259 1e0
 da_2_260 dth_2_260 1.382309853962949e-6
 da_2_260 dda_2_260 -1e0
 t_2_260 COST 1e0
 t_2_260 absp_2_260 -1e0
 t_2_260 absm_2_260 -1e0
 th_2_261 dth_2_260 1e0
 th_2_261 dth_2_261 -1e0
 th_2_261 absp_2_261 1e0
 th_2_261 absm_2_261 -1e0
 da_2_261 dda_2_260 1e0
 da_2_261 dth_2_261 1.382309853962949e-6
 da_2_261 dda_2_261 -1e0
 t_2_261 COST 1e0
 t_2_261 absp_2_261 -1e0
 t_2_261 absm_2_261 -1e0
 th_2_262 dth_2_261 1e0
 th_2_262 dth_2_262 -1e0
 th_2_262 absp_2_262 1e0
 th_2_262 absm_2_262 -1e0
 da_2_262 dda_2_261 1e0
 da_2_262 dth_2_262 1.382309853962949e-6
 da_2_262 dda_2_262 -1e0
 t_2_262 COST 1e0
 t_2_262 absp_2_262 -1e0
 t_2_262 absm_2_262 -1e0
 th_2_263 dth_2_262 1e0
 th_2_263 dth_2_263 -1e0
 th_2_263 absp_2_263 1e0
 th_2_263 absm_2_263 -1e0
 da_2_263 dda_2_262 1e0
 da_2_263 dth_2_263 1.382309853962949e-6
 da_2_263 dda_2_263 -1e0
 t_2_263 COST 1e0
 t_2_263 absp_2_263 -1e0
 t_2_263 absm_2_263 -1e0
 th_2_264 dth_2_263 1e0
 th_2_264 dth_2_264 -1e0
 th_2_264 absp_2_264 1e0
 th_2_264 absm_2_264 -1e0
 da_2_264 dda_2_263 1e0
 da_2_264 dth_2_264 1.382309853962949e-6
 da_2_264 dda_2_264 -1e0
 t_2_264 COST 1e0
 t_2_264 absp_2_264 -1e0
 t_2_264 absm_2_264 -1e0
 th_2_265 dth_2_264 1e0
 th_2_265 dth_2_265 -1e0
 th_2_265 absp_2_265 1e0
 th_2_265 absm_2_265 -1e0
 da_2_265 dda_2_264 1e0
 da_2_265 dth_2_265 1.382309853962949e-6
 da_2_265 dda_2_265 -1e0
 t_2_265 COST 1e0
 t_2_265 absp_2_265 -1e0
 t_2_265 absm_2_265 -1e0
 th_2_266 dth_2_265 1e0
 th_2_266 dth_2_266 -1e0
 th_2_266 absp_2_266 1e0
 th_2_266 absm_2_266 -1e0
 da_2_266 dda_2_265 1e0
 da_2_266 dth_2_266 1.382309853962949e-6
 da_2_266 dda_2_266 -1e0
 t_2_266 COST 1e0
 t_2_266 absp_2_266 -1e0
 t_2_266 absm_2_266 -1e0
 th_2_267 dth_2_266 1e0
 th_2_267 dth_2_267 -1e0
 th_2_267 absp_2_267 1e0
 th_2_267 absm_2_267 -1e0
 da_2_267 dda_2_266 1e0
 da_2_267 dth_2_267 1.382309853962949e-6
 da_2_267 dda_2_267 -1e0
 t_2_267 COST 1e0
 t_2_267 absp_2_267 -1e0
 t_2_267 absm_2_267 -1e0
 th_2_268 dth_2_267 1e0
 th_2_268 dth_2_268 -1e0
 th_2_268 absp_2_268 1e0
 th_2_268 absm_2_268 -1e0
 da_2_268 dda_2_267 1e0
 da_2_268 dth_2_268 1.382309853962949e-6
 da_2_268 dda_2_268 -1e0
 t_2_268 COST 1e0
 t_2_268 absp_2_268 -1e0
 t_2_268 absm_2_268 -1e0
 th_2_269 dth_2_268 1e0
 th_2_269 dth_2_269 -1e0
 th_2_269 absp_2_269 1e0
 th_2_269 absm_2_269 -1e0
 da_2_269 dda_2_268 1e0
 da_2_269 dth_2_269 1.382309853962949e-6
 da_2_269 dda_2_269 -1e0
 t_2_269 COST 1e0
 t_2_269 absp_2_269 -1e0
 t_2_269 absm_2_269 -1e0
 th_2_270 dth_2_269 1e0
 th_2_270 dth_2_270 -1e0
 th_2_270 absp_2_270 1e0
 th_2_270 absm_2_270 -1e0
 da_2_270 dda_2_269 1e0
 da_2_270 dth_2_270 1.382309853962949e-6
 da_2_270 dda_2_270 -1e0
 t_2_270 COST 1e0
 t_2_270 absp_2_270 -1e0
 t_2_270 absm_2_270 -1e0
 th_2_271 dth_2_270 1e0
 th_2_271 dth_2_271 -1e0
 th_2_271 absp_2_271 1e0
 th_2_271 absm_2_271 -1e0
 da_2_271 dda_2_270 1e0
 da_2_271 dth_2_271 1.382309853962949e-6
 da_2_271 dda_2_271 -1e0
 t_2_271 COST 1e0
 t_2_271 absp_2_271 -1e0
 t_2_271 absm_2_271 -1e0
 th_2_272 dth_2_271 1e0
 th_2_272 dth_2_272 -1e0
 th_2_272 absp_2_272 1e0
 th_2_272 absm_2_272 -1e0
 da_2_272 dda_2_271 1e0
 da_2_272 dth_2_272 1.382309853962949e-6
 da_2_272 dda_2_272 -1e0
 t_2_272 COST 1e0
 t_2_272 absp_2_272 -1e0
 t_2_272 absm_2_272 -1e0
 th_2_273 dth_2_272 1e0
 th_2_273 dth_2_273 -1e0
 th_2_273 absp_2_273 1e0
 th_2_273 absm_2_273 -1e0
 da_2_273 dda_2_272 1e0
 da_2_273 dth_2_273 1.382309853962949e-6
 da_2_273 dda_2_273 -1e0
 t_2_273 COST 1e0
 t_2_273 absp_2_273 -1e0
 t_2_273 absm_2_273 -1e0
 th_2_274 dth_2_273 1e0
 th_2_274 dth_2_274 -1e0
 th_2_274 absp_2_274 1e0
 th_2_274 absm_2_274 -1e0
 da_2_274 dda_2_273 1e0
 da_2_274 dth_2_274 1.382309853962949e-6
 da_2_274 dda_2_274 -1e0
 t_2_274 COST 1e0
 t_2_274 absp_2_274 -1e0
 t_2_274 absm_2_274 -1e0
 th_2_275 dth_2_274 1e0
 th_2_275 dth_2_275 -1e0
 th_2_275 absp_2_275 1e0
 th_2_275 absm_2_275 -1e0
 da_2_275 dda_2_274 1e0
 da_2_275 dth_2_275 1.382309853962949e-6
 da_2_275 dda_2_275 -1e0
 t_2_275 COST 1e0
 t_2_275 absp_2_275 -1e0
 t_2_275 absm_2_275 -1e0
 th_2_276 dth_2_275 1e0
 th_2_276 dth_2_276 -1e0
 th_2_276 absp_2_276 1e0
 th_2_276 absm_2_276 -1e0
 da_2_276 dda_2_275 1e0
 da_2_276 dth_2_276 1.382309853962949e-6
 da_2_276 dda_2_276 -1e0
 t_2_276 COST 1e0
 t_2_276 absp_2_276 -1e0
 t_2_276 absm_2_276 -1e0
 th_2_277 dth_2_276 1e0
 th_2_277 dth_2_277 -1e0
 th_2_277 absp_2_277 1e0
 th_2_277 absm_2_277 -1e0
 da_2_277 dda_2_276 1e0
 da_2_277 dth_2_277 1.382309853962949e-6
 da_2_277 dda_2_277 -1e0
 t_2_277 COST 1e0
 t_2_277 absp_2_277 -1e0
 t_2_277 absm_2_277 -1e0
 th_2_278 dth_2_277 1e0
 th_2_278 dth_2_278 -1e0
 th_2_278 absp_2_278 1e0
 th_2_278 absm_2_278 -1e0
 da_2_278 dda_2_277 1e0
 da_2_278 dth_2_278 1.382309853962949e-6
 da_2_278 dda_2_278 -1e0
 t_2_278 COST 1e0
 t_2_278 absp_2_278 -1e0
 t_2_278 absm_2_278 -1e0
 th_2_279 dth_2_278 1e0
 th_2_279 dth_2_279 -1e0
 th_2_279 absp_2_279 1e0
 th_2_279 absm_2_279 -1e0
 da_2_279 dda_2_278 1e0
 da_2_279 dth_2_279 1.382309853962949e-6
 da_2_279 dda_2_279 -1e0
 t_2_279 COST 1e0
 t_2_279 absp_2_279 -1e0
 t_2_279 absm_2_279 -1e0
 th_2_280 dth_2_279 1e0
 th_2_280 dth_2_280 -1e0
 th_2_280 absp_2_280 1e0
 th_2_280 absm_2_280 -1e0
 da_2_280 dda_2_279 1e0
 da_2_280 dth_2_280 1.382309853962949e-6
 da_2_280 dda_2_280 -1e0
 t_2_280 COST 1e0
 t_2_280 absp_2_280 -1e0
 t_2_280 absm_2_280 -1e0
 th_2_281 dth_2_280 1e0
 th_2_281 dth_2_281 -1e0
 th_2_281 absp_2_281 1e0
 th_2_281 absm_2_281 -1e0
 da_2_281 dda_2_280 1e0
 da_2_281 dth_2_281 1.382309853962949e-6
 da_2_281 dda_2_281 -1e0
 t_2_281 COST 1e0
 t_2_281 absp_2_281 -1e0
 t_2_281 absm_2_281 -1e0
 th_2_282 dth_2_281 1e0
 th_2_282 dth_2_282 -1e0
 th_2_282 absp_2_282 1e0
 th_2_282 absm_2_282 -1e0
 da_2_282 dda_2_281 1e0
 da_2_282 dth_2_282 1.382309853962949e-6
 da_2_282 dda_2_282 -1e0
 t_2_282 COST 1e0
 t_2_282 absp_2_282 -1e0
 t_2_282 absm_2_282 -1e0
 th_2_283 dth_2_282 1e0
 th_2_283 dth_2_283 -1e0
 th_2_283 absp_2_283 1e0
 th_2_283 absm_2_283 -1e0
 da_2_283 dda_2_282 1e0
 da_2_283 dth_2_283 1.382309853962949e-6
 da_2_283 dda_2_283 -1e0
 t_2_283 COST 1e0
 t_2_283 absp_2_283 -1e0
 t_2_283 absm_2_283 -1e0
 th_2_284 dth_2_283 1e0
 th_2_284 dth_2_284 -1e0
 th_2_284 absp_2_284 1e0
 th_2_284 absm_2_284 -1e0
 da_2_284 dda_2_283 1e0
 da_2_284 dth_2_284 1.382309853962949e-6
 da_2_284 dda_2_284 -1e0
 t_2_284 COST 1e0
 t_2_284 absp_2_284 -1e0
 t_2_284 absm_2_284 -1e0
 th_2_285 dth_2_284 1e0
 th_2_285 dth_2_285 -1e0
 th_2_285 absp_2_285 1e0
 th_2_285 absm_2_285 -1e0
 da_2_285 dda_2_284 1e0
 da_2_285 dth_2_285 1.382309853962949e-6
 da_2_285 dda_2_285 -1e0
 t_2_285 COST 1e0
 t_2_285 absp_2_285 -1e0
 t_2_285 absm_2_285 -1e0
 th_2_286 dth_2_285 1e0
 th_2_286 dth_2_286 -1e0
 th_2_286 absp_2_286 1e0
 th_2_286 absm_2_286 -1e0
 da_2_286 dda_2_285 1e0
 da_2_286 dth_2_286 1.382309853962949e-6
 da_2_286 dda_2_286 -1e0
 t_2_286 COST 1e0
 t_2_286 absp_2_286 -1e0
 t_2_286 absm_2_286 -1e0
 th_2_287 dth_2_286 1e0
 th_2_287 dth_2_287 -1e0
 th_2_287 absp_2_287 1e0
 th_2_287 absm_2_287 -1e0
 da_2_287 dda_2_286 1e0
 da_2_287 dth_2_287 1.382309853962949e-6
 da_2_287 dda_2_287 -1e0
 t_2_287 COST 1e0
 t_2_287 absp_2_287 -1e0
 t_2_287 absm_2_287 -1e0
 th_2_288 dth_2_287 1e0
 th_2_288 dth_2_288 -1e0
 th_2_288 absp_2_288 1e0
 th_2_288 absm_2_288 -1e0
 da_2_288 dda_2_287 1e0
 da_2_288 dth_2_288 1.382309853962949e-6
 da_2_288 dda_2_288 -1e0
 t_2_288 COST 1e0
 t_2_288 absp_2_288 -1e0
 t_2_288 absm_2_288 -1e0
 th_2_289 dth_2_288 1e0
 th_2_289 dth_2_289 -1e0
 th_2_289 absp_2_289 1e0
 th_2_289 absm_2_289 -1e0
 da_2_289 dda_2_288 1e0
 da_2_289 dth_2_289 1.382309853962949e-6
 da_2_289 dda_2_289 -1e0
 t_2_289 COST 1e0
 t_2_289 absp_2_289 -1e0
 t_2_289 absm_2_289 -1e0
 th_2_290 dth_2_289 1e0
 th_2_290 dth_2_290 -1e0
 th_2_290 absp_2_290 1e0
 th_2_290 absm_2_290 -1e0
 da_2_290 dda_2_289 1e0
 da_2_290 dth_2_290 1.382309853962949e-6
 da_2_290 dda_2_290 -1e0
 t_2_290 COST 1e0
 t_2_290 absp_2_290 -1e0
 t_2_290 absm_2_290 -1e0
 th_2_291 dth_2_290 1e0
 th_2_291 dth_2_291 -1e0
 th_2_291 absp_2_291 1e0
 th_2_291 absm_2_291 -1e0
 da_2_291 dda_2_290 1e0
 da_2_291 dth_2_291 1.382309853962949e-6
 da_2_291 dda_2_291 -1e0
 t_2_291 COST 1e0
 t_2_291 absp_2_291 -1e0
 t_2_291 absm_2_291 -1e0
 th_2_292 dth_2_291 1e0
 th_2_292 dth_2_292 -1e0
 th_2_292 absp_2_292 1e0
 th_2_292 absm_2_292 -1e0
 da_2_292 dda_2_291 1e0
 da_2_292 dth_2_292 1.382309853962949e-6
 da_2_292 dda_2_292 -1e0
 t_2_292 COST 1e0
 t_2_292 absp_2_292 -1e0
 t_2_292 absm_2_292 -1e0
 th_2_293 dth_2_292 1e0
 th_2_293 dth_2_293 -1e0
 th_2_293 absp_2_293 1e0
 th_2_293 absm_2_293 -1e0
 da_2_293 dda_2_292 1e0
 da_2_293 dth_2_293 1.382309853962949e-6
 da_2_293 dda_2_293 -1e0
 t_2_293 COST 1e0
 t_2_293 absp_2_293 -1e0
 t_2_293 absm_2_293 -1e0
 th_2_294 dth_2_293 1e0
 th_2_294 dth_2_294 -1e0
 th_2_294 absp_2_294 1e0
 th_2_294 absm_2_294 -1e0
 da_2_294 dda_2_293 1e0
 da_2_294 dth_2_294 1.382309853962949e-6
 da_2_294 dda_2_294 -1e0
 t_2_294 COST 1e0
 t_2_294 absp_2_294 -1e0
 t_2_294 absm_2_294 -1e0
 th_2_295 dth_2_294 1e0
 th_2_295 dth_2_295 -1e0
 th_2_295 absp_2_295 1e0
 th_2_295 absm_2_295 -1e0
 da_2_295 dda_2_294 1e0
 da_2_295 dth_2_295 1.382309853962949e-6
 da_2_295 dda_2_295 -1e0
 t_2_295 COST 1e0
 t_2_295 absp_2_295 -1e0
 t_2_295 absm_2_295 -1e0
 th_2_296 dth_2_295 1e0
 th_2_296 dth_2_296 -1e0
 th_2_296 absp_2_296 1e0
 th_2_296 absm_2_296 -1e0
 da_2_296 dda_2_295 1e0
 da_2_296 dth_2_296 1.382309853962949e-6
 da_2_296 dda_2_296 -1e0
 t_2_296 COST 1e0
 t_2_296 absp_2_296 -1e0
 t_2_296 absm_2_296 -1e0
 th_2_297 dth_2_296 1e0
 th_2_297 dth_2_297 -1e0
 th_2_297 absp_2_297 1e0
 th_2_297 absm_2_297 -1e0
 da_2_297 dda_2_296 1e0
 da_2_297 dth_2_297 1.382309853962949e-6
 da_2_297 dda_2_297 -1e0
 t_2_297 COST 1e0
 t_2_297 absp_2_297 -1e0
 t_2_297 absm_2_297 -1e0
 th_2_298 dth_2_297 1e0
 th_2_298 dth_2_298 -1e0
 th_2_298 absp_2_298 1e0
 th_2_298 absm_2_298 -1e0
 da_2_298 dda_2_297 1e0
 da_2_298 dth_2_298 1.382309853962949e-6
 da_2_298 dda_2_298 -1e0
 t_2_298 COST 1e0
 t_2_298 absp_2_298 -1e0
 t_2_298 absm_2_298 -1e0
 th_2_299 dth_2_298 1e0
 th_2_299 dth_2_299 -1e0
 th_2_299 absp_2_299 1e0
 th_2_299 absm_2_299 -1e0
 da_2_299 dda_2_298 1e0
 da_2_299 dth_2_299 1.382309853962949e-6
 da_2_299 dda_2_299 -1e0
 t_2_299 COST 1e0
 t_2_299 absp_2_299 -1e0
 t_2_299 absm_2_299 -1e0
 th_2_300 dth_2_299 1e0
 th_2_300 dth_2_300 -1e0
 th_2_300 absp_2_300 1e0
 th_2_300 absm_2_300 -1e0
 da_2_300 dda_2_299 1e0
 da_2_300 dth_2_300 1.382309853962949e-6
 da_2_300 dda_2_300 -1e0
 t_2_300 COST 1e0
 t_2_300 absp_2_300 -1e0
 t_2_300 absm_2_300 -1e0
 th_2_301 dth_2_300 1e0
 th_2_301 dth_2_301 -1e0
 th_2_301 absp_2_301 1e0
 th_2_301 absm_2_301 -1e0
 da_2_301 dda_2_300 1e0
 da_2_301 dth_2_301 1.382309853962949e-6
 da_2_301 dda_2_301 -1e0
 t_2_301 COST 1e0
 t_2_301 absp_2_301 -1e0
 t_2_301 absm_2_301 -1e0
 th_2_302 dth_2_301 1e0
 th_2_302 dth_2_302 -1e0
 th_2_302 absp_2_302 1e0
 th_2_302 absm_2_302 -1e0
 da_2_302 dda_2_301 1e0
 da_2_302 dth_2_302 1.382309853962949e-6
 da_2_302 dda_2_302 -1e0
 t_2_302 COST 1e0
 t_2_302 absp_2_302 -1e0
 t_2_302 absm_2_302 -1e0
 th_2_303 dth_2_302 1e0
 th_2_303 dth_2_303 -1e0
 th_2_303 absp_2_303 1e0
 th_2_303 absm_2_303 -1e0
 da_2_303 dda_2_302 1e0
 da_2_303 dth_2_303 1.382309853962949e-6
 da_2_303 dda_2_303 -1e0
 t_2_303 COST 1e0
 t_2_303 absp_2_303 -1e0
 t_2_303 absm_2_303 -1e0
 th_2_304 dth_2_303 1e0
 th_2_304 dth_2_304 -1e0
 th_2_304 absp_2_304 1e0
 th_2_304 absm_2_304 -1e0
 da_2_304 dda_2_303 1e0
 da_2_304 dth_2_304 1.382309853962949e-6
 da_2_304 dda_2_304 -1e0
 t_2_304 COST 1e0
 t_2_304 absp_2_304 -1e0
 t_2_304 absm_2_304 -1e0
 th_2_305 dth_2_304 1e0
 th_2_305 dth_2_305 -1e0
 th_2_305 absp_2_305 1e0
 th_2_305 absm_2_305 -1e0
 da_2_305 dda_2_304 1e0
 da_2_305 dth_2_305 1.382309853962949e-6
 da_2_305 dda_2_305 -1e0
 t_2_305 COST 1e0
 t_2_305 absp_2_305 -1e0
 t_2_305 absm_2_305 -1e0
 th_2_306 dth_2_305 1e0
 th_2_306 dth_2_306 -1e0
 th_2_306 absp_2_306 1e0
 th_2_306 absm_2_306 -1e0
 da_2_306 dda_2_305 1e0
 da_2_306 dth_2_306 1.382309853962949e-6
 da_2_306 dda_2_306 -1e0
 t_2_306 COST 1e0
 t_2_306 absp_2_306 -1e0
 t_2_306 absm_2_306 -1e0
 th_2_307 dth_2_306 1e0
 th_2_307 dth_2_307 -1e0
 th_2_307 absp_2_307 1e0
 th_2_307 absm_2_307 -1e0
 da_2_307 dda_2_306 1e0
 da_2_307 dth_2_307 1.382309853962949e-6
 da_2_307 dda_2_307 -1e0
 t_2_307 COST 1e0
 t_2_307 absp_2_307 -1e0
 t_2_307 absm_2_307 -1e0
 th_2_308 dth_2_307 1e0
 th_2_308 dth_2_308 -1e0
 th_2_308 absp_2_308 1e0
 th_2_308 absm_2_308 -1e0
 da_2_308 dda_2_307 1e0
 da_2_308 dth_2_308 1.382309853962949e-6
 da_2_308 dda_2_308 -1e0
 t_2_308 COST 1e0
 t_2_308 absp_2_308 -1e0
 t_2_308 absm_2_308 -1e0
 th_2_309 dth_2_308 1e0
 th_2_309 dth_2_309 -1e0
 th_2_309 absp_2_309 1e0
 th_2_309 absm_2_309 -1e0
 da_2_309 dda_2_308 1e0
 da_2_309 dth_2_309 1.382309853962949e-6
 da_2_309 dda_2_309 -1e0
 t_2_309 COST 1e0
 t_2_309 absp_2_309 -1e0
 t_2_309 absm_2_309 -1e0
 th_2_310 dth_2_309 1e0
 th_2_310 dth_2_310 -1e0
 th_2_310 absp_2_310 1e0
 th_2_310 absm_2_310 -1e0
 da_2_310 dda_2_309 1e0
 da_2_310 dth_2_310 1.382309853962949e-6
 da_2_310 dda_2_310 -1e0
 t_2_310 COST 1e0
 t_2_310 absp_2_310 -1e0
 t_2_310 absm_2_310 -1e0
 th_2_311 dth_2_310 1e0
 th_2_311 dth_2_311 -1e0
 th_2_311 absp_2_311 1e0
 th_2_311 absm_2_311 -1e0
 da_2_311 dda_2_310 1e0
 da_2_311 dth_2_311 1.382309853962949e-6
 da_2_311 dda_2_311 -1e0
 t_2_311 COST 1e0
 t_2_311 absp_2_311 -1e0
 t_2_311 absm_2_311 -1e0
 th_2_312 dth_2_311 1e0
 th_2_312 dth_2_312 -1e0
 th_2_312 absp_2_312 1e0
 th_2_312 absm_2_312 -1e0
 da_2_312 dda_2_311 1e0
 da_2_312 dth_2_312 1.382309853962949e-6
 da_2_312 dda_2_312 -1e0
 t_2_312 COST 1e0
 t_2_312 absp_2_312 -1e0
 t_2_312 absm_2_312 -1e0
 th_2_313 dth_2_312 1e0
 th_2_313 dth_2_313 -1e0
 th_2_313 absp_2_313 1e0
 th_2_313 absm_2_313 -1e0
 da_2_313 dda_2_312 1e0
 da_2_313 dth_2_313 1.382309853962949e-6
 da_2_313 dda_2_313 -1e0
 t_2_313 COST 1e0
 t_2_313 absp_2_313 -1e0
 t_2_313 absm_2_313 -1e0
 th_2_314 dth_2_313 1e0
 th_2_314 dth_2_314 -1e0
 th_2_314 absp_2_314 1e0
 th_2_314 absm_2_314 -1e0
 da_2_314 dda_2_313 1e0
 da_2_314 dth_2_314 1.382309853962949e-6
 da_2_314 dda_2_314 -1e0
 t_2_314 COST 1e0
 t_2_314 absp_2_314 -1e0
 t_2_314 absm_2_314 -1e0
 th_2_315 dth_2_314 1e0
 th_2_315 dth_2_315 -1e0
 th_2_315 absp_2_315 1e0
 th_2_315 absm_2_315 -1e0
 da_2_315 dda_2_314 1e0
 da_2_315 dth_2_315 1.382309853962949e-6
 da_2_315 dda_2_315 -1e0
 t_2_315 COST 1e0
 t_2_315 absp_2_315 -1e0
 t_2_315 absm_2_315 -1e0
 th_2_316 dth_2_315 1e0
 th_2_316 dth_2_316 -1e0
 th_2_316 absp_2_316 1e0
 th_2_316 absm_2_316 -1e0
 da_2_316 dda_2_315 1e0
 da_2_316 dth_2_316 1.382309853962949e-6
 da_2_316 dda_2_316 -1e0
 t_2_316 COST 1e0
 t_2_316 absp_2_316 -1e0
 t_2_316 absm_2_316 -1e0
 th_2_317 dth_2_316 1e0
 th_2_317 dth_2_317 -1e0
 th_2_317 absp_2_317 1e0
 th_2_317 absm_2_317 -1e0
 da_2_317 dda_2_316 1e0
 da_2_317 dth_2_317 1.382309853962949e-6
 da_2_317 dda_2_317 -1e0
 t_2_317 COST 1e0
 t_2_317 absp_2_317 -1e0
 t_2_317 absm_2_317 -1e0
 th_2_318 dth_2_317 1e0
 th_2_318 dth_2_318 -1e0
 th_2_318 absp_2_318 1e0
 th_2_318 absm_2_318 -1e0
 da_2_318 dda_2_317 1e0
 da_2_318 dth_2_318 1.382309853962949e-6
 da_2_318 dda_2_318 -1e0
 t_2_318 COST 1e0
 t_2_318 absp_2_318 -1e0
 t_2_318 absm_2_318 -1e0
 th_2_319 dth_2_318 1e0
 th_2_319 dth_2_319 -1e0
 th_2_319 absp_2_319 1e0
 th_2_319 absm_2_319 -1e0
 da_2_319 dda_2_318 1e0
 da_2_319 dth_2_319 1.382309853962949e-6
 da_2_319 dda_2_319 -1e0
 t_2_319 COST 1e0
 t_2_319 absp_2_319 -1e0
 t_2_319 absm_2_319 -1e0
 th_2_320 dth_2_319 1e0
 th_2_320 dth_2_320 -1e0
 th_2_320 absp_2_320 1e0
 th_2_320 absm_2_320 -1e0
 da_2_320 dda_2_319 1e0
 da_2_320 dth_2_320 1.382309853962949e-6
 da_2_320 dda_2_320 -1e0
 t_2_320 COST 1e0
 t_2_320 absp_2_320 -1e0
 t_2_320 absm_2_320 -1e0
 th_2_321 dth_2_320 1e0
 th_2_321 dth_2_321 -1e0
 th_2_321 absp_2_321 1e0
 th_2_321 absm_2_321 -1e0
 da_2_321 dda_2_320 1e0
 da_2_321 dth_2_321 1.382309853962949e-6
 da_2_321 dda_2_321 -1e0
 t_2_321 COST 1e0
 t_2_321 absp_2_321 -1e0
 t_2_321 absm_2_321 -1e0
 th_2_322 dth_2_321 1e0
 th_2_322 dth_2_322 -1e0
 th_2_322 absp_2_322 1e0
 th_2_322 absm_2_322 -1e0
 da_2_322 dda_2_321 1e0
 da_2_322 dth_2_322 1.382309853962949e-6
 da_2_322 dda_2_322 -1e0
 t_2_322 COST 1e0
 t_2_322 absp_2_322 -1e0
 t_2_322 absm_2_322 -1e0
 th_2_323 dth_2_322 1e0
 th_2_323 dth_2_323 -1e0
 th_2_323 absp_2_323 1e0
 th_2_323 absm_2_323 -1e0
 da_2_323 dda_2_322 1e0
 da_2_323 dth_2_323 1.382309853962949e-6
 da_2_323 dda_2_323 -1e0
 t_2_323 COST 1e0
 t_2_323 absp_2_323 -1e0
 t_2_323 absm_2_323 -1e0
 th_2_324 dth_2_323 1e0
 th_2_324 dth_2_324 -1e0
 th_2_324 absp_2_324 1e0
 th_2_324 absm_2_324 -1e0
 da_2_324 dda_2_323 1e0
 da_2_324 dth_2_324 1.382309853962949e-6
 da_2_324 dda_2_324 -1e0
 t_2_324 COST 1e0
 t_2_324 absp_2_324 -1e0
 t_2_324 absm_2_324 -1e0
 th_2_325 dth_2_324 1e0
 th_2_325 dth_2_325 -1e0
 th_2_325 absp_2_325 1e0
 th_2_325 absm_2_325 -1e0
 da_2_325 dda_2_324 1e0
 da_2_325 dth_2_325 1.382309853962949e-6
 da_2_325 dda_2_325 -1e0
 t_2_325 COST 1e0
 t_2_325 absp_2_325 -1e0
 t_2_325 absm_2_325 -1e0
 th_2_326 dth_2_325 1e0
 th_2_326 dth_2_326 -1e0
 th_2_326 absp_2_326 1e0
 th_2_326 absm_2_326 -1e0
 da_2_326 dda_2_325 1e0
 da_2_326 dth_2_326 1.382309853962949e-6
 da_2_326 dda_2_326 -1e0
 t_2_326 COST 1e0
 t_2_326 absp_2_326 -1e0
 t_2_326 absm_2_326 -1e0
 th_2_327 dth_2_326 1e0
 th_2_327 dth_2_327 -1e0
 th_2_327 absp_2_327 1e0
 th_2_327 absm_2_327 -1e0
 da_2_327 dda_2_326 1e0
 da_2_327 dth_2_327 1.382309853962949e-6
 da_2_327 dda_2_327 -1e0
 t_2_327 COST 1e0
 t_2_327 absp_2_327 -1e0
 t_2_327 absm_2_327 -1e0
 th_2_328 dth_2_327 1e0
 th_2_328 dth_2_328 -1e0
 th_2_328 absp_2_328 1e0
 th_2_328 absm_2_328 -1e0
 da_2_328 dda_2_327 1e0
 da_2_328 dth_2_328 1.382309853962949e-6
 da_2_328 dda_2_328 -1e0
 t_2_328 COST 1e0
 t_2_328 absp_2_328 -1e0
 t_2_328 absm_2_328 -1e0
 th_2_329 dth_2_328 1e0
 th_2_329 dth_2_329 -1e0
 th_2_329 absp_2_329 1e0
 th_2_329 absm_2_329 -1e0
 da_2_329 dda_2_328 1e0
 da_2_329 dth_2_329 1.382309853962949e-6
 da_2_329 dda_2_329 -1e0
 t_2_329 COST 1e0
 t_2_329 absp_2_329 -1e0
 t_2_329 absm_2_329 -1e0
 th_2_330 dth_2_329 1e0
 th_2_330 dth_2_330 -1e0
 th_2_330 absp_2_330 1e0
 th_2_330 absm_2_330 -1e0
 da_2_330 dda_2_329 1e0
 da_2_330 dth_2_330 1.382309853962949e-6
 da_2_330 dda_2_330 -1e0
 t_2_330 COST 1e0
 t_2_330 absp_2_330 -1e0
 t_2_330 absm_2_330 -1e0
 th_2_331 dth_2_330 1e0
 th_2_331 dth_2_331 -1e0
 th_2_331 absp_2_331 1e0
 th_2_331 absm_2_331 -1e0
 da_2_331 dda_2_330 1e0
 da_2_331 dth_2_331 1.382309853962949e-6
 da_2_331 dda_2_331 -1e0
 t_2_331 COST 1e0
 t_2_331 absp_2_331 -1e0
 t_2_331 absm_2_331 -1e0
 th_2_332 dth_2_331 1e0
 th_2_332 dth_2_332 -1e0
 th_2_332 absp_2_332 1e0
 th_2_332 absm_2_332 -1e0
 da_2_332 dda_2_331 1e0
 da_2_332 dth_2_332 1.382309853962949e-6
 da_2_332 dda_2_332 -1e0
 t_2_332 COST 1e0
 t_2_332 absp_2_332 -1e0
 t_2_332 absm_2_332 -1e0
 th_2_333 dth_2_332 1e0
 th_2_333 dth_2_333 -1e0
 th_2_333 absp_2_333 1e0
 th_2_333 absm_2_333 -1e0
 da_2_333 dda_2_332 1e0
 da_2_333 dth_2_333 1.382309853962949e-6
 da_2_333 dda_2_333 -1e0
 t_2_333 COST 1e0
 t_2_333 absp_2_333 -1e0
 t_2_333 absm_2_333 -1e0
 th_2_334 dth_2_333 1e0
 th_2_334 dth_2_334 -1e0
 th_2_334 absp_2_334 1e0
 th_2_334 absm_2_334 -1e0
 da_2_334 dda_2_333 1e0
 da_2_334 dth_2_334 1.382309853962949e-6
 da_2_334 dda_2_334 -1e0
 t_2_334 COST 1e0
 t_2_334 absp_2_334 -1e0
 t_2_334 absm_2_334 -1e0
 th_2_335 dth_2_334 1e0
 th_2_335 dth_2_335 -1e0
 th_2_335 absp_2_335 1e0
 th_2_335 absm_2_335 -1e0
 da_2_335 dda_2_334 1e0
 da_2_335 dth_2_335 1.382309853962949e-6
 da_2_335 dda_2_335 -1e0
 t_2_335 COST 1e0
 t_2_335 absp_2_335 -1e0
 t_2_335 absm_2_335 -1e0
 th_2_336 dth_2_335 1e0
 th_2_336 dth_2_336 -1e0
 th_2_336 absp_2_336 1e0
 th_2_336 absm_2_336 -1e0
 da_2_336 dda_2_335 1e0
 da_2_336 dth_2_336 1.382309853962949e-6
 da_2_336 dda_2_336 -1e0
 t_2_336 COST 1e0
 t_2_336 absp_2_336 -1e0
 t_2_336 absm_2_336 -1e0
 th_2_337 dth_2_336 1e0
 th_2_337 dth_2_337 -1e0
 th_2_337 absp_2_337 1e0
 th_2_337 absm_2_337 -1e0
 da_2_337 dda_2_336 1e0
 da_2_337 dth_2_337 1.382309853962949e-6
 da_2_337 dda_2_337 -1e0
 t_2_337 COST 1e0
 t_2_337 absp_2_337 -1e0
 t_2_337 absm_2_337 -1e0
 th_2_338 dth_2_337 1e0
 th_2_338 dth_2_338 -1e0
 th_2_338 absp_2_338 1e0
 th_2_338 absm_2_338 -1e0
 da_2_338 dda_2_337 1e0
 da_2_338 dth_2_338 1.382309853962949e-6
 da_2_338 dda_2_338 -1e0
 t_2_338 COST 1e0
 t_2_338 absp_2_338 -1e0
 t_2_338 absm_2_338 -1e0
 th_2_339 dth_2_338 1e0
 th_2_339 dth_2_339 -1e0
 th_2_339 absp_2_339 1e0
 th_2_339 absm_2_339 -1e0
 da_2_339 dda_2_338 1e0
 da_2_339 dth_2_339 1.382309853962949e-6
 da_2_339 dda_2_339 -1e0
 t_2_339 COST 1e0
 t_2_339 absp_2_339 -1e0
 t_2_339 absm_2_339 -1e0
 th_2_340 dth_2_339 1e0
 th_2_340 dth_2_340 -1e0
 th_2_340 absp_2_340 1e0
 th_2_340 absm_2_340 -1e0
 da_2_340 dda_2_339 1e0
 da_2_340 dth_2_340 1.382309853962949e-6
 da_2_340 dda_2_340 -1e0
 t_2_340 COST 1e0
 t_2_340 absp_2_340 -1e0
 t_2_340 absm_2_340 -1e0
 th_2_341 dth_2_340 1e0
 th_2_341 dth_2_341 -1e0
 th_2_341 absp_2_341 1e0
 th_2_341 absm_2_341 -1e0
 da_2_341 dda_2_340 1e0
 da_2_341 dth_2_341 1.382309853962949e-6
 da_2_341 dda_2_341 -1e0
 t_2_341 COST 1e0
 t_2_341 absp_2_341 -1e0
 t_2_341 absm_2_341 -1e0
 th_2_342 dth_2_341 1e0
 th_2_342 dth_2_342 -1e0
 th_2_342 absp_2_342 1e0
 th_2_342 absm_2_342 -1e0
 da_2_342 dda_2_341 1e0
 da_2_342 dth_2_342 1.382309853962949e-6
 da_2_342 dda_2_342 -1e0
 t_2_342 COST 1e0
 t_2_342 absp_2_342 -1e0
 t_2_342 absm_2_342 -1e0
 th_2_343 dth_2_342 1e0
 th_2_343 dth_2_343 -1e0
 th_2_343 absp_2_343 1e0
 th_2_343 absm_2_343 -1e0
 da_2_343 dda_2_342 1e0
 da_2_343 dth_2_343 1.382309853962949e-6
 da_2_343 dda_2_343 -1e0
 t_2_343 COST 1e0
 t_2_343 absp_2_343 -1e0
 t_2_343 absm_2_343 -1e0
 th_2_344 dth_2_343 1e0
 th_2_344 dth_2_344 -1e0
 th_2_344 absp_2_344 1e0
 th_2_344 absm_2_344 -1e0
 da_2_344 dda_2_343 1e0
 da_2_344 dth_2_344 1.382309853962949e-6
 da_2_344 dda_2_344 -1e0
 t_2_344 COST 1e0
 t_2_344 absp_2_344 -1e0
 t_2_344 absm_2_344 -1e0
 th_2_345 dth_2_344 1e0
 th_2_345 dth_2_345 -1e0
 th_2_345 absp_2_345 1e0
 th_2_345 absm_2_345 -1e0
 da_2_345 dda_2_344 1e0
 da_2_345 dth_2_345 1.382309853962949e-6
 da_2_345 dda_2_345 -1e0
 t_2_345 COST 1e0
 t_2_345 absp_2_345 -1e0
 t_2_345 absm_2_345 -1e0
 th_2_346 dth_2_345 1e0
 th_2_346 dth_2_346 -1e0
 th_2_346 absp_2_346 1e0
 th_2_346 absm_2_346 -1e0
 da_2_346 dda_2_345 1e0
 da_2_346 dth_2_346 1.382309853962949e-6
 da_2_346 dda_2_346 -1e0
 t_2_346 COST 1e0
 t_2_346 absp_2_346 -1e0
 t_2_346 absm_2_346 -1e0
 th_2_347 dth_2_346 1e0
 th_2_347 dth_2_347 -1e0
 th_2_347 absp_2_347 1e0
 th_2_347 absm_2_347 -1e0
 da_2_347 dda_2_346 1e0
 da_2_347 dth_2_347 1.382309853962949e-6
 da_2_347 dda_2_347 -1e0
 t_2_347 COST 1e0
 t_2_347 absp_2_347 -1e0
 t_2_347 absm_2_347 -1e0
 th_2_348 dth_2_347 1e0
 th_2_348 dth_2_348 -1e0
 th_2_348 absp_2_348 1e0
 th_2_348 absm_2_348 -1e0
 da_2_348 dda_2_347 1e0
 da_2_348 dth_2_348 1.382309853962949e-6
 da_2_348 dda_2_348 -1e0
 t_2_348 COST 1e0
 t_2_348 absp_2_348 -1e0
 t_2_348 absm_2_348 -1e0
 th_2_349 dth_2_348 1e0
 th_2_349 dth_2_349 -1e0
 th_2_349 absp_2_349 1e0
 th_2_349 absm_2_349 -1e0
 da_2_349 dda_2_348 1e0
 da_2_349 dth_2_349 1.382309853962949e-6
 da_2_349 dda_2_349 -1e0
 t_2_349 COST 1e0
 t_2_349 absp_2_349 -1e0
 t_2_349 absm_2_349 -1e0
 th_2_350 dth_2_349 1e0
 th_2_350 dth_2_350 -1e0
 th_2_350 absp_2_350 1e0
 th_2_350 absm_2_350 -1e0
 da_2_350 dda_2_349 1e0
 da_2_350 dth_2_350 1.382309853962949e-6
 da_2_350 dda_2_350 -1e0
 t_2_350 COST 1e0
 t_2_350 absp_2_350 -1e0
 t_2_350 absm_2_350 -1e0
 th_2_351 dth_2_350 1e0
 th_2_351 dth_2_351 -1e0
 th_2_351 absp_2_351 1e0
 th_2_351 absm_2_351 -1e0
 da_2_351 dda_2_350 1e0
 da_2_351 dth_2_351 1.382309853962949e-6
 da_2_351 dda_2_351 -1e0
 t_2_351 COST 1e0
 t_2_351 absp_2_351 -1e0
 t_2_351 absm_2_351 -1e0
 th_2_352 dth_2_351 1e0
 th_2_352 dth_2_352 -1e0
 th_2_352 absp_2_352 1e0
 th_2_352 absm_2_352 -1e0
 da_2_352 dda_2_351 1e0
 da_2_352 dth_2_352 1.382309853962949e-6
 da_2_352 dda_2_352 -1e0
 t_2_352 COST 1e0
 t_2_352 absp_2_352 -1e0
 t_2_352 absm_2_352 -1e0
 th_2_353 dth_2_352 1e0
 th_2_353 dth_2_353 -1e0
 th_2_353 absp_2_353 1e0
 th_2_353 absm_2_353 -1e0
 da_2_353 dda_2_352 1e0
 da_2_353 dth_2_353 1.382309853962949e-6
 da_2_353 dda_2_353 -1e0
 t_2_353 COST 1e0
 t_2_353 absp_2_353 -1e0
 t_2_353 absm_2_353 -1e0
 th_2_354 dth_2_353 1e0
 th_2_354 dth_2_354 -1e0
 th_2_354 absp_2_354 1e0
 th_2_354 absm_2_354 -1e0
 da_2_354 dda_2_353 1e0
 da_2_354 dth_2_354 1.382309853962949e-6
 da_2_354 dda_2_354 -1e0
 t_2_354 COST 1e0
 t_2_354 absp_2_354 -1e0
 t_2_354 absm_2_354 -1e0
 th_2_355 dth_2_354 1e0
 th_2_355 dth_2_355 -1e0
 th_2_355 absp_2_355 1e0
 th_2_355 absm_2_355 -1e0
 da_2_355 dda_2_354 1e0
 da_2_355 dth_2_355 1.382309853962949e-6
 da_2_355 dda_2_355 -1e0
 t_2_355 COST 1e0
 t_2_355 absp_2_355 -1e0
 t_2_355 absm_2_355 -1e0
 th_2_356 dth_2_355 1e0
 th_2_356 dth_2_356 -1e0
 th_2_356 absp_2_356 1e0
 th_2_356 absm_2_356 -1e0
 da_2_356 dda_2_355 1e0
 da_2_356 dth_2_356 1.382309853962949e-6
 da_2_356 dda_2_356 -1e0
 t_2_356 COST 1e0
 t_2_356 absp_2_356 -1e0
 t_2_356 absm_2_356 -1e0
 th_2_357 dth_2_356 1e0
 th_2_357 dth_2_357 -1e0
 th_2_357 absp_2_357 1e0
 th_2_357 absm_2_357 -1e0
 da_2_357 dda_2_356 1e0
 da_2_357 dth_2_357 1.382309853962949e-6
 da_2_357 dda_2_357 -1e0
 t_2_357 COST 1e0
 t_2_357 absp_2_357 -1e0
 t_2_357 absm_2_357 -1e0
 th_2_358 dth_2_357 1e0
 th_2_358 dth_2_358 -1e0
 th_2_358 absp_2_358 1e0
 th_2_358 absm_2_358 -1e0
 da_2_358 dda_2_357 1e0
 da_2_358 dth_2_358 1.382309853962949e-6
 da_2_358 dda_2_358 -1e0
 t_2_358 COST 1e0
 t_2_358 absp_2_358 -1e0
 t_2_358 absm_2_358 -1e0
 th_2_359 dth_2_358 1e0
 th_2_359 dth_2_359 -1e0
 th_2_359 absp_2_359 1e0
 th_2_359 absm_2_359 -1e0
 da_2_359 dda_2_358 1e0
 da_2_359 dth_2_359 1.382309853962949e-6
 da_2_359 dda_2_359 -1e0
 t_2_359 COST 1e0
 t_2_359 absp_2_359 -1e0
 t_2_359 absm_2_359 -1e0
 th_2_360 dth_2_359 1e0
 th_2_360 dth_2_360 -1e0
 th_2_360 absp_2_360 1e0
 th_2_360 absm_2_360 -1e0
 da_2_360 dda_2_359 1e0
 da_2_360 dth_2_360 1.382309853962949e-6
 da_2_360 dda_2_360 -1e0
 t_2_360 COST 1e0
 t_2_360 absp_2_360 -1e0
 t_2_360 absm_2_360 -1e0
 th_2_361 dth_2_360 1e0
 th_2_361 dth_2_361 -1e0
 th_2_361 absp_2_361 1e0
 th_2_361 absm_2_361 -1e0
 da_2_361 dda_2_360 1e0
 da_2_361 dth_2_361 1.382309853962949e-6
 da_2_361 dda_2_361 -1e0
 t_2_361 COST 1e0
 t_2_361 absp_2_361 -1e0
 t_2_361 absm_2_361 -1e0
 th_2_362 dth_2_361 1e0
 th_2_362 dth_2_362 -1e0
 th_2_362 absp_2_362 1e0
 th_2_362 absm_2_362 -1e0
 da_2_362 dda_2_361 1e0
 da_2_362 dth_2_362 1.382309853962949e-6
 da_2_362 dda_2_362 -1e0
 t_2_362 COST 1e0
 t_2_362 absp_2_362 -1e0
 t_2_362 absm_2_362 -1e0
 th_2_363 dth_2_362 1e0
 th_2_363 dth_2_363 -1e0
 th_2_363 absp_2_363 1e0
 th_2_363 absm_2_363 -1e0
 da_2_363 dda_2_362 1e0
 da_2_363 dth_2_363 1.382309853962949e-6
 da_2_363 dda_2_363 -1e0
 t_2_363 COST 1e0
 t_2_363 absp_2_363 -1e0
 t_2_363 absm_2_363 -1e0
 th_2_364 dth_2_363 1e0
 th_2_364 dth_2_364 -1e0
 th_2_364 absp_2_364 1e0
 th_2_364 absm_2_364 -1e0
 da_2_364 dda_2_363 1e0
 da_2_364 dth_2_364 1.382309853962949e-6
 da_2_364 dda_2_364 -1e0
 t_2_364 COST 1e0
 t_2_364 absp_2_364 -1e0
 t_2_364 absm_2_364 -1e0
 th_2_365 dth_2_364 1e0
 th_2_365 dth_2_365 -1e0
 th_2_365 absp_2_365 1e0
 th_2_365 absm_2_365 -1e0
 da_2_365 dda_2_364 1e0
 da_2_365 dth_2_365 1.382309853962949e-6
 da_2_365 dda_2_365 -1e0
 t_2_365 COST 1e0
 t_2_365 absp_2_365 -1e0
 t_2_365 absm_2_365 -1e0
 th_2_366 dth_2_365 1e0
 th_2_366 dth_2_366 -1e0
 th_2_366 absp_2_366 1e0
 th_2_366 absm_2_366 -1e0
 da_2_366 dda_2_365 1e0
 da_2_366 dth_2_366 1.382309853962949e-6
 da_2_366 dda_2_366 -1e0
 t_2_366 COST 1e0
 t_2_366 absp_2_366 -1e0
 t_2_366 absm_2_366 -1e0
 th_2_367 dth_2_366 1e0
 th_2_367 dth_2_367 -1e0
 th_2_367 absp_2_367 1e0
 th_2_367 absm_2_367 -1e0
 da_2_367 dda_2_366 1e0
 da_2_367 dth_2_367 1.382309853962949e-6
 da_2_367 dda_2_367 -1e0
 t_2_367 COST 1e0
 t_2_367 absp_2_367 -1e0
 t_2_367 absm_2_367 -1e0
 th_2_368 dth_2_367 1e0
 th_2_368 dth_2_368 -1e0
 th_2_368 absp_2_368 1e0
 th_2_368 absm_2_368 -1e0
 da_2_368 dda_2_367 1e0
 da_2_368 dth_2_368 1.382309853962949e-6
 da_2_368 dda_2_368 -1e0
 t_2_368 COST 1e0
 t_2_368 absp_2_368 -1e0
 t_2_368 absm_2_368 -1e0
 th_2_369 dth_2_368 1e0
 th_2_369 dth_2_369 -1e0
 th_2_369 absp_2_369 1e0
 th_2_369 absm_2_369 -1e0
 da_2_369 dda_2_368 1e0
 da_2_369 dth_2_369 1.382309853962949e-6
 da_2_369 dda_2_369 -1e0
 t_2_369 COST 1e0
 t_2_369 absp_2_369 -1e0
 t_2_369 absm_2_369 -1e0
 th_2_370 dth_2_369 1e0
 th_2_370 dth_2_370 -1e0
 th_2_370 absp_2_370 1e0
 th_2_370 absm_2_370 -1e0
 da_2_370 dda_2_369 1e0
 da_2_370 dth_2_370 1.382309853962949e-6
 da_2_370 dda_2_370 -1e0
 t_2_370 COST 1e0
 t_2_370 absp_2_370 -1e0
 t_2_370 absm_2_370 -1e0
 th_2_371 dth_2_370 1e0
 th_2_371 dth_2_371 -1e0
 th_2_371 absp_2_371 1e0
 th_2_371 absm_2_371 -1e0
 da_2_371 dda_2_370 1e0
 da_2_371 dth_2_371 1.382309853962949e-6
 da_2_371 dda_2_371 -1e0
 t_2_371 COST 1e0
 t_2_371 absp_2_371 -1e0
 t_2_371 absm_2_371 -1e0
 th_2_372 dth_2_371 1e0
 th_2_372 dth_2_372 -1e0
 th_2_372 absp_2_372 1e0
 th_2_372 absm_2_372 -1e0
 da_2_372 dda_2_371 1e0
 da_2_372 dth_2_372 1.382309853962949e-6
 da_2_372 dda_2_372 -1e0
 t_2_372 COST 1e0
 t_2_372 absp_2_372 -1e0
 t_2_372 absm_2_372 -1e0
 th_2_373 dth_2_372 1e0
 th_2_373 dth_2_373 -1e0
 th_2_373 absp_2_373 1e0
 th_2_373 absm_2_373 -1e0
 da_2_373 dda_2_372 1e0
 da_2_373 dth_2_373 1.382309853962949e-6
 da_2_373 dda_2_373 -1e0
 t_2_373 COST 1e0
 t_2_373 absp_2_373 -1e0
 t_2_373 absm_2_373 -1e0
 th_2_374 dth_2_373 1e0
 th_2_374 dth_2_374 -1e0
 th_2_374 absp_2_374 1e0
 th_2_374 absm_2_374 -1e0
 da_2_374 dda_2_373 1e0
 da_2_374 dth_2_374 1.382309853962949e-6
 da_2_374 dda_2_374 -1e0
 t_2_374 COST 1e0
 t_2_374 absp_2_374 -1e0
 t_2_374 absm_2_374 -1e0
 th_2_375 dth_2_374 1e0
 th_2_375 dth_2_375 -1e0
 th_2_375 absp_2_375 1e0
 th_2_375 absm_2_375 -1e0
 da_2_375 dda_2_374 1e0
 da_2_375 dth_2_375 1.382309853962949e-6
 da_2_375 dda_2_375 -1e0
 t_2_375 COST 1e0
 t_2_375 absp_2_375 -1e0
 t_2_375 absm_2_375 -1e0
 th_2_376 dth_2_375 1e0
 th_2_376 dth_2_376 -1e0
 th_2_376 absp_2_376 1e0
 th_2_376 absm_2_376 -1e0
 da_2_376 dda_2_375 1e0
 da_2_376 dth_2_376 1.382309853962949e-6
 da_2_376 dda_2_376 -1e0
 t_2_376 COST 1e0
 t_2_376 absp_2_376 -1e0
 t_2_376 absm_2_376 -1e0
 th_2_377 dth_2_376 1e0
 th_2_377 dth_2_377 -1e0
 th_2_377 absp_2_377 1e0
 th_2_377 absm_2_377 -1e0
 da_2_377 dda_2_376 1e0
 da_2_377 dth_2_377 1.382309853962949e-6
 da_2_377 dda_2_377 -1e0
 t_2_377 COST 1e0
 t_2_377 absp_2_377 -1e0
 t_2_377 absm_2_377 -1e0
 th_2_378 dth_2_377 1e0
 th_2_378 dth_2_378 -1e0
 th_2_378 absp_2_378 1e0
 th_2_378 absm_2_378 -1e0
 da_2_378 dda_2_377 1e0
 da_2_378 dth_2_378 1.382309853962949e-6
 da_2_378 dda_2_378 -1e0
 t_2_378 COST 1e0
 t_2_378 absp_2_378 -1e0
 t_2_378 absm_2_378 -1e0
 th_2_379 dth_2_378 1e0
 th_2_379 dth_2_379 -1e0
 th_2_379 absp_2_379 1e0
 th_2_379 absm_2_379 -1e0
 da_2_379 dda_2_378 1e0
 da_2_379 dth_2_379 1.382309853962949e-6
 da_2_379 dda_2_379 -1e0
 t_2_379 COST 1e0
 t_2_379 absp_2_379 -1e0
 t_2_379 absm_2_379 -1e0
 th_2_380 dth_2_379 1e0
 th_2_380 dth_2_380 -1e0
 th_2_380 absp_2_380 1e0
 th_2_380 absm_2_380 -1e0
 da_2_380 dda_2_379 1e0
 da_2_380 dth_2_380 1.382309853962949e-6
 da_2_380 dda_2_380 -1e0
 t_2_380 COST 1e0
 t_2_380 absp_2_380 -1e0
 t_2_380 absm_2_380 -1e0
 th_2_381 dth_2_380 1e0
 th_2_381 dth_2_381 -1e0
 th_2_381 absp_2_381 1e0
 th_2_381 absm_2_381 -1e0
 da_2_381 dda_2_380 1e0
 da_2_381 dth_2_381 1.382309853962949e-6
 da_2_381 dda_2_381 -1e0
 t_2_381 COST 1e0
 t_2_381 absp_2_381 -1e0
 t_2_381 absm_2_381 -1e0
 th_2_382 dth_2_381 1e0
 th_2_382 dth_2_382 -1e0
 th_2_382 absp_2_382 1e0
 th_2_382 absm_2_382 -1e0
 da_2_382 dda_2_381 1e0
 da_2_382 dth_2_382 1.382309853962949e-6
 da_2_382 dda_2_382 -1e0
 t_2_382 COST 1e0
 t_2_382 absp_2_382 -1e0
 t_2_382 absm_2_382 -1e0
 th_2_383 dth_2_382 1e0
 th_2_383 dth_2_383 -1e0
 th_2_383 absp_2_383 1e0
 th_2_383 absm_2_383 -1e0
 da_2_383 dda_2_382 1e0
 da_2_383 dth_2_383 1.382309853962949e-6
 da_2_383 dda_2_383 -1e0
 t_2_383 COST 1e0
 t_2_383 absp_2_383 -1e0
 t_2_383 absm_2_383 -1e0
 th_2_384 dth_2_383 1e0
 th_2_384 dth_2_384 -1e0
 th_2_384 absp_2_384 1e0
 th_2_384 absm_2_384 -1e0
 da_2_384 dda_2_383 1e0
 da_2_384 dth_2_384 1.382309853962949e-6
 da_2_384 dda_2_384 -1e0
 t_2_384 COST 1e0
 t_2_384 absp_2_384 -1e0
 t_2_384 absm_2_384 -1e0
 th_2_385 dth_2_384 1e0
 th_2_385 dth_2_385 -1e0
 th_2_385 absp_2_385 1e0
 th_2_385 absm_2_385 -1e0
 da_2_385 dda_2_384 1e0
 da_2_385 dth_2_385 1.382309853962949e-6
 da_2_385 dda_2_385 -1e0
 t_2_385 COST 1e0
 t_2_385 absp_2_385 -1e0
 t_2_385 absm_2_385 -1e0
 th_2_386 dth_2_385 1e0
 th_2_386 dth_2_386 -1e0
 th_2_386 absp_2_386 1e0
 th_2_386 absm_2_386 -1e0
 da_2_386 dda_2_385 1e0
 da_2_386 dth_2_386 1.382309853962949e-6
 da_2_386 dda_2_386 -1e0
 t_2_386 COST 1e0
 t_2_386 absp_2_386 -1e0
 t_2_386 absm_2_386 -1e0
 th_2_387 dth_2_386 1e0
 th_2_387 dth_2_387 -1e0
 th_2_387 absp_2_387 1e0
 th_2_387 absm_2_387 -1e0
 da_2_387 dda_2_386 1e0
 da_2_387 dth_2_387 1.382309853962949e-6
 da_2_387 dda_2_387 -1e0
 t_2_387 COST 1e0
 t_2_387 absp_2_387 -1e0
 t_2_387 absm_2_387 -1e0
 th_2_388 dth_2_387 1e0
 th_2_388 dth_2_388 -1e0
 th_2_388 absp_2_388 1e0
 th_2_388 absm_2_388 -1e0
 da_2_388 dda_2_387 1e0
 da_2_388 dth_2_388 1.382309853962949e-6
 da_2_388 dda_2_388 -1e0
 t_2_388 COST 1e0
 t_2_388 absp_2_388 -1e0
 t_2_388 absm_2_388 -1e0
 th_2_389 dth_2_388 1e0
 th_2_389 dth_2_389 -1e0
 th_2_389 absp_2_389 1e0
 th_2_389 absm_2_389 -1e0
 da_2_389 dda_2_388 1e0
 da_2_389 dth_2_389 1.382309853962949e-6
 da_2_389 dda_2_389 -1e0
 t_2_389 COST 1e0
 t_2_389 absp_2_389 -1e0
 t_2_389 absm_2_389 -1e0
 th_2_390 dth_2_389 1e0
 th_2_390 dth_2_390 -1e0
 th_2_390 absp_2_390 1e0
 th_2_390 absm_2_390 -1e0
 da_2_390 dda_2_389 1e0
 da_2_390 dth_2_390 1.382309853962949e-6
 da_2_390 dda_2_390 -1e0
 t_2_390 COST 1e0
 t_2_390 absp_2_390 -1e0
 t_2_390 absm_2_390 -1e0
 th_2_391 dth_2_390 1e0
 th_2_391 dth_2_391 -1e0
 th_2_391 absp_2_391 1e0
 th_2_391 absm_2_391 -1e0
 da_2_391 dda_2_390 1e0
 da_2_391 dth_2_391 1.382309853962949e-6
 da_2_391 dda_2_391 -1e0
 t_2_391 COST 1e0
 t_2_391 absp_2_391 -1e0
 t_2_391 absm_2_391 -1e0
 th_2_392 dth_2_391 1e0
 th_2_392 dth_2_392 -1e0
 th_2_392 absp_2_392 1e0
 th_2_392 absm_2_392 -1e0
 da_2_392 dda_2_391 1e0
 da_2_392 dth_2_392 1.382309853962949e-6
 da_2_392 dda_2_392 -1e0
 t_2_392 COST 1e0
 t_2_392 absp_2_392 -1e0
 t_2_392 absm_2_392 -1e0
 th_2_393 dth_2_392 1e0
 th_2_393 dth_2_393 -1e0
 th_2_393 absp_2_393 1e0
 th_2_393 absm_2_393 -1e0
 da_2_393 dda_2_392 1e0
 da_2_393 dth_2_393 1.382309853962949e-6
 da_2_393 dda_2_393 -1e0
 t_2_393 COST 1e0
 t_2_393 absp_2_393 -1e0
 t_2_393 absm_2_393 -1e0
 th_2_394 dth_2_393 1e0
 th_2_394 dth_2_394 -1e0
 th_2_394 absp_2_394 1e0
 th_2_394 absm_2_394 -1e0
 da_2_394 dda_2_393 1e0
 da_2_394 dth_2_394 1.382309853962949e-6
 da_2_394 dda_2_394 -1e0
 t_2_394 COST 1e0
 t_2_394 absp_2_394 -1e0
 t_2_394 absm_2_394 -1e0
 th_2_395 dth_2_394 1e0
 th_2_395 dth_2_395 -1e0
 th_2_395 absp_2_395 1e0
 th_2_395 absm_2_395 -1e0
 da_2_395 dda_2_394 1e0
 da_2_395 dth_2_395 1.382309853962949e-6
 da_2_395 dda_2_395 -1e0
 t_2_395 COST 1e0
 t_2_395 absp_2_395 -1e0
 t_2_395 absm_2_395 -1e0
 th_2_396 dth_2_395 1e0
 th_2_396 dth_2_396 -1e0
 th_2_396 absp_2_396 1e0
 th_2_396 absm_2_396 -1e0
 da_2_396 dda_2_395 1e0
 da_2_396 dth_2_396 1.382309853962949e-6
 da_2_396 dda_2_396 -1e0
 t_2_396 COST 1e0
 t_2_396 absp_2_396 -1e0
 t_2_396 absm_2_396 -1e0
 th_2_397 dth_2_396 1e0
 th_2_397 dth_2_397 -1e0
 th_2_397 absp_2_397 1e0
 th_2_397 absm_2_397 -1e0
 da_2_397 dda_2_396 1e0
 da_2_397 dth_2_397 1.382309853962949e-6
 da_2_397 dda_2_397 -1e0
 t_2_397 COST 1e0
 t_2_397 absp_2_397 -1e0
 t_2_397 absm_2_397 -1e0
 th_2_398 dth_2_397 1e0
 th_2_398 dth_2_398 -1e0
 th_2_398 absp_2_398 1e0
 th_2_398 absm_2_398 -1e0
 da_2_398 dda_2_397 1e0
 da_2_398 dth_2_398 1.382309853962949e-6
 da_2_398 dda_2_398 -1e0
 t_2_398 COST 1e0
 t_2_398 absp_2_398 -1e0
 t_2_398 absm_2_398 -1e0
 th_2_399 dth_2_398 1e0
 th_2_399 dth_2_399 -1e0
 th_2_399 absp_2_399 1e0
 th_2_399 absm_2_399 -1e0
 da_2_399 dda_2_398 1e0
 da_2_399 dth_2_399 1.382309853962949e-6
 da_2_399 dda_2_399 -1e0
 t_2_399 COST 1e0
 t_2_399 absp_2_399 -1e0
 t_2_399 absm_2_399 -1e0
 th_2_400 dth_2_399 1e0
 th_2_400 dth_2_400 -1e0
 th_2_400 absp_2_400 1e0
 th_2_400 absm_2_400 -1e0
 da_2_400 dda_2_399 1e0
 da_2_400 dth_2_400 1.382309853962949e-6
 da_2_400 dda_2_400 -1e0
 t_2_400 COST 1e0
 t_2_400 absp_2_400 -1e0
 t_2_400 absm_2_400 -1e0
 th_2_401 dth_2_400 1e0
 th_2_401 dth_2_401 -1e0
 th_2_401 absp_2_401 1e0
 th_2_401 absm_2_401 -1e0
 da_2_401 dda_2_400 1e0
 da_2_401 dth_2_401 1.382309853962949e-6
 da_2_401 dda_2_401 -1e0
 t_2_401 COST 1e0
 t_2_401 absp_2_401 -1e0
 t_2_401 absm_2_401 -1e0
 th_2_402 dth_2_401 1e0
 th_2_402 dth_2_402 -1e0
 th_2_402 absp_2_402 1e0
 th_2_402 absm_2_402 -1e0
 da_2_402 dda_2_401 1e0
 da_2_402 dth_2_402 1.382309853962949e-6
 da_2_402 dda_2_402 -1e0
 t_2_402 COST 1e0
 t_2_402 absp_2_402 -1e0
 t_2_402 absm_2_402 -1e0
 th_2_403 dth_2_402 1e0
 th_2_403 dth_2_403 -1e0
 th_2_403 absp_2_403 1e0
 th_2_403 absm_2_403 -1e0
 da_2_403 dda_2_402 1e0
 da_2_403 dth_2_403 1.382309853962949e-6
 da_2_403 dda_2_403 -1e0
 t_2_403 COST 1e0
 t_2_403 absp_2_403 -1e0
 t_2_403 absm_2_403 -1e0
 th_2_404 dth_2_403 1e0
 th_2_404 dth_2_404 -1e0
 th_2_404 absp_2_404 1e0
 th_2_404 absm_2_404 -1e0
 da_2_404 dda_2_403 1e0
 da_2_404 dth_2_404 1.382309853962949e-6
 da_2_404 dda_2_404 -1e0
 t_2_404 COST 1e0
 t_2_404 absp_2_404 -1e0
 t_2_404 absm_2_404 -1e0
 th_2_405 dth_2_404 1e0
 th_2_405 dth_2_405 -1e0
 th_2_405 absp_2_405 1e0
 th_2_405 absm_2_405 -1e0
 da_2_405 dda_2_404 1e0
 da_2_405 dth_2_405 1.382309853962949e-6
 da_2_405 dda_2_405 -1e0
 t_2_405 COST 1e0
 t_2_405 absp_2_405 -1e0
 t_2_405 absm_2_405 -1e0
 th_2_406 dth_2_405 1e0
 th_2_406 dth_2_406 -1e0
 th_2_406 absp_2_406 1e0
 th_2_406 absm_2_406 -1e0
 da_2_406 dda_2_405 1e0
 da_2_406 dth_2_406 1.382309853962949e-6
 da_2_406 dda_2_406 -1e0
 t_2_406 COST 1e0
 t_2_406 absp_2_406 -1e0
 t_2_406 absm_2_406 -1e0
 th_2_407 dth_2_406 1e0
 th_2_407 dth_2_407 -1e0
 th_2_407 absp_2_407 1e0
 th_2_407 absm_2_407 -1e0
 da_2_407 dda_2_406 1e0
 da_2_407 dth_2_407 1.382309853962949e-6
 da_2_407 dda_2_407 -1e0
 t_2_407 COST 1e0
 t_2_407 absp_2_407 -1e0
 t_2_407 absm_2_407 -1e0
 th_2_408 dth_2_407 1e0
 th_2_408 dth_2_408 -1e0
 th_2_408 absp_2_408 1e0
 th_2_408 absm_2_408 -1e0
 da_2_408 dda_2_407 1e0
 da_2_408 dth_2_408 1.382309853962949e-6
 da_2_408 dda_2_408 -1e0
 t_2_408 COST 1e0
 t_2_408 absp_2_408 -1e0
 t_2_408 absm_2_408 -1e0
 th_2_409 dth_2_408 1e0
 th_2_409 dth_2_409 -1e0
 th_2_409 absp_2_409 1e0
 th_2_409 absm_2_409 -1e0
 da_2_409 dda_2_408 1e0
 da_2_409 dth_2_409 1.382309853962949e-6
 da_2_409 dda_2_409 -1e0
 t_2_409 COST 1e0
 t_2_409 absp_2_409 -1e0
 t_2_409 absm_2_409 -1e0
 th_2_410 dth_2_409 1e0
 th_2_410 dth_2_410 -1e0
 th_2_410 absp_2_410 1e0
 th_2_410 absm_2_410 -1e0
 da_2_410 dda_2_409 1e0
 da_2_410 dth_2_410 1.382309853962949e-6
 da_2_410 dda_2_410 -1e0
 t_2_410 COST 1e0
 t_2_410 absp_2_410 -1e0
 t_2_410 absm_2_410 -1e0
 th_2_411 dth_2_410 1e0
 th_2_411 dth_2_411 -1e0
 th_2_411 absp_2_411 1e0
 th_2_411 absm_2_411 -1e0
 da_2_411 dda_2_410 1e0
 da_2_411 dth_2_411 1.382309853962949e-6
 da_2_411 dda_2_411 -1e0
 t_2_411 COST 1e0
 t_2_411 absp_2_411 -1e0
 t_2_411 absm_2_411 -1e0
 th_2_412 dth_2_411 1e0
 th_2_412 dth_2_412 -1e0
 th_2_412 absp_2_412 1e0
 th_2_412 absm_2_412 -1e0
 da_2_412 dda_2_411 1e0
 da_2_412 dth_2_412 1.382309853962949e-6
 da_2_412 dda_2_412 -1e0
 t_2_412 COST 1e0
 t_2_412 absp_2_412 -1e0
 t_2_412 absm_2_412 -1e0
 th_2_413 dth_2_412 1e0
 th_2_413 dth_2_413 -1e0
 th_2_413 absp_2_413 1e0
 th_2_413 absm_2_413 -1e0
 da_2_413 dda_2_412 1e0
 da_2_413 dth_2_413 1.382309853962949e-6
 da_2_413 dda_2_413 -1e0
 t_2_413 COST 1e0
 t_2_413 absp_2_413 -1e0
 t_2_413 absm_2_413 -1e0
 th_2_414 dth_2_413 1e0
 th_2_414 dth_2_414 -1e0
 th_2_414 absp_2_414 1e0
 th_2_414 absm_2_414 -1e0
 da_2_414 dda_2_413 1e0
 da_2_414 dth_2_414 1.382309853962949e-6
 da_2_414 dda_2_414 -1e0
 t_2_414 COST 1e0
 t_2_414 absp_2_414 -1e0
 t_2_414 absm_2_414 -1e0
 th_2_415 dth_2_414 1e0
 th_2_415 dth_2_415 -1e0
 th_2_415 absp_2_415 1e0
 th_2_415 absm_2_415 -1e0
 da_2_415 dda_2_414 1e0
 da_2_415 dth_2_415 1.382309853962949e-6
 da_2_415 dda_2_415 -1e0
 t_2_415 COST 1e0
 t_2_415 absp_2_415 -1e0
 t_2_415 absm_2_415 -1e0
 th_2_416 dth_2_415 1e0
 th_2_416 dth_2_416 -1e0
 th_2_416 absp_2_416 1e0
 th_2_416 absm_2_416 -1e0
 da_2_416 dda_2_415 1e0
 da_2_416 dth_2_416 1.382309853962949e-6
 da_2_416 dda_2_416 -1e0
 t_2_416 COST 1e0
 t_2_416 absp_2_416 -1e0
 t_2_416 absm_2_416 -1e0
 th_2_417 dth_2_416 1e0
 th_2_417 dth_2_417 -1e0
 th_2_417 absp_2_417 1e0
 th_2_417 absm_2_417 -1e0
 da_2_417 dda_2_416 1e0
 da_2_417 dth_2_417 1.382309853962949e-6
 da_2_417 dda_2_417 -1e0
 t_2_417 COST 1e0
 t_2_417 absp_2_417 -1e0
 t_2_417 absm_2_417 -1e0
 th_2_418 dth_2_417 1e0
 th_2_418 dth_2_418 -1e0
 th_2_418 absp_2_418 1e0
 th_2_418 absm_2_418 -1e0
 da_2_418 dda_2_417 1e0
 da_2_418 dth_2_418 1.382309853962949e-6
 da_2_418 dda_2_418 -1e0
 t_2_418 COST 1e0
 t_2_418 absp_2_418 -1e0
 t_2_418 absm_2_418 -1e0
 th_2_419 dth_2_418 1e0
 th_2_419 dth_2_419 -1e0
 th_2_419 absp_2_419 1e0
 th_2_419 absm_2_419 -1e0
 da_2_419 dda_2_418 1e0
 da_2_419 dth_2_419 1.382309853962949e-6
 da_2_419 dda_2_419 -1e0
 t_2_419 COST 1e0
 t_2_419 absp_2_419 -1e0
 t_2_419 absm_2_419 -1e0
 th_2_420 dth_2_419 1e0
 th_2_420 dth_2_420 -1e0
 th_2_420 absp_2_420 1e0
 th_2_420 absm_2_420 -1e0
 da_2_420 dda_2_419 1e0
 da_2_420 dth_2_420 1.382309853962949e-6
 da_2_420 dda_2_420 -1e0
 t_2_420 COST 1e0
 t_2_420 absp_2_420 -1e0
 t_2_420 absm_2_420 -1e0
 th_2_421 dth_2_420 1e0
 th_2_421 dth_2_421 -1e0
 th_2_421 absp_2_421 1e0
 th_2_421 absm_2_421 -1e0
 da_2_421 dda_2_420 1e0
 da_2_421 dth_2_421 1.382309853962949e-6
 da_2_421 dda_2_421 -1e0
 t_2_421 COST 1e0
 t_2_421 absp_2_421 -1e0
 t_2_421 absm_2_421 -1e0
 th_2_422 dth_2_421 1e0
 th_2_422 dth_2_422 -1e0
 th_2_422 absp_2_422 1e0
 th_2_422 absm_2_422 -1e0
 da_2_422 dda_2_421 1e0
 da_2_422 dth_2_422 1.382309853962949e-6
 da_2_422 dda_2_422 -1e0
 t_2_422 COST 1e0
 t_2_422 absp_2_422 -1e0
 t_2_422 absm_2_422 -1e0
 th_2_423 dth_2_422 1e0
 th_2_423 dth_2_423 -1e0
 th_2_423 absp_2_423 1e0
 th_2_423 absm_2_423 -1e0
 da_2_423 dda_2_422 1e0
 da_2_423 dth_2_423 1.382309853962949e-6
 da_2_423 dda_2_423 -1e0
 t_2_423 COST 1e0
 t_2_423 absp_2_423 -1e0
 t_2_423 absm_2_423 -1e0
 th_2_424 dth_2_423 1e0
 th_2_424 dth_2_424 -1e0
 th_2_424 absp_2_424 1e0
 th_2_424 absm_2_424 -1e0
 da_2_424 dda_2_423 1e0
 da_2_424 dth_2_424 1.382309853962949e-6
 da_2_424 dda_2_424 -1e0
 t_2_424 COST 1e0
 t_2_424 absp_2_424 -1e0
 t_2_424 absm_2_424 -1e0
 th_2_425 dth_2_424 1e0
 th_2_425 dth_2_425 -1e0
 th_2_425 absp_2_425 1e0
 th_2_425 absm_2_425 -1e0
 da_2_425 dda_2_424 1e0
 da_2_425 dth_2_425 1.382309853962949e-6
 da_2_425 dda_2_425 -1e0
 t_2_425 COST 1e0
 t_2_425 absp_2_425 -1e0
 t_2_425 absm_2_425 -1e0
 th_2_426 dth_2_425 1e0
 th_2_426 dth_2_426 -1e0
 th_2_426 absp_2_426 1e0
 th_2_426 absm_2_426 -1e0
 da_2_426 dda_2_425 1e0
 da_2_426 dth_2_426 1.382309853962949e-6
 da_2_426 dda_2_426 -1e0
 t_2_426 COST 1e0
 t_2_426 absp_2_426 -1e0
 t_2_426 absm_2_426 -1e0
 th_2_427 dth_2_426 1e0
 th_2_427 dth_2_427 -1e0
 th_2_427 absp_2_427 1e0
 th_2_427 absm_2_427 -1e0
 da_2_427 dda_2_426 1e0
 da_2_427 dth_2_427 1.382309853962949e-6
 da_2_427 dda_2_427 -1e0
 t_2_427 COST 1e0
 t_2_427 absp_2_427 -1e0
 t_2_427 absm_2_427 -1e0
 th_2_428 dth_2_427 1e0
 th_2_428 dth_2_428 -1e0
 th_2_428 absp_2_428 1e0
 th_2_428 absm_2_428 -1e0
 da_2_428 dda_2_427 1e0
 da_2_428 dth_2_428 1.382309853962949e-6
 da_2_428 dda_2_428 -1e0
 t_2_428 COST 1e0
 t_2_428 absp_2_428 -1e0
 t_2_428 absm_2_428 -1e0
 th_2_429 dth_2_428 1e0
 th_2_429 dth_2_429 -1e0
 th_2_429 absp_2_429 1e0
 th_2_429 absm_2_429 -1e0
 da_2_429 dda_2_428 1e0
 da_2_429 dth_2_429 1.382309853962949e-6
 da_2_429 dda_2_429 -1e0
 t_2_429 COST 1e0
 t_2_429 absp_2_429 -1e0
 t_2_429 absm_2_429 -1e0
 th_2_430 dth_2_429 1e0
 th_2_430 dth_2_430 -1e0
 th_2_430 absp_2_430 1e0
 th_2_430 absm_2_430 -1e0
 da_2_430 dda_2_429 1e0
 da_2_430 dth_2_430 1.382309853962949e-6
 da_2_430 dda_2_430 -1e0
 t_2_430 COST 1e0
 t_2_430 absp_2_430 -1e0
 t_2_430 absm_2_430 -1e0
 th_2_431 dth_2_430 1e0
 th_2_431 dth_2_431 -1e0
 th_2_431 absp_2_431 1e0
 th_2_431 absm_2_431 -1e0
 da_2_431 dda_2_430 1e0
 da_2_431 dth_2_431 1.382309853962949e-6
 da_2_431 dda_2_431 -1e0
 t_2_431 COST 1e0
 t_2_431 absp_2_431 -1e0
 t_2_431 absm_2_431 -1e0
 th_2_432 dth_2_431 1e0
 th_2_432 dth_2_432 -1e0
 th_2_432 absp_2_432 1e0
 th_2_432 absm_2_432 -1e0
 da_2_432 dda_2_431 1e0
 da_2_432 dth_2_432 1.382309853962949e-6
 da_2_432 dda_2_432 -1e0
 t_2_432 COST 1e0
 t_2_432 absp_2_432 -1e0
 t_2_432 absm_2_432 -1e0
 th_2_433 dth_2_432 1e0
 th_2_433 dth_2_433 -1e0
 th_2_433 absp_2_433 1e0
 th_2_433 absm_2_433 -1e0
 da_2_433 dda_2_432 1e0
 da_2_433 dth_2_433 1.382309853962949e-6
 da_2_433 dda_2_433 -1e0
 t_2_433 COST 1e0
 t_2_433 absp_2_433 -1e0
 t_2_433 absm_2_433 -1e0
 th_2_434 dth_2_433 1e0
 th_2_434 dth_2_434 -1e0
 th_2_434 absp_2_434 1e0
 th_2_434 absm_2_434 -1e0
 da_2_434 dda_2_433 1e0
 da_2_434 dth_2_434 1.382309853962949e-6
 da_2_434 dda_2_434 -1e0
 t_2_434 COST 1e0
 t_2_434 absp_2_434 -1e0
 t_2_434 absm_2_434 -1e0
 th_2_435 dth_2_434 1e0
 th_2_435 dth_2_435 -1e0
 th_2_435 absp_2_435 1e0
 th_2_435 absm_2_435 -1e0
 da_2_435 dda_2_434 1e0
 da_2_435 dth_2_435 1.382309853962949e-6
 da_2_435 dda_2_435 -1e0
 t_2_435 COST 1e0
 t_2_435 absp_2_435 -1e0
 t_2_435 absm_2_435 -1e0
 th_2_436 dth_2_435 1e0
 th_2_436 dth_2_436 -1e0
 th_2_436 absp_2_436 1e0
 th_2_436 absm_2_436 -1e0
 da_2_436 dda_2_435 1e0
 da_2_436 dth_2_436 1.382309853962949e-6
 da_2_436 dda_2_436 -1e0
 t_2_436 COST 1e0
 t_2_436 absp_2_436 -1e0
 t_2_436 absm_2_436 -1e0
 th_2_437 dth_2_436 1e0
 th_2_437 dth_2_437 -1e0
 th_2_437 absp_2_437 1e0
 th_2_437 absm_2_437 -1e0
 da_2_437 dda_2_436 1e0
 da_2_437 dth_2_437 1.382309853962949e-6
 da_2_437 dda_2_437 -1e0
 t_2_437 COST 1e0
 t_2_437 absp_2_437 -1e0
 t_2_437 absm_2_437 -1e0
 th_2_438 dth_2_437 1e0
 th_2_438 dth_2_438 -1e0
 th_2_438 absp_2_438 1e0
 th_2_438 absm_2_438 -1e0
 da_2_438 dda_2_437 1e0
 da_2_438 dth_2_438 1.382309853962949e-6
 da_2_438 dda_2_438 -1e0
 t_2_438 COST 1e0
 t_2_438 absp_2_438 -1e0
 t_2_438 absm_2_438 -1e0
 th_2_439 dth_2_438 1e0
 th_2_439 dth_2_439 -1e0
 th_2_439 absp_2_439 1e0
 th_2_439 absm_2_439 -1e0
 da_2_439 dda_2_438 1e0
 da_2_439 dth_2_439 1.382309853962949e-6
 da_2_439 dda_2_439 -1e0
 t_2_439 COST 1e0
 t_2_439 absp_2_439 -1e0
 t_2_439 absm_2_439 -1e0
 th_2_440 dth_2_439 1e0
 th_2_440 dth_2_440 -1e0
 th_2_440 absp_2_440 1e0
 th_2_440 absm_2_440 -1e0
 da_2_440 dda_2_439 1e0
 da_2_440 dth_2_440 1.382309853962949e-6
 da_2_440 dda_2_440 -1e0
 t_2_440 COST 1e0
 t_2_440 absp_2_440 -1e0
 t_2_440 absm_2_440 -1e0
 th_2_441 dth_2_440 1e0
 th_2_441 dth_2_441 -1e0
 th_2_441 absp_2_441 1e0
 th_2_441 absm_2_441 -1e0
 da_2_441 dda_2_440 1e0
 da_2_441 dth_2_441 1.382309853962949e-6
 da_2_441 dda_2_441 -1e0
 t_2_441 COST 1e0
 t_2_441 absp_2_441 -1e0
 t_2_441 absm_2_441 -1e0
 th_2_442 dth_2_441 1e0
 th_2_442 dth_2_442 -1e0
 th_2_442 absp_2_442 1e0
 th_2_442 absm_2_442 -1e0
 da_2_442 dda_2_441 1e0
 da_2_442 dth_2_442 1.382309853962949e-6
 da_2_442 dda_2_442 -1e0
 t_2_442 COST 1e0
 t_2_442 absp_2_442 -1e0
 t_2_442 absm_2_442 -1e0
 th_2_443 dth_2_442 1e0
 th_2_443 dth_2_443 -1e0
 th_2_443 absp_2_443 1e0
 th_2_443 absm_2_443 -1e0
 da_2_443 dda_2_442 1e0
 da_2_443 dth_2_443 1.382309853962949e-6
 da_2_443 dda_2_443 -1e0
 t_2_443 COST 1e0
 t_2_443 absp_2_443 -1e0
 t_2_443 absm_2_443 -1e0
 th_2_444 dth_2_443 1e0
 th_2_444 dth_2_444 -1e0
 th_2_444 absp_2_444 1e0
 th_2_444 absm_2_444 -1e0
 da_2_444 dda_2_443 1e0
 da_2_444 dth_2_444 1.382309853962949e-6
 da_2_444 dda_2_444 -1e0
 t_2_444 COST 1e0
 t_2_444 absp_2_444 -1e0
 t_2_444 absm_2_444 -1e0
 th_2_445 dth_2_444 1e0
 th_2_445 dth_2_445 -1e0
 th_2_445 absp_2_445 1e0
 th_2_445 absm_2_445 -1e0
 da_2_445 dda_2_444 1e0
 da_2_445 dth_2_445 1.382309853962949e-6
 da_2_445 dda_2_445 -1e0
 t_2_445 COST 1e0
 t_2_445 absp_2_445 -1e0
 t_2_445 absm_2_445 -1e0
 th_2_446 dth_2_445 1e0
 th_2_446 dth_2_446 -1e0
 th_2_446 absp_2_446 1e0
 th_2_446 absm_2_446 -1e0
 da_2_446 dda_2_445 1e0
 da_2_446 dth_2_446 1.382309853962949e-6
 da_2_446 dda_2_446 -1e0
 t_2_446 COST 1e0
 t_2_446 absp_2_446 -1e0
 t_2_446 absm_2_446 -1e0
 th_2_447 dth_2_446 1e0
 th_2_447 dth_2_447 -1e0
 th_2_447 absp_2_447 1e0
 th_2_447 absm_2_447 -1e0
 da_2_447 dda_2_446 1e0
 da_2_447 dth_2_447 1.382309853962949e-6
 da_2_447 dda_2_447 -1e0
 t_2_447 COST 1e0
 t_2_447 absp_2_447 -1e0
 t_2_447 absm_2_447 -1e0
 th_2_448 dth_2_447 1e0
 th_2_448 dth_2_448 -1e0
 th_2_448 absp_2_448 1e0
 th_2_448 absm_2_448 -1e0
 da_2_448 dda_2_447 1e0
 da_2_448 dth_2_448 1.382309853962949e-6
 da_2_448 dda_2_448 -1e0
 t_2_448 COST 1e0
 t_2_448 absp_2_448 -1e0
 t_2_448 absm_2_448 -1e0
 th_2_449 dth_2_448 1e0
 th_2_449 dth_2_449 -1e0
 th_2_449 absp_2_449 1e0
 th_2_449 absm_2_449 -1e0
 da_2_449 dda_2_448 1e0
 da_2_449 dth_2_449 1.382309853962949e-6
 da_2_449 dda_2_449 -1e0
 t_2_449 COST 1e0
 t_2_449 absp_2_449 -1e0
 t_2_449 absm_2_449 -1e0
 th_2_450 dth_2_449 1e0
 th_2_450 dth_2_450 -1e0
 th_2_450 absp_2_450 1e0
 th_2_450 absm_2_450 -1e0
 da_2_450 dda_2_449 1e0
 da_2_450 dth_2_450 1.382309853962949e-6
 da_2_450 dda_2_450 -1e0
 t_2_450 COST 1e0
 t_2_450 absp_2_450 -1e0
 t_2_450 absm_2_450 -1e0
 th_2_451 dth_2_450 1e0
 th_2_451 dth_2_451 -1e0
 th_2_451 absp_2_451 1e0
 th_2_451 absm_2_451 -1e0
 da_2_451 dda_2_450 1e0
 da_2_451 dth_2_451 1.382309853962949e-6
 da_2_451 dda_2_451 -1e0
 t_2_451 COST 1e0
 t_2_451 absp_2_451 -1e0
 t_2_451 absm_2_451 -1e0
 th_2_452 dth_2_451 1e0
 th_2_452 dth_2_452 -1e0
 th_2_452 absp_2_452 1e0
 th_2_452 absm_2_452 -1e0
 da_2_452 dda_2_451 1e0
 da_2_452 dth_2_452 1.382309853962949e-6
 da_2_452 dda_2_452 -1e0
 t_2_452 COST 1e0
 t_2_452 absp_2_452 -1e0
 t_2_452 absm_2_452 -1e0
 th_2_453 dth_2_452 1e0
 th_2_453 dth_2_453 -1e0
 th_2_453 absp_2_453 1e0
 th_2_453 absm_2_453 -1e0
 da_2_453 dda_2_452 1e0
 da_2_453 dth_2_453 1.382309853962949e-6
 da_2_453 dda_2_453 -1e0
 t_2_453 COST 1e0
 t_2_453 absp_2_453 -1e0
 t_2_453 absm_2_453 -1e0
 th_2_454 dth_2_453 1e0
 th_2_454 dth_2_454 -1e0
 th_2_454 absp_2_454 1e0
 th_2_454 absm_2_454 -1e0
 da_2_454 dda_2_453 1e0
 da_2_454 dth_2_454 1.382309853962949e-6
 da_2_454 dda_2_454 -1e0
 t_2_454 COST 1e0
 t_2_454 absp_2_454 -1e0
 t_2_454 absm_2_454 -1e0
 th_2_455 dth_2_454 1e0
 th_2_455 dth_2_455 -1e0
 th_2_455 absp_2_455 1e0
 th_2_455 absm_2_455 -1e0
 da_2_455 dda_2_454 1e0
 da_2_455 dth_2_455 1.382309853962949e-6
 da_2_455 dda_2_455 -1e0
 t_2_455 COST 1e0
 t_2_455 absp_2_455 -1e0
 t_2_455 absm_2_455 -1e0
 th_2_456 dth_2_455 1e0
 th_2_456 dth_2_456 -1e0
 th_2_456 absp_2_456 1e0
 th_2_456 absm_2_456 -1e0
 da_2_456 dda_2_455 1e0
 da_2_456 dth_2_456 1.382309853962949e-6
 da_2_456 dda_2_456 -1e0
 t_2_456 COST 1e0
 t_2_456 absp_2_456 -1e0
 t_2_456 absm_2_456 -1e0
 th_2_457 dth_2_456 1e0
 th_2_457 dth_2_457 -1e0
 th_2_457 absp_2_457 1e0
 th_2_457 absm_2_457 -1e0
 da_2_457 dda_2_456 1e0
 da_2_457 dth_2_457 1.382309853962949e-6
 da_2_457 dda_2_457 -1e0
 t_2_457 COST 1e0
 t_2_457 absp_2_457 -1e0
 t_2_457 absm_2_457 -1e0
 th_2_458 dth_2_457 1e0
 th_2_458 dth_2_458 -1e0
 th_2_458 absp_2_458 1e0
 th_2_458 absm_2_458 -1e0
 da_2_458 dda_2_457 1e0
 da_2_458 dth_2_458 1.382309853962949e-6
 da_2_458 dda_2_458 -1e0
 t_2_458 COST 1e0
 t_2_458 absp_2_458 -1e0
 t_2_458 absm_2_458 -1e0
 th_2_459 dth_2_458 1e0
 th_2_459 dth_2_459 -1e0
 th_2_459 absp_2_459 1e0
 th_2_459 absm_2_459 -1e0
 da_2_459 dda_2_458 1e0
 da_2_459 dth_2_459 1.382309853962949e-6
 da_2_459 dda_2_459 -1e0
 t_2_459 COST 1e0
 t_2_459 absp_2_459 -1e0
 t_2_459 absm_2_459 -1e0
 th_2_460 dth_2_459 1e0
 th_2_460 dth_2_460 -1e0
 th_2_460 absp_2_460 1e0
 th_2_460 absm_2_460 -1e0
 da_2_460 dda_2_459 1e0
 da_2_460 dth_2_460 1.382309853962949e-6
 da_2_460 dda_2_460 -1e0
 t_2_460 COST 1e0
 t_2_460 absp_2_460 -1e0
 t_2_460 absm_2_460 -1e0
 th_2_461 dth_2_460 1e0
 th_2_461 dth_2_461 -1e0
 th_2_461 absp_2_461 1e0
 th_2_461 absm_2_461 -1e0
 da_2_461 dda_2_460 1e0
 da_2_461 dth_2_461 1.382309853962949e-6
 da_2_461 dda_2_461 -1e0
 t_2_461 COST 1e0
 t_2_461 absp_2_461 -1e0
 t_2_461 absm_2_461 -1e0
 th_2_462 dth_2_461 1e0
 th_2_462 dth_2_462 -1e0
 th_2_462 absp_2_462 1e0
 th_2_462 absm_2_462 -1e0
 da_2_462 dda_2_461 1e0
 da_2_462 dth_2_462 1.382309853962949e-6
 da_2_462 dda_2_462 -1e0
 t_2_462 COST 1e0
 t_2_462 absp_2_462 -1e0
 t_2_462 absm_2_462 -1e0
 th_2_463 dth_2_462 1e0
 th_2_463 dth_2_463 -1e0
 th_2_463 absp_2_463 1e0
 th_2_463 absm_2_463 -1e0
 da_2_463 dda_2_462 1e0
 da_2_463 dth_2_463 1.382309853962949e-6
 da_2_463 dda_2_463 -1e0
 t_2_463 COST 1e0
 t_2_463 absp_2_463 -1e0
 t_2_463 absm_2_463 -1e0
 th_2_464 dth_2_463 1e0
 th_2_464 dth_2_464 -1e0
 th_2_464 absp_2_464 1e0
 th_2_464 absm_2_464 -1e0
 da_2_464 dda_2_463 1e0
 da_2_464 dth_2_464 1.382309853962949e-6
 da_2_464 dda_2_464 -1e0
 t_2_464 COST 1e0
 t_2_464 absp_2_464 -1e0
 t_2_464 absm_2_464 -1e0
 th_2_465 dth_2_464 1e0
 th_2_465 dth_2_465 -1e0
 th_2_465 absp_2_465 1e0
 th_2_465 absm_2_465 -1e0
 da_2_465 dda_2_464 1e0
 da_2_465 dth_2_465 1.382309853962949e-6
 da_2_465 dda_2_465 -1e0
 t_2_465 COST 1e0
 t_2_465 absp_2_465 -1e0
 t_2_465 absm_2_465 -1e0
 th_2_466 dth_2_465 1e0
 th_2_466 dth_2_466 -1e0
 th_2_466 absp_2_466 1e0
 th_2_466 absm_2_466 -1e0
 da_2_466 dda_2_465 1e0
 da_2_466 dth_2_466 1.382309853962949e-6
 da_2_466 dda_2_466 -1e0
 t_2_466 COST 1e0
 t_2_466 absp_2_466 -1e0
 t_2_466 absm_2_466 -1e0
 th_2_467 dth_2_466 1e0
 th_2_467 dth_2_467 -1e0
 th_2_467 absp_2_467 1e0
 th_2_467 absm_2_467 -1e0
 da_2_467 dda_2_466 1e0
 da_2_467 dth_2_467 1.382309853962949e-6
 da_2_467 dda_2_467 -1e0
 t_2_467 COST 1e0
 t_2_467 absp_2_467 -1e0
 t_2_467 absm_2_467 -1e0
 th_2_468 dth_2_467 1e0
 th_2_468 dth_2_468 -1e0
 th_2_468 absp_2_468 1e0
 th_2_468 absm_2_468 -1e0
 da_2_468 dda_2_467 1e0
 da_2_468 dth_2_468 1.382309853962949e-6
 da_2_468 dda_2_468 -1e0
 t_2_468 COST 1e0
 t_2_468 absp_2_468 -1e0
 t_2_468 absm_2_468 -1e0
 th_2_469 dth_2_468 1e0
 th_2_469 dth_2_469 -1e0
 th_2_469 absp_2_469 1e0
 th_2_469 absm_2_469 -1e0
 da_2_469 dda_2_468 1e0
 da_2_469 dth_2_469 1.382309853962949e-6
 da_2_469 dda_2_469 -1e0
 t_2_469 COST 1e0
 t_2_469 absp_2_469 -1e0
 t_2_469 absm_2_469 -1e0
 th_2_470 dth_2_469 1e0
 th_2_470 dth_2_470 -1e0
 th_2_470 absp_2_470 1e0
 th_2_470 absm_2_470 -1e0
 da_2_470 dda_2_469 1e0
 da_2_470 dth_2_470 1.382309853962949e-6
 da_2_470 dda_2_470 -1e0
 t_2_470 COST 1e0
 t_2_470 absp_2_470 -1e0
 t_2_470 absm_2_470 -1e0
 th_2_471 dth_2_470 1e0
 th_2_471 dth_2_471 -1e0
 th_2_471 absp_2_471 1e0
 th_2_471 absm_2_471 -1e0
 da_2_471 dda_2_470 1e0
 da_2_471 dth_2_471 1.382309853962949e-6
 da_2_471 dda_2_471 -1e0
 t_2_471 COST 1e0
 t_2_471 absp_2_471 -1e0
 t_2_471 absm_2_471 -1e0
 th_2_472 dth_2_471 1e0
 th_2_472 dth_2_472 -1e0
 th_2_472 absp_2_472 1e0
 th_2_472 absm_2_472 -1e0
 da_2_472 dda_2_471 1e0
 da_2_472 dth_2_472 1.382309853962949e-6
 da_2_472 dda_2_472 -1e0
 t_2_472 COST 1e0
 t_2_472 absp_2_472 -1e0
 t_2_472 absm_2_472 -1e0
 th_2_473 dth_2_472 1e0
 th_2_473 dth_2_473 -1e0
 th_2_473 absp_2_473 1e0
 th_2_473 absm_2_473 -1e0
 da_2_473 dda_2_472 1e0
 da_2_473 dth_2_473 1.382309853962949e-6
 da_2_473 dda_2_473 -1e0
 t_2_473 COST 1e0
 t_2_473 absp_2_473 -1e0
 t_2_473 absm_2_473 -1e0
 th_2_474 dth_2_473 1e0
 th_2_474 dth_2_474 -1e0
 th_2_474 absp_2_474 1e0
 th_2_474 absm_2_474 -1e0
 da_2_474 dda_2_473 1e0
 da_2_474 dth_2_474 1.382309853962949e-6
 da_2_474 dda_2_474 -1e0
 t_2_474 COST 1e0
 t_2_474 absp_2_474 -1e0
 t_2_474 absm_2_474 -1e0
 th_2_475 dth_2_474 1e0
 th_2_475 dth_2_475 -1e0
 th_2_475 absp_2_475 1e0
 th_2_475 absm_2_475 -1e0
 da_2_475 dda_2_474 1e0
 da_2_475 dth_2_475 1.382309853962949e-6
 da_2_475 dda_2_475 -1e0
 t_2_475 COST 1e0
 t_2_475 absp_2_475 -1e0
 t_2_475 absm_2_475 -1e0
 th_2_476 dth_2_475 1e0
 th_2_476 dth_2_476 -1e0
 th_2_476 absp_2_476 1e0
 th_2_476 absm_2_476 -1e0
 da_2_476 dda_2_475 1e0
 da_2_476 dth_2_476 1.382309853962949e-6
 da_2_476 dda_2_476 -1e0
 t_2_476 COST 1e0
 t_2_476 absp_2_476 -1e0
 t_2_476 absm_2_476 -1e0
 th_2_477 dth_2_476 1e0
 th_2_477 dth_2_477 -1e0
 th_2_477 absp_2_477 1e0
 th_2_477 absm_2_477 -1e0
 da_2_477 dda_2_476 1e0
 da_2_477 dth_2_477 1.382309853962949e-6
 da_2_477 dda_2_477 -1e0
 t_2_477 COST 1e0
 t_2_477 absp_2_477 -1e0
 t_2_477 absm_2_477 -1e0
 th_2_478 dth_2_477 1e0
 th_2_478 dth_2_478 -1e0
 th_2_478 absp_2_478 1e0
 th_2_478 absm_2_478 -1e0
 da_2_478 dda_2_477 1e0
 da_2_478 dth_2_478 1.382309853962949e-6
 da_2_478 dda_2_478 -1e0
 t_2_478 COST 1e0
 t_2_478 absp_2_478 -1e0
 t_2_478 absm_2_478 -1e0
 th_2_479 dth_2_478 1e0
 th_2_479 dth_2_479 -1e0
 th_2_479 absp_2_479 1e0
 th_2_479 absm_2_479 -1e0
 da_2_479 dda_2_478 1e0
 da_2_479 dth_2_479 1.382309853962949e-6
 da_2_479 dda_2_479 -1e0
 t_2_479 COST 1e0
 t_2_479 absp_2_479 -1e0
 t_2_479 absm_2_479 -1e0
 th_2_480 dth_2_479 1e0
 th_2_480 dth_2_480 -1e0
 th_2_480 absp_2_480 1e0
 th_2_480 absm_2_480 -1e0
 da_2_480 dda_2_479 1e0
 da_2_480 dth_2_480 1.382309853962949e-6
 da_2_480 dda_2_480 -1e0
 t_2_480 COST 1e0
 t_2_480 absp_2_480 -1e0
 t_2_480 absm_2_480 -1e0
 th_2_481 dth_2_480 1e0
 th_2_481 dth_2_481 -1e0
 th_2_481 absp_2_481 1e0
 th_2_481 absm_2_481 -1e0
 da_2_481 dda_2_480 1e0
 da_2_481 dth_2_481 1.382309853962949e-6
 da_2_481 dda_2_481 -1e0
 t_2_481 COST 1e0
 t_2_481 absp_2_481 -1e0
 t_2_481 absm_2_481 -1e0
 th_2_482 dth_2_481 1e0
 th_2_482 dth_2_482 -1e0
 th_2_482 absp_2_482 1e0
 th_2_482 absm_2_482 -1e0
 da_2_482 dda_2_481 1e0
 da_2_482 dth_2_482 1.382309853962949e-6
 da_2_482 dda_2_482 -1e0
 t_2_482 COST 1e0
 t_2_482 absp_2_482 -1e0
 t_2_482 absm_2_482 -1e0
 th_2_483 dth_2_482 1e0
 th_2_483 dth_2_483 -1e0
 th_2_483 absp_2_483 1e0
 th_2_483 absm_2_483 -1e0
 da_2_483 dda_2_482 1e0
 da_2_483 dth_2_483 1.382309853962949e-6
 da_2_483 dda_2_483 -1e0
 t_2_483 COST 1e0
 t_2_483 absp_2_483 -1e0
 t_2_483 absm_2_483 -1e0
 th_2_484 dth_2_483 1e0
 th_2_484 dth_2_484 -1e0
 th_2_484 absp_2_484 1e0
 th_2_484 absm_2_484 -1e0
 da_2_484 dda_2_483 1e0
 da_2_484 dth_2_484 1.382309853962949e-6
 da_2_484 dda_2_484 -1e0
 t_2_484 COST 1e0
 t_2_484 absp_2_484 -1e0
 t_2_484 absm_2_484 -1e0
 th_2_485 dth_2_484 1e0
 th_2_485 dth_2_485 -1e0
 th_2_485 absp_2_485 1e0
 th_2_485 absm_2_485 -1e0
 da_2_485 dda_2_484 1e0
 da_2_485 dth_2_485 1.382309853962949e-6
 da_2_485 dda_2_485 -1e0
 t_2_485 COST 1e0
 t_2_485 absp_2_485 -1e0
 t_2_485 absm_2_485 -1e0
 th_2_486 dth_2_485 1e0
 th_2_486 dth_2_486 -1e0
 th_2_486 absp_2_486 1e0
 th_2_486 absm_2_486 -1e0
 da_2_486 dda_2_485 1e0
 da_2_486 dth_2_486 1.382309853962949e-6
 da_2_486 dda_2_486 -1e0
 t_2_486 COST 1e0
 t_2_486 absp_2_486 -1e0
 t_2_486 absm_2_486 -1e0
 th_2_487 dth_2_486 1e0
 th_2_487 dth_2_487 -1e0
 th_2_487 absp_2_487 1e0
 th_2_487 absm_2_487 -1e0
 da_2_487 dda_2_486 1e0
 da_2_487 dth_2_487 1.382309853962949e-6
 da_2_487 dda_2_487 -1e0
 t_2_487 COST 1e0
 t_2_487 absp_2_487 -1e0
 t_2_487 absm_2_487 -1e0
 th_2_488 dth_2_487 1e0
 th_2_488 dth_2_488 -1e0
 th_2_488 absp_2_488 1e0
 th_2_488 absm_2_488 -1e0
 da_2_488 dda_2_487 1e0
 da_2_488 dth_2_488 1.382309853962949e-6
 da_2_488 dda_2_488 -1e0
 t_2_488 COST 1e0
 t_2_488 absp_2_488 -1e0
 t_2_488 absm_2_488 -1e0
 th_2_489 dth_2_488 1e0
 th_2_489 dth_2_489 -1e0
 th_2_489 absp_2_489 1e0
 th_2_489 absm_2_489 -1e0
 da_2_489 dda_2_488 1e0
 da_2_489 dth_2_489 1.382309853962949e-6
 da_2_489 dda_2_489 -1e0
 t_2_489 COST 1e0
 t_2_489 absp_2_489 -1e0
 t_2_489 absm_2_489 -1e0
 th_2_490 dth_2_489 1e0
 th_2_490 dth_2_490 -1e0
 th_2_490 absp_2_490 1e0
 th_2_490 absm_2_490 -1e0
 da_2_490 dda_2_489 1e0
 da_2_490 dth_2_490 1.382309853962949e-6
 da_2_490 dda_2_490 -1e0
 t_2_490 COST 1e0
 t_2_490 absp_2_490 -1e0
 t_2_490 absm_2_490 -1e0
 th_2_491 dth_2_490 1e0
 th_2_491 dth_2_491 -1e0
 th_2_491 absp_2_491 1e0
 th_2_491 absm_2_491 -1e0
 da_2_491 dda_2_490 1e0
 da_2_491 dth_2_491 1.382309853962949e-6
 da_2_491 dda_2_491 -1e0
 t_2_491 COST 1e0
 t_2_491 absp_2_491 -1e0
 t_2_491 absm_2_491 -1e0
 th_2_492 dth_2_491 1e0
 th_2_492 dth_2_492 -1e0
 th_2_492 absp_2_492 1e0
 th_2_492 absm_2_492 -1e0
 da_2_492 dda_2_491 1e0
 da_2_492 dth_2_492 1.382309853962949e-6
 da_2_492 dda_2_492 -1e0
 t_2_492 COST 1e0
 t_2_492 absp_2_492 -1e0
 t_2_492 absm_2_492 -1e0
 th_2_493 dth_2_492 1e0
 th_2_493 dth_2_493 -1e0
 th_2_493 absp_2_493 1e0
 th_2_493 absm_2_493 -1e0
 da_2_493 dda_2_492 1e0
 da_2_493 dth_2_493 1.382309853962949e-6
 da_2_493 dda_2_493 -1e0
 t_2_493 COST 1e0
 t_2_493 absp_2_493 -1e0
 t_2_493 absm_2_493 -1e0
 th_2_494 dth_2_493 1e0
 th_2_494 dth_2_494 -1e0
 th_2_494 absp_2_494 1e0
 th_2_494 absm_2_494 -1e0
 da_2_494 dda_2_493 1e0
 da_2_494 dth_2_494 1.382309853962949e-6
 da_2_494 dda_2_494 -1e0
 t_2_494 COST 1e0
 t_2_494 absp_2_494 -1e0
 t_2_494 absm_2_494 -1e0
 th_2_495 dth_2_494 1e0
 th_2_495 dth_2_495 -1e0
 th_2_495 absp_2_495 1e0
 th_2_495 absm_2_495 -1e0
 da_2_495 dda_2_494 1e0
 da_2_495 dth_2_495 1.382309853962949e-6
 da_2_495 dda_2_495 -1e0
 t_2_495 COST 1e0
 t_2_495 absp_2_495 -1e0
 t_2_495 absm_2_495 -1e0
 th_2_496 dth_2_495 1e0
 th_2_496 dth_2_496 -1e0
 th_2_496 absp_2_496 1e0
 th_2_496 absm_2_496 -1e0
 da_2_496 dda_2_495 1e0
 da_2_496 dth_2_496 1.382309853962949e-6
 da_2_496 dda_2_496 -1e0
 t_2_496 COST 1e0
 t_2_496 absp_2_496 -1e0
 t_2_496 absm_2_496 -1e0
 th_2_497 dth_2_496 1e0
 th_2_497 dth_2_497 -1e0
 th_2_497 absp_2_497 1e0
 th_2_497 absm_2_497 -1e0
 da_2_497 dda_2_496 1e0
 da_2_497 dth_2_497 1.382309853962949e-6
 da_2_497 dda_2_497 -1e0
 t_2_497 COST 1e0
 t_2_497 absp_2_497 -1e0
 t_2_497 absm_2_497 -1e0
 th_2_498 dth_2_497 1e0
 th_2_498 dth_2_498 -1e0
 th_2_498 absp_2_498 1e0
 th_2_498 absm_2_498 -1e0
 da_2_498 dda_2_497 1e0
 da_2_498 dth_2_498 1.382309853962949e-6
 da_2_498 dda_2_498 -1e0
 t_2_498 COST 1e0
 t_2_498 absp_2_498 -1e0
 t_2_498 absm_2_498 -1e0
 th_2_499 dth_2_498 1e0
 th_2_499 dth_2_499 -1e0
 th_2_499 absp_2_499 1e0
 th_2_499 absm_2_499 -1e0
 da_2_499 dda_2_498 1e0
 da_2_499 dth_2_499 1.382309853962949e-6
 da_2_499 dda_2_499 -1e0
 t_2_499 COST 1e0
 t_2_499 absp_2_499 -1e0
 t_2_499 absm_2_499 -1e0
 th_2_500 dth_2_499 1e0
 th_2_500 dth_2_500 -1e0
 th_2_500 absp_2_500 1e0
 th_2_500 absm_2_500 -1e0
 da_2_500 dda_2_499 1e0
 da_2_500 dth_2_500 1.382309853962949e-6
 da_2_500 dda_2_500 -1e0
 t_2_500 COST 1e0
 t_2_500 absp_2_500 -1e0
 t_2_500 absm_2_500 -1e0
 th_2_501 dth_2_500 1e0
 th_2_501 dth_2_501 -1e0
 th_2_501 absp_2_501 1e0
 th_2_501 absm_2_501 -1e0
 da_2_501 dda_2_500 1e0
 da_2_501 dth_2_501 1.382309853962949e-6
 da_2_501 dda_2_501 -1e0
 t_2_501 COST 1e0
 t_2_501 absp_2_501 -1e0
 t_2_501 absm_2_501 -1e0
 th_2_502 dth_2_501 1e0
 th_2_502 dth_2_502 -1e0
 th_2_502 absp_2_502 1e0
 th_2_502 absm_2_502 -1e0
 da_2_502 dda_2_501 1e0
 da_2_502 dth_2_502 1.382309853962949e-6
 da_2_502 dda_2_502 -1e0
 t_2_502 COST 1e0
 t_2_502 absp_2_502 -1e0
 t_2_502 absm_2_502 -1e0
 th_2_503 dth_2_502 1e0
 th_2_503 dth_2_503 -1e0
 th_2_503 absp_2_503 1e0
 th_2_503 absm_2_503 -1e0
 da_2_503 dda_2_502 1e0
 da_2_503 dth_2_503 1.382309853962949e-6
 da_2_503 dda_2_503 -1e0
 t_2_503 COST 1e0
 t_2_503 absp_2_503 -1e0
 t_2_503 absm_2_503 -1e0
 th_2_504 dth_2_503 1e0
 th_2_504 dth_2_504 -1e0
 th_2_504 absp_2_504 1e0
 th_2_504 absm_2_504 -1e0
 da_2_504 dda_2_503 1e0
 da_2_504 dth_2_504 1.382309853962949e-6
 da_2_504 dda_2_504 -1e0
 t_2_504 COST 1e0
 t_2_504 absp_2_504 -1e0
 t_2_504 absm_2_504 -1e0
 th_2_505 dth_2_504 1e0
 th_2_505 dth_2_505 -1e0
 th_2_505 absp_2_505 1e0
 th_2_505 absm_2_505 -1e0
 da_2_505 dda_2_504 1e0
 da_2_505 dth_2_505 1.382309853962949e-6
 da_2_505 dda_2_505 -1e0
 t_2_505 COST 1e0
 t_2_505 absp_2_505 -1e0
 t_2_505 absm_2_505 -1e0
 th_2_506 dth_2_505 1e0
 th_2_506 dth_2_506 -1e0
 th_2_506 absp_2_506 1e0
 th_2_506 absm_2_506 -1e0
 da_2_506 dda_2_505 1e0
 da_2_506 dth_2_506 1.382309853962949e-6
 da_2_506 dda_2_506 -1e0
 t_2_506 COST 1e0
 t_2_506 absp_2_506 -1e0
 t_2_506 absm_2_506 -1e0
 th_2_507 dth_2_506 1e0
 th_2_507 dth_2_507 -1e0
 th_2_507 absp_2_507 1e0
 th_2_507 absm_2_507 -1e0
 da_2_507 dda_2_506 1e0
 da_2_507 dth_2_507 1.382309853962949e-6
 da_2_507 dda_2_507 -1e0
 t_2_507 COST 1e0
 t_2_507 absp_2_507 -1e0
 t_2_507 absm_2_507 -1e0
 th_2_508 dth_2_507 1e0
 th_2_508 dth_2_508 -1e0
 th_2_508 absp_2_508 1e0
 th_2_508 absm_2_508 -1e0
 da_2_508 dda_2_507 1e0
 da_2_508 dth_2_508 1.382309853962949e-6
 da_2_508 dda_2_508 -1e0
 t_2_508 COST 1e0
 t_2_508 absp_2_508 -1e0
 t_2_508 absm_2_508 -1e0
 th_2_509 dth_2_508 1e0
 th_2_509 dth_2_509 -1e0
 th_2_509 absp_2_509 1e0
 th_2_509 absm_2_509 -1e0
 da_2_509 dda_2_508 1e0
 da_2_509 dth_2_509 1.382309853962949e-6
 da_2_509 dda_2_509 -1e0
 t_2_509 COST 1e0
 t_2_509 absp_2_509 -1e0
 t_2_509 absm_2_509 -1e0
 th_2_510 dth_2_509 1e0
 th_2_510 dth_2_510 -1e0
 th_2_510 absp_2_510 1e0
 th_2_510 absm_2_510 -1e0
 da_2_510 dda_2_509 1e0
 da_2_510 dth_2_510 1.382309853962949e-6
 da_2_510 dda_2_510 -1e0
 t_2_510 COST 1e0
 t_2_510 absp_2_510 -1e0
 t_2_510 absm_2_510 -1e0
 th_2_511 dth_2_510 1e0
 th_2_511 dth_2_511 -1e0
 th_2_511 absp_2_511 1e0
 th_2_511 absm_2_511 -1e0
 da_2_511 dda_2_510 1e0
 da_2_511 dth_2_511 1.382309853962949e-6
 da_2_511 dda_2_511 -1e0
 t_2_511 COST 1e0
 t_2_511 absp_2_511 -1e0
 t_2_511 absm_2_511 -1e0
 th_2_512 dth_2_511 1e0
 th_2_512 dth_2_512 -1e0
 th_2_512 absp_2_512 1e0
 th_2_512 absm_2_512 -1e0
 da_2_512 dda_2_511 1e0
 da_2_512 dth_2_512 1.382309853962949e-6
 da_2_512 dda_2_512 -1e0
 t_2_512 COST 1e0
 t_2_512 absp_2_512 -1e0
 t_2_512 absm_2_512 -1e0
 th_2_513 dth_2_512 1e0
 th_2_513 dth_2_513 -1e0
 th_2_513 absp_2_513 1e0
 th_2_513 absm_2_513 -1e0
 da_2_513 dda_2_512 1e0
 da_2_513 dth_2_513 1.382309853962949e-6
 da_2_513 dda_2_513 -1e0
 t_2_513 COST 1e0
 t_2_513 absp_2_513 -1e0
 t_2_513 absm_2_513 -1e0
 th_2_514 dth_2_513 1e0
 th_2_514 dth_2_514 -1e0
 th_2_514 absp_2_514 1e0
 th_2_514 absm_2_514 -1e0
 da_2_514 dda_2_513 1e0
 da_2_514 dth_2_514 1.382309853962949e-6
 da_2_514 dda_2_514 -1e0
 t_2_514 COST 1e0
 t_2_514 absp_2_514 -1e0
 t_2_514 absm_2_514 -1e0
 th_2_515 dth_2_514 1e0
 th_2_515 dth_2_515 -1e0
 th_2_515 absp_2_515 1e0
 th_2_515 absm_2_515 -1e0
 da_2_515 dda_2_514 1e0
 da_2_515 dth_2_515 1.382309853962949e-6
 da_2_515 dda_2_515 -1e0
 t_2_515 COST 1e0
 t_2_515 absp_2_515 -1e0
 t_2_515 absm_2_515 -1e0
 th_2_516 dth_2_515 1e0
 th_2_516 dth_2_516 -1e0
 th_2_516 absp_2_516 1e0
 th_2_516 absm_2_516 -1e0
 da_2_516 dda_2_515 1e0
 da_2_516 dth_2_516 1.382309853962949e-6
 da_2_516 dda_2_516 -1e0
 t_2_516 COST 1e0
 t_2_516 absp_2_516 -1e0
 t_2_516 absm_2_516 -1e0
 th_2_517 dth_2_516 1e0
 th_2_517 dth_2_517 -1e0
 th_2_517 absp_2_517 1e0
 th_2_517 absm_2_517 -1e0
 da_2_517 dda_2_516 1e0
 da_2_517 dth_2_517 1.382309853962949e-6
 da_2_517 dda_2_517 -1e0
 t_2_517 COST 1e0
 t_2_517 absp_2_517 -1e0
 t_2_517 absm_2_517 -1e0
 th_2_518 dth_2_517 1e0
 th_2_518 dth_2_518 -1e0
 th_2_518 absp_2_518 1e0
 th_2_518 absm_2_518 -1e0
 da_2_518 dda_2_517 1e0
 da_2_518 dth_2_518 1.382309853962949e-6
 da_2_518 dda_2_518 -1e0
 t_2_518 COST 1e0
 t_2_518 absp_2_518 -1e0
 t_2_518 absm_2_518 -1e0
 th_2_519 dth_2_518 1e0
 th_2_519 dth_2_519 -1e0
 th_2_519 absp_2_519 1e0
 th_2_519 absm_2_519 -1e0
 da_2_519 dda_2_518 1e0
 da_2_519 dth_2_519 1.382309853962949e-6
 da_2_519 dda_2_519 -1e0
 t_2_519 COST 1e0
 t_2_519 absp_2_519 -1e0
 t_2_519 absm_2_519 -1e0
 th_2_520 dth_2_519 1e0
 th_2_520 dth_2_520 -1e0
 th_2_520 absp_2_520 1e0
 th_2_520 absm_2_520 -1e0
 da_2_520 dda_2_519 1e0
 da_2_520 dth_2_520 1.382309853962949e-6
 da_2_520 dda_2_520 -1e0
 t_2_520 COST 1e0
 t_2_520 absp_2_520 -1e0
 t_2_520 absm_2_520 -1e0
 th_2_521 dth_2_520 1e0
 th_2_521 dth_2_521 -1e0
 th_2_521 absp_2_521 1e0
 th_2_521 absm_2_521 -1e0
 da_2_521 dda_2_520 1e0
 da_2_521 dth_2_521 1.382309853962949e-6
 da_2_521 dda_2_521 -1e0
 t_2_521 COST 1e0
 t_2_521 absp_2_521 -1e0
 t_2_521 absm_2_521 -1e0
 th_2_522 dth_2_521 1e0
 th_2_522 dth_2_522 -1e0
 th_2_522 absp_2_522 1e0
 th_2_522 absm_2_522 -1e0
 da_2_522 dda_2_521 1e0
 da_2_522 dth_2_522 1.382309853962949e-6
 da_2_522 dda_2_522 -1e0
 t_2_522 COST 1e0
 t_2_522 absp_2_522 -1e0
 t_2_522 absm_2_522 -1e0
 th_2_523 dth_2_522 1e0
 th_2_523 dth_2_523 -1e0
 th_2_523 absp_2_523 1e0
 th_2_523 absm_2_523 -1e0
 da_2_523 dda_2_522 1e0
 da_2_523 dth_2_523 1.382309853962949e-6
 da_2_523 dda_2_523 -1e0
 t_2_523 COST 1e0
 t_2_523 absp_2_523 -1e0
 t_2_523 absm_2_523 -1e0
 th_2_524 dth_2_523 1e0
 th_2_524 dth_2_524 -1e0
 th_2_524 absp_2_524 1e0
 th_2_524 absm_2_524 -1e0
 da_2_524 dda_2_523 1e0
 da_2_524 dth_2_524 1.382309853962949e-6
 da_2_524 dda_2_524 -1e0
 t_2_524 COST 1e0
 t_2_524 absp_2_524 -1e0
 t_2_524 absm_2_524 -1e0
 th_2_525 dth_2_524 1e0
 th_2_525 dth_2_525 -1e0
 th_2_525 absp_2_525 1e0
 th_2_525 absm_2_525 -1e0
 da_2_525 dda_2_524 1e0
 da_2_525 dth_2_525 1.382309853962949e-6
 da_2_525 dda_2_525 -1e0
 t_2_525 COST 1e0
 t_2_525 absp_2_525 -1e0
 t_2_525 absm_2_525 -1e0
 th_2_526 dth_2_525 1e0
 th_2_526 dth_2_526 -1e0
 th_2_526 absp_2_526 1e0
 th_2_526 absm_2_526 -1e0
 da_2_526 dda_2_525 1e0
 da_2_526 dth_2_526 1.382309853962949e-6
 da_2_526 dda_2_526 -1e0
 t_2_526 COST 1e0
 t_2_526 absp_2_526 -1e0
 t_2_526 absm_2_526 -1e0
 th_2_527 dth_2_526 1e0
 th_2_527 dth_2_527 -1e0
 th_2_527 absp_2_527 1e0
 th_2_527 absm_2_527 -1e0
 da_2_527 dda_2_526 1e0
 da_2_527 dth_2_527 1.382309853962949e-6
 da_2_527 dda_2_527 -1e0
 t_2_527 COST 1e0
 t_2_527 absp_2_527 -1e0
 t_2_527 absm_2_527 -1e0
 th_2_528 dth_2_527 1e0
 th_2_528 dth_2_528 -1e0
 th_2_528 absp_2_528 1e0
 th_2_528 absm_2_528 -1e0
 da_2_528 dda_2_527 1e0
 da_2_528 dth_2_528 1.382309853962949e-6
 da_2_528 dda_2_528 -1e0
 t_2_528 COST 1e0
 t_2_528 absp_2_528 -1e0
 t_2_528 absm_2_528 -1e0
 th_2_529 dth_2_528 1e0
 th_2_529 dth_2_529 -1e0
 th_2_529 absp_2_529 1e0
 th_2_529 absm_2_529 -1e0
 da_2_529 dda_2_528 1e0
 da_2_529 dth_2_529 1.382309853962949e-6
 da_2_529 dda_2_529 -1e0
 t_2_529 COST 1e0
 t_2_529 absp_2_529 -1e0
 t_2_529 absm_2_529 -1e0
 th_2_530 dth_2_529 1e0
 th_2_530 dth_2_530 -1e0
 th_2_530 absp_2_530 1e0
 th_2_530 absm_2_530 -1e0
 da_2_530 dda_2_529 1e0
 da_2_530 dth_2_530 1.382309853962949e-6
 da_2_530 dda_2_530 -1e0
 t_2_530 COST 1e0
 t_2_530 absp_2_530 -1e0
 t_2_530 absm_2_530 -1e0
 th_2_531 dth_2_530 1e0
 th_2_531 dth_2_531 -1e0
 th_2_531 absp_2_531 1e0
 th_2_531 absm_2_531 -1e0
 da_2_531 dda_2_530 1e0
 da_2_531 dth_2_531 1.382309853962949e-6
 da_2_531 dda_2_531 -1e0
 t_2_531 COST 1e0
 t_2_531 absp_2_531 -1e0
 t_2_531 absm_2_531 -1e0
 th_2_532 dth_2_531 1e0
 th_2_532 dth_2_532 -1e0
 th_2_532 absp_2_532 1e0
 th_2_532 absm_2_532 -1e0
 da_2_532 dda_2_531 1e0
 da_2_532 dth_2_532 1.382309853962949e-6
 da_2_532 dda_2_532 -1e0
 t_2_532 COST 1e0
 t_2_532 absp_2_532 -1e0
 t_2_532 absm_2_532 -1e0
 th_2_533 dth_2_532 1e0
 th_2_533 dth_2_533 -1e0
 th_2_533 absp_2_533 1e0
 th_2_533 absm_2_533 -1e0
 da_2_533 dda_2_532 1e0
 da_2_533 dth_2_533 1.382309853962949e-6
 da_2_533 dda_2_533 -1e0
 t_2_533 COST 1e0
 t_2_533 absp_2_533 -1e0
 t_2_533 absm_2_533 -1e0
 th_2_534 dth_2_533 1e0
 th_2_534 dth_2_534 -1e0
 th_2_534 absp_2_534 1e0
 th_2_534 absm_2_534 -1e0
 da_2_534 dda_2_533 1e0
 da_2_534 dth_2_534 1.382309853962949e-6
 da_2_534 dda_2_534 -1e0
 t_2_534 COST 1e0
 t_2_534 absp_2_534 -1e0
 t_2_534 absm_2_534 -1e0
 th_2_535 dth_2_534 1e0
 th_2_535 dth_2_535 -1e0
 th_2_535 absp_2_535 1e0
 th_2_535 absm_2_535 -1e0
 da_2_535 dda_2_534 1e0
 da_2_535 dth_2_535 1.382309853962949e-6
 da_2_535 dda_2_535 -1e0
 t_2_535 COST 1e0
 t_2_535 absp_2_535 -1e0
 t_2_535 absm_2_535 -1e0
 th_2_536 dth_2_535 1e0
 th_2_536 dth_2_536 -1e0
 th_2_536 absp_2_536 1e0
 th_2_536 absm_2_536 -1e0
 da_2_536 dda_2_535 1e0
 da_2_536 dth_2_536 1.382309853962949e-6
 da_2_536 dda_2_536 -1e0
 t_2_536 COST 1e0
 t_2_536 absp_2_536 -1e0
 t_2_536 absm_2_536 -1e0
 th_2_537 dth_2_536 1e0
 th_2_537 dth_2_537 -1e0
 th_2_537 absp_2_537 1e0
 th_2_537 absm_2_537 -1e0
 da_2_537 dda_2_536 1e0
 da_2_537 dth_2_537 1.382309853962949e-6
 da_2_537 dda_2_537 -1e0
 t_2_537 COST 1e0
 t_2_537 absp_2_537 -1e0
 t_2_537 absm_2_537 -1e0
 th_2_538 dth_2_537 1e0
 th_2_538 dth_2_538 -1e0
 th_2_538 absp_2_538 1e0
 th_2_538 absm_2_538 -1e0
 da_2_538 dda_2_537 1e0
 da_2_538 dth_2_538 1.382309853962949e-6
 da_2_538 dda_2_538 -1e0
 t_2_538 COST 1e0
 t_2_538 absp_2_538 -1e0
 t_2_538 absm_2_538 -1e0
 th_2_539 dth_2_538 1e0
 th_2_539 dth_2_539 -1e0
 th_2_539 absp_2_539 1e0
 th_2_539 absm_2_539 -1e0
 da_2_539 dda_2_538 1e0
 da_2_539 dth_2_539 1.382309853962949e-6
 da_2_539 dda_2_539 -1e0
 t_2_539 COST 1e0
 t_2_539 absp_2_539 -1e0
 t_2_539 absm_2_539 -1e0
 th_2_540 dth_2_539 1e0
 th_2_540 dth_2_540 -1e0
 th_2_540 absp_2_540 1e0
 th_2_540 absm_2_540 -1e0
 da_2_540 dda_2_539 1e0
 da_2_540 dth_2_540 1.382309853962949e-6
 da_2_540 dda_2_540 -1e0
 t_2_540 COST 1e0
 t_2_540 absp_2_540 -1e0
 t_2_540 absm_2_540 -1e0
 th_2_541 dth_2_540 1e0
 th_2_541 dth_2_541 -1e0
 th_2_541 absp_2_541 1e0
 th_2_541 absm_2_541 -1e0
 da_2_541 dda_2_540 1e0
 da_2_541 dth_2_541 1.382309853962949e-6
 da_2_541 dda_2_541 -1e0
 t_2_541 COST 1e0
 t_2_541 absp_2_541 -1e0
 t_2_541 absm_2_541 -1e0
 th_2_542 dth_2_541 1e0
 th_2_542 dth_2_542 -1e0
 th_2_542 absp_2_542 1e0
 th_2_542 absm_2_542 -1e0
 da_2_542 dda_2_541 1e0
 da_2_542 dth_2_542 1.382309853962949e-6
 da_2_542 dda_2_542 -1e0
 t_2_542 COST 1e0
 t_2_542 absp_2_542 -1e0
 t_2_542 absm_2_542 -1e0
 th_2_543 dth_2_542 1e0
 th_2_543 dth_2_543 -1e0
 th_2_543 absp_2_543 1e0
 th_2_543 absm_2_543 -1e0
 da_2_543 dda_2_542 1e0
 da_2_543 dth_2_543 1.382309853962949e-6
 da_2_543 dda_2_543 -1e0
 t_2_543 COST 1e0
 t_2_543 absp_2_543 -1e0
 t_2_543 absm_2_543 -1e0
 th_2_544 dth_2_543 1e0
 th_2_544 dth_2_544 -1e0
 th_2_544 absp_2_544 1e0
 th_2_544 absm_2_544 -1e0
 da_2_544 dda_2_543 1e0
 da_2_544 dth_2_544 1.382309853962949e-6
 da_2_544 dda_2_544 -1e0
 t_2_544 COST 1e0
 t_2_544 absp_2_544 -1e0
 t_2_544 absm_2_544 -1e0
 th_2_545 dth_2_544 1e0
 th_2_545 dth_2_545 -1e0
 th_2_545 absp_2_545 1e0
 th_2_545 absm_2_545 -1e0
 da_2_545 dda_2_544 1e0
 da_2_545 dth_2_545 1.382309853962949e-6
 da_2_545 dda_2_545 -1e0
 t_2_545 COST 1e0
 t_2_545 absp_2_545 -1e0
 t_2_545 absm_2_545 -1e0
 th_2_546 dth_2_545 1e0
 th_2_546 dth_2_546 -1e0
 th_2_546 absp_2_546 1e0
 th_2_546 absm_2_546 -1e0
 da_2_546 dda_2_545 1e0
 da_2_546 dth_2_546 1.382309853962949e-6
 da_2_546 dda_2_546 -1e0
 t_2_546 COST 1e0
 t_2_546 absp_2_546 -1e0
 t_2_546 absm_2_546 -1e0
 th_2_547 dth_2_546 1e0
 th_2_547 dth_2_547 -1e0
 th_2_547 absp_2_547 1e0
 th_2_547 absm_2_547 -1e0
 da_2_547 dda_2_546 1e0
 da_2_547 dth_2_547 1.382309853962949e-6
 da_2_547 dda_2_547 -1e0
 t_2_547 COST 1e0
 t_2_547 absp_2_547 -1e0
 t_2_547 absm_2_547 -1e0
 th_2_548 dth_2_547 1e0
 th_2_548 dth_2_548 -1e0
 th_2_548 absp_2_548 1e0
 th_2_548 absm_2_548 -1e0
 da_2_548 dda_2_547 1e0
 da_2_548 dth_2_548 1.382309853962949e-6
 da_2_548 dda_2_548 -1e0
 t_2_548 COST 1e0
 t_2_548 absp_2_548 -1e0
 t_2_548 absm_2_548 -1e0
 th_2_549 dth_2_548 1e0
 th_2_549 dth_2_549 -1e0
 th_2_549 absp_2_549 1e0
 th_2_549 absm_2_549 -1e0
 da_2_549 dda_2_548 1e0
 da_2_549 dth_2_549 1.382309853962949e-6
 da_2_549 dda_2_549 -1e0
 t_2_549 COST 1e0
 t_2_549 absp_2_549 -1e0
 t_2_549 absm_2_549 -1e0
 th_2_550 dth_2_549 1e0
 th_2_550 dth_2_550 -1e0
 th_2_550 absp_2_550 1e0
 th_2_550 absm_2_550 -1e0
 da_2_550 dda_2_549 1e0
 da_2_550 dth_2_550 1.382309853962949e-6
 da_2_550 dda_2_550 -1e0
 t_2_550 COST 1e0
 t_2_550 absp_2_550 -1e0
 t_2_550 absm_2_550 -1e0
 th_2_551 dth_2_550 1e0
 th_2_551 dth_2_551 -1e0
 th_2_551 absp_2_551 1e0
 th_2_551 absm_2_551 -1e0
 da_2_551 dda_2_550 1e0
 da_2_551 dth_2_551 1.382309853962949e-6
 da_2_551 dda_2_551 -1e0
 t_2_551 COST 1e0
 t_2_551 absp_2_551 -1e0
 t_2_551 absm_2_551 -1e0
 th_2_552 dth_2_551 1e0
 th_2_552 dth_2_552 -1e0
 th_2_552 absp_2_552 1e0
 th_2_552 absm_2_552 -1e0
 da_2_552 dda_2_551 1e0
 da_2_552 dth_2_552 1.382309853962949e-6
 da_2_552 dda_2_552 -1e0
 t_2_552 COST 1e0
 t_2_552 absp_2_552 -1e0
 t_2_552 absm_2_552 -1e0
 th_2_553 dth_2_552 1e0
 th_2_553 dth_2_553 -1e0
 th_2_553 absp_2_553 1e0
 th_2_553 absm_2_553 -1e0
 da_2_553 dda_2_552 1e0
 da_2_553 dth_2_553 1.382309853962949e-6
 da_2_553 dda_2_553 -1e0
 t_2_553 COST 1e0
 t_2_553 absp_2_553 -1e0
 t_2_553 absm_2_553 -1e0
 th_2_554 dth_2_553 1e0
 th_2_554 dth_2_554 -1e0
 th_2_554 absp_2_554 1e0
 th_2_554 absm_2_554 -1e0
 da_2_554 dda_2_553 1e0
 da_2_554 dth_2_554 1.382309853962949e-6
 da_2_554 dda_2_554 -1e0
 t_2_554 COST 1e0
 t_2_554 absp_2_554 -1e0
 t_2_554 absm_2_554 -1e0
 th_2_555 dth_2_554 1e0
 th_2_555 dth_2_555 -1e0
 th_2_555 absp_2_555 1e0
 th_2_555 absm_2_555 -1e0
 da_2_555 dda_2_554 1e0
 da_2_555 dth_2_555 1.382309853962949e-6
 da_2_555 dda_2_555 -1e0
 t_2_555 COST 1e0
 t_2_555 absp_2_555 -1e0
 t_2_555 absm_2_555 -1e0
 th_2_556 dth_2_555 1e0
 th_2_556 dth_2_556 -1e0
 th_2_556 absp_2_556 1e0
 th_2_556 absm_2_556 -1e0
 da_2_556 dda_2_555 1e0
 da_2_556 dth_2_556 1.382309853962949e-6
 da_2_556 dda_2_556 -1e0
 t_2_556 COST 1e0
 t_2_556 absp_2_556 -1e0
 t_2_556 absm_2_556 -1e0
 th_2_557 dth_2_556 1e0
 th_2_557 dth_2_557 -1e0
 th_2_557 absp_2_557 1e0
 th_2_557 absm_2_557 -1e0
 da_2_557 dda_2_556 1e0
 da_2_557 dth_2_557 1.382309853962949e-6
 da_2_557 dda_2_557 -1e0
 t_2_557 COST 1e0
 t_2_557 absp_2_557 -1e0
 t_2_557 absm_2_557 -1e0
 th_2_558 dth_2_557 1e0
 th_2_558 dth_2_558 -1e0
 th_2_558 absp_2_558 1e0
 th_2_558 absm_2_558 -1e0
 da_2_558 dda_2_557 1e0
 da_2_558 dth_2_558 1.382309853962949e-6
 da_2_558 dda_2_558 -1e0
 t_2_558 COST 1e0
 t_2_558 absp_2_558 -1e0
 t_2_558 absm_2_558 -1e0
 th_2_559 dth_2_558 1e0
 th_2_559 dth_2_559 -1e0
 th_2_559 absp_2_559 1e0
 th_2_559 absm_2_559 -1e0
 da_2_559 dda_2_558 1e0
 da_2_559 dth_2_559 1.382309853962949e-6
 da_2_559 dda_2_559 -1e0
 t_2_559 COST 1e0
 t_2_559 absp_2_559 -1e0
 t_2_559 absm_2_559 -1e0
 th_2_560 dth_2_559 1e0
 th_2_560 dth_2_560 -1e0
 th_2_560 absp_2_560 1e0
 th_2_560 absm_2_560 -1e0
 da_2_560 dda_2_559 1e0
 da_2_560 dth_2_560 1.382309853962949e-6
 da_2_560 dda_2_560 -1e0
 t_2_560 COST 1e0
 t_2_560 absp_2_560 -1e0
 t_2_560 absm_2_560 -1e0
 th_2_561 dth_2_560 1e0
 th_2_561 dth_2_561 -1e0
 th_2_561 absp_2_561 1e0
 th_2_561 absm_2_561 -1e0
 da_2_561 dda_2_560 1e0
 da_2_561 dth_2_561 1.382309853962949e-6
 da_2_561 dda_2_561 -1e0
 t_2_561 COST 1e0
 t_2_561 absp_2_561 -1e0
 t_2_561 absm_2_561 -1e0
 th_2_562 dth_2_561 1e0
 th_2_562 dth_2_562 -1e0
 th_2_562 absp_2_562 1e0
 th_2_562 absm_2_562 -1e0
 da_2_562 dda_2_561 1e0
 da_2_562 dth_2_562 1.382309853962949e-6
 da_2_562 dda_2_562 -1e0
 t_2_562 COST 1e0
 t_2_562 absp_2_562 -1e0
 t_2_562 absm_2_562 -1e0
 th_2_563 dth_2_562 1e0
 th_2_563 dth_2_563 -1e0
 th_2_563 absp_2_563 1e0
 th_2_563 absm_2_563 -1e0
 da_2_563 dda_2_562 1e0
 da_2_563 dth_2_563 1.382309853962949e-6
 da_2_563 dda_2_563 -1e0
 t_2_563 COST 1e0
 t_2_563 absp_2_563 -1e0
 t_2_563 absm_2_563 -1e0
 th_2_564 dth_2_563 1e0
 th_2_564 dth_2_564 -1e0
 th_2_564 absp_2_564 1e0
 th_2_564 absm_2_564 -1e0
 da_2_564 dda_2_563 1e0
 da_2_564 dth_2_564 1.382309853962949e-6
 da_2_564 dda_2_564 -1e0
 t_2_564 COST 1e0
 t_2_564 absp_2_564 -1e0
 t_2_564 absm_2_564 -1e0
 th_2_565 dth_2_564 1e0
 th_2_565 dth_2_565 -1e0
 th_2_565 absp_2_565 1e0
 th_2_565 absm_2_565 -1e0
 da_2_565 dda_2_564 1e0
 da_2_565 dth_2_565 1.382309853962949e-6
 da_2_565 dda_2_565 -1e0
 t_2_565 COST 1e0
 t_2_565 absp_2_565 -1e0
 t_2_565 absm_2_565 -1e0
 th_2_566 dth_2_565 1e0
 th_2_566 dth_2_566 -1e0
 th_2_566 absp_2_566 1e0
 th_2_566 absm_2_566 -1e0
 da_2_566 dda_2_565 1e0
 da_2_566 dth_2_566 1.382309853962949e-6
 da_2_566 dda_2_566 -1e0
 t_2_566 COST 1e0
 t_2_566 absp_2_566 -1e0
 t_2_566 absm_2_566 -1e0
 th_2_567 dth_2_566 1e0
 th_2_567 dth_2_567 -1e0
 th_2_567 absp_2_567 1e0
 th_2_567 absm_2_567 -1e0
 da_2_567 dda_2_566 1e0
 da_2_567 dth_2_567 1.382309853962949e-6
 da_2_567 dda_2_567 -1e0
 t_2_567 COST 1e0
 t_2_567 absp_2_567 -1e0
 t_2_567 absm_2_567 -1e0
 th_2_568 dth_2_567 1e0
 th_2_568 dth_2_568 -1e0
 th_2_568 absp_2_568 1e0
 th_2_568 absm_2_568 -1e0
 da_2_568 dda_2_567 1e0
 da_2_568 dth_2_568 1.382309853962949e-6
 da_2_568 dda_2_568 -1e0
 t_2_568 COST 1e0
 t_2_568 absp_2_568 -1e0
 t_2_568 absm_2_568 -1e0
 th_2_569 dth_2_568 1e0
 th_2_569 dth_2_569 -1e0
 th_2_569 absp_2_569 1e0
 th_2_569 absm_2_569 -1e0
 da_2_569 dda_2_568 1e0
 da_2_569 dth_2_569 1.382309853962949e-6
 da_2_569 dda_2_569 -1e0
 t_2_569 COST 1e0
 t_2_569 absp_2_569 -1e0
 t_2_569 absm_2_569 -1e0
 th_2_570 dth_2_569 1e0
 th_2_570 dth_2_570 -1e0
 th_2_570 absp_2_570 1e0
 th_2_570 absm_2_570 -1e0
 da_2_570 dda_2_569 1e0
 da_2_570 dth_2_570 1.382309853962949e-6
 da_2_570 dda_2_570 -1e0
 t_2_570 COST 1e0
 t_2_570 absp_2_570 -1e0
 t_2_570 absm_2_570 -1e0
 th_2_571 dth_2_570 1e0
 th_2_571 dth_2_571 -1e0
 th_2_571 absp_2_571 1e0
 th_2_571 absm_2_571 -1e0
 da_2_571 dda_2_570 1e0
 da_2_571 dth_2_571 1.382309853962949e-6
 da_2_571 dda_2_571 -1e0
 t_2_571 COST 1e0
 t_2_571 absp_2_571 -1e0
 t_2_571 absm_2_571 -1e0
 th_2_572 dth_2_571 1e0
 th_2_572 dth_2_572 -1e0
 th_2_572 absp_2_572 1e0
 th_2_572 absm_2_572 -1e0
 da_2_572 dda_2_571 1e0
 da_2_572 dth_2_572 1.382309853962949e-6
 da_2_572 dda_2_572 -1e0
 t_2_572 COST 1e0
 t_2_572 absp_2_572 -1e0
 t_2_572 absm_2_572 -1e0
 th_2_573 dth_2_572 1e0
 th_2_573 dth_2_573 -1e0
 th_2_573 absp_2_573 1e0
 th_2_573 absm_2_573 -1e0
 da_2_573 dda_2_572 1e0
 da_2_573 dth_2_573 1.382309853962949e-6
 da_2_573 dda_2_573 -1e0
 t_2_573 COST 1e0
 t_2_573 absp_2_573 -1e0
 t_2_573 absm_2_573 -1e0
 th_2_574 dth_2_573 1e0
 th_2_574 dth_2_574 -1e0
 th_2_574 absp_2_574 1e0
 th_2_574 absm_2_574 -1e0
 da_2_574 dda_2_573 1e0
 da_2_574 dth_2_574 1.382309853962949e-6
 da_2_574 dda_2_574 -1e0
 t_2_574 COST 1e0
 t_2_574 absp_2_574 -1e0
 t_2_574 absm_2_574 -1e0
 th_2_575 dth_2_574 1e0
 th_2_575 dth_2_575 -1e0
 th_2_575 absp_2_575 1e0
 th_2_575 absm_2_575 -1e0
 da_2_575 dda_2_574 1e0
 da_2_575 dth_2_575 1.382309853962949e-6
 da_2_575 dda_2_575 -1e0
 t_2_575 COST 1e0
 t_2_575 absp_2_575 -1e0
 t_2_575 absm_2_575 -1e0
 th_2_576 dth_2_575 1e0
 th_2_576 dth_2_576 -1e0
 th_2_576 absp_2_576 1e0
 th_2_576 absm_2_576 -1e0
 da_2_576 dda_2_575 1e0
 da_2_576 dth_2_576 1.382309853962949e-6
 da_2_576 dda_2_576 -1e0
 t_2_576 COST 1e0
 t_2_576 absp_2_576 -1e0
 t_2_576 absm_2_576 -1e0
 th_2_577 dth_2_576 1e0
 th_2_577 dth_2_577 -1e0
 th_2_577 absp_2_577 1e0
 th_2_577 absm_2_577 -1e0
 da_2_577 dda_2_576 1e0
 da_2_577 dth_2_577 1.382309853962949e-6
 da_2_577 dda_2_577 -1e0
 t_2_577 COST 1e0
 t_2_577 absp_2_577 -1e0
 t_2_577 absm_2_577 -1e0
 th_2_578 dth_2_577 1e0
 th_2_578 dth_2_578 -1e0
 th_2_578 absp_2_578 1e0
 th_2_578 absm_2_578 -1e0
 da_2_578 dda_2_577 1e0
 da_2_578 dth_2_578 1.382309853962949e-6
 da_2_578 dda_2_578 -1e0
 t_2_578 COST 1e0
 t_2_578 absp_2_578 -1e0
 t_2_578 absm_2_578 -1e0
 th_2_579 dth_2_578 1e0
 th_2_579 dth_2_579 -1e0
 th_2_579 absp_2_579 1e0
 th_2_579 absm_2_579 -1e0
 da_2_579 dda_2_578 1e0
 da_2_579 dth_2_579 1.382309853962949e-6
 da_2_579 dda_2_579 -1e0
 t_2_579 COST 1e0
 t_2_579 absp_2_579 -1e0
 t_2_579 absm_2_579 -1e0
 th_2_580 dth_2_579 1e0
 th_2_580 dth_2_580 -1e0
 th_2_580 absp_2_580 1e0
 th_2_580 absm_2_580 -1e0
 da_2_580 dda_2_579 1e0
 da_2_580 dth_2_580 1.382309853962949e-6
 da_2_580 dda_2_580 -1e0
 t_2_580 COST 1e0
 t_2_580 absp_2_580 -1e0
 t_2_580 absm_2_580 -1e0
 th_2_581 dth_2_580 1e0
 th_2_581 dth_2_581 -1e0
 th_2_581 absp_2_581 1e0
 th_2_581 absm_2_581 -1e0
 da_2_581 dda_2_580 1e0
 da_2_581 dth_2_581 1.382309853962949e-6
 da_2_581 dda_2_581 -1e0
 t_2_581 COST 1e0
 t_2_581 absp_2_581 -1e0
 t_2_581 absm_2_581 -1e0
 th_2_582 dth_2_581 1e0
 th_2_582 dth_2_582 -1e0
 th_2_582 absp_2_582 1e0
 th_2_582 absm_2_582 -1e0
 da_2_582 dda_2_581 1e0
 da_2_582 dth_2_582 1.382309853962949e-6
 da_2_582 dda_2_582 -1e0
 t_2_582 COST 1e0
 t_2_582 absp_2_582 -1e0
 t_2_582 absm_2_582 -1e0
 th_2_583 dth_2_582 1e0
 th_2_583 dth_2_583 -1e0
 th_2_583 absp_2_583 1e0
 th_2_583 absm_2_583 -1e0
 da_2_583 dda_2_582 1e0
 da_2_583 dth_2_583 1.382309853962949e-6
 da_2_583 dda_2_583 -1e0
 t_2_583 COST 1e0
 t_2_583 absp_2_583 -1e0
 t_2_583 absm_2_583 -1e0
 th_2_584 dth_2_583 1e0
 th_2_584 dth_2_584 -1e0
 th_2_584 absp_2_584 1e0
 th_2_584 absm_2_584 -1e0
 da_2_584 dda_2_583 1e0
 da_2_584 dth_2_584 1.382309853962949e-6
 da_2_584 dda_2_584 -1e0
 t_2_584 COST 1e0
 t_2_584 absp_2_584 -1e0
 t_2_584 absm_2_584 -1e0
 th_2_585 dth_2_584 1e0
 th_2_585 dth_2_585 -1e0
 th_2_585 absp_2_585 1e0
 th_2_585 absm_2_585 -1e0
 da_2_585 dda_2_584 1e0
 da_2_585 dth_2_585 1.382309853962949e-6
 da_2_585 dda_2_585 -1e0
 t_2_585 COST 1e0
 t_2_585 absp_2_585 -1e0
 t_2_585 absm_2_585 -1e0
 th_2_586 dth_2_585 1e0
 th_2_586 dth_2_586 -1e0
 th_2_586 absp_2_586 1e0
 th_2_586 absm_2_586 -1e0
 da_2_586 dda_2_585 1e0
 da_2_586 dth_2_586 1.382309853962949e-6
 da_2_586 dda_2_586 -1e0
 t_2_586 COST 1e0
 t_2_586 absp_2_586 -1e0
 t_2_586 absm_2_586 -1e0
 th_2_587 dth_2_586 1e0
 th_2_587 dth_2_587 -1e0
 th_2_587 absp_2_587 1e0
 th_2_587 absm_2_587 -1e0
 da_2_587 dda_2_586 1e0
 da_2_587 dth_2_587 1.382309853962949e-6
 da_2_587 dda_2_587 -1e0
 t_2_587 COST 1e0
 t_2_587 absp_2_587 -1e0
 t_2_587 absm_2_587 -1e0
 th_2_588 dth_2_587 1e0
 th_2_588 dth_2_588 -1e0
 th_2_588 absp_2_588 1e0
 th_2_588 absm_2_588 -1e0
 da_2_588 dda_2_587 1e0
 da_2_588 dth_2_588 1.382309853962949e-6
 da_2_588 dda_2_588 -1e0
 t_2_588 COST 1e0
 t_2_588 absp_2_588 -1e0
 t_2_588 absm_2_588 -1e0
 th_2_589 dth_2_588 1e0
 th_2_589 dth_2_589 -1e0
 th_2_589 absp_2_589 1e0
 th_2_589 absm_2_589 -1e0
 da_2_589 dda_2_588 1e0
 da_2_589 dth_2_589 1.382309853962949e-6
 da_2_589 dda_2_589 -1e0
 t_2_589 COST 1e0
 t_2_589 absp_2_589 -1e0
 t_2_589 absm_2_589 -1e0
 th_2_590 dth_2_589 1e0
 th_2_590 dth_2_590 -1e0
 th_2_590 absp_2_590 1e0
 th_2_590 absm_2_590 -1e0
 da_2_590 dda_2_589 1e0
 da_2_590 dth_2_590 1.382309853962949e-6
 da_2_590 dda_2_590 -1e0
 t_2_590 COST 1e0
 t_2_590 absp_2_590 -1e0
 t_2_590 absm_2_590 -1e0
 th_2_591 dth_2_590 1e0
 th_2_591 dth_2_591 -1e0
 th_2_591 absp_2_591 1e0
 th_2_591 absm_2_591 -1e0
 da_2_591 dda_2_590 1e0
 da_2_591 dth_2_591 1.382309853962949e-6
 da_2_591 dda_2_591 -1e0
 t_2_591 COST 1e0
 t_2_591 absp_2_591 -1e0
 t_2_591 absm_2_591 -1e0
 th_2_592 dth_2_591 1e0
 th_2_592 dth_2_592 -1e0
 th_2_592 absp_2_592 1e0
 th_2_592 absm_2_592 -1e0
 da_2_592 dda_2_591 1e0
 da_2_592 dth_2_592 1.382309853962949e-6
 da_2_592 dda_2_592 -1e0
 t_2_592 COST 1e0
 t_2_592 absp_2_592 -1e0
 t_2_592 absm_2_592 -1e0
 th_2_593 dth_2_592 1e0
 th_2_593 dth_2_593 -1e0
 th_2_593 absp_2_593 1e0
 th_2_593 absm_2_593 -1e0
 da_2_593 dda_2_592 1e0
 da_2_593 dth_2_593 1.382309853962949e-6
 da_2_593 dda_2_593 -1e0
 t_2_593 COST 1e0
 t_2_593 absp_2_593 -1e0
 t_2_593 absm_2_593 -1e0
 th_2_594 dth_2_593 1e0
 th_2_594 dth_2_594 -1e0
 th_2_594 absp_2_594 1e0
 th_2_594 absm_2_594 -1e0
 da_2_594 dda_2_593 1e0
 da_2_594 dth_2_594 1.382309853962949e-6
 da_2_594 dda_2_594 -1e0
 t_2_594 COST 1e0
 t_2_594 absp_2_594 -1e0
 t_2_594 absm_2_594 -1e0
 th_2_595 dth_2_594 1e0
 th_2_595 dth_2_595 -1e0
 th_2_595 absp_2_595 1e0
 th_2_595 absm_2_595 -1e0
 da_2_595 dda_2_594 1e0
 da_2_595 dth_2_595 1.382309853962949e-6
 da_2_595 dda_2_595 -1e0
 t_2_595 COST 1e0
 t_2_595 absp_2_595 -1e0
 t_2_595 absm_2_595 -1e0
 th_2_596 dth_2_595 1e0
 th_2_596 dth_2_596 -1e0
 th_2_596 absp_2_596 1e0
 th_2_596 absm_2_596 -1e0
 da_2_596 dda_2_595 1e0
 da_2_596 dth_2_596 1.382309853962949e-6
 da_2_596 dda_2_596 -1e0
 t_2_596 COST 1e0
 t_2_596 absp_2_596 -1e0
 t_2_596 absm_2_596 -1e0
 th_2_597 dth_2_596 1e0
 th_2_597 dth_2_597 -1e0
 th_2_597 absp_2_597 1e0
 th_2_597 absm_2_597 -1e0
 da_2_597 dda_2_596 1e0
 da_2_597 dth_2_597 1.382309853962949e-6
 da_2_597 dda_2_597 -1e0
 t_2_597 COST 1e0
 t_2_597 absp_2_597 -1e0
 t_2_597 absm_2_597 -1e0
 th_2_598 dth_2_597 1e0
 th_2_598 dth_2_598 -1e0
 th_2_598 absp_2_598 1e0
 th_2_598 absm_2_598 -1e0
 da_2_598 dda_2_597 1e0
 da_2_598 dth_2_598 1.382309853962949e-6
 da_2_598 dda_2_598 -1e0
 t_2_598 COST 1e0
 t_2_598 absp_2_598 -1e0
 t_2_598 absm_2_598 -1e0
 th_2_599 dth_2_598 1e0
 th_2_599 dth_2_599 -1e0
 th_2_599 absp_2_599 1e0
 th_2_599 absm_2_599 -1e0
 da_2_599 dda_2_598 1e0
 da_2_599 dth_2_599 1.382309853962949e-6
 da_2_599 dda_2_599 -1e0
 t_2_599 COST 1e0
 t_2_599 absp_2_599 -1e0
 t_2_599 absm_2_599 -1e0
 th_2_600 dth_2_599 1e0
 th_2_600 dth_2_600 -1e0
 th_2_600 absp_2_600 1e0
 th_2_600 absm_2_600 -1e0
 da_2_600 dda_2_599 1e0
 da_2_600 dth_2_600 1.382309853962949e-6
 da_2_600 dda_2_600 -1e0
 t_2_600 COST 1e0
 t_2_600 absp_2_600 -1e0
 t_2_600 absm_2_600 -1e0
 th_2_601 dth_2_600 1e0
 th_2_601 dth_2_601 -1e0
 th_2_601 absp_2_601 1e0
 th_2_601 absm_2_601 -1e0
 da_2_601 dda_2_600 1e0
 da_2_601 dth_2_601 1.382309853962949e-6
 da_2_601 dda_2_601 -1e0
 t_2_601 COST 1e0
 t_2_601 absp_2_601 -1e0
 t_2_601 absm_2_601 -1e0
 th_2_602 dth_2_601 1e0
 th_2_602 dth_2_602 -1e0
 th_2_602 absp_2_602 1e0
 th_2_602 absm_2_602 -1e0
 da_2_602 dda_2_601 1e0
 da_2_602 dth_2_602 1.382309853962949e-6
 da_2_602 dda_2_602 -1e0
 t_2_602 COST 1e0
 t_2_602 absp_2_602 -1e0
 t_2_602 absm_2_602 -1e0
 th_2_603 dth_2_602 1e0
 th_2_603 dth_2_603 -1e0
 th_2_603 absp_2_603 1e0
 th_2_603 absm_2_603 -1e0
 da_2_603 dda_2_602 1e0
 da_2_603 dth_2_603 1.382309853962949e-6
 da_2_603 dda_2_603 -1e0
 t_2_603 COST 1e0
 t_2_603 absp_2_603 -1e0
 t_2_603 absm_2_603 -1e0
 th_2_604 dth_2_603 1e0
 th_2_604 dth_2_604 -1e0
 th_2_604 absp_2_604 1e0
 th_2_604 absm_2_604 -1e0
 da_2_604 dda_2_603 1e0
 da_2_604 dth_2_604 1.382309853962949e-6
 da_2_604 dda_2_604 -1e0
 t_2_604 COST 1e0
 t_2_604 absp_2_604 -1e0
 t_2_604 absm_2_604 -1e0
 th_2_605 dth_2_604 1e0
 th_2_605 dth_2_605 -1e0
 th_2_605 absp_2_605 1e0
 th_2_605 absm_2_605 -1e0
 da_2_605 dda_2_604 1e0
 da_2_605 dth_2_605 1.382309853962949e-6
 da_2_605 dda_2_605 -1e0
 t_2_605 COST 1e0
 t_2_605 absp_2_605 -1e0
 t_2_605 absm_2_605 -1e0
 th_2_606 dth_2_605 1e0
 th_2_606 dth_2_606 -1e0
 th_2_606 absp_2_606 1e0
 th_2_606 absm_2_606 -1e0
 da_2_606 dda_2_605 1e0
 da_2_606 dth_2_606 1.382309853962949e-6
 da_2_606 dda_2_606 -1e0
 t_2_606 COST 1e0
 t_2_606 absp_2_606 -1e0
 t_2_606 absm_2_606 -1e0
 th_2_607 dth_2_606 1e0
 th_2_607 dth_2_607 -1e0
 th_2_607 absp_2_607 1e0
 th_2_607 absm_2_607 -1e0
 da_2_607 dda_2_606 1e0
 da_2_607 dth_2_607 1.382309853962949e-6
 da_2_607 dda_2_607 -1e0
 t_2_607 COST 1e0
 t_2_607 absp_2_607 -1e0
 t_2_607 absm_2_607 -1e0
 th_2_608 dth_2_607 1e0
 th_2_608 dth_2_608 -1e0
 th_2_608 absp_2_608 1e0
 th_2_608 absm_2_608 -1e0
 da_2_608 dda_2_607 1e0
 da_2_608 dth_2_608 1.382309853962949e-6
 da_2_608 dda_2_608 -1e0
 t_2_608 COST 1e0
 t_2_608 absp_2_608 -1e0
 t_2_608 absm_2_608 -1e0
 th_2_609 dth_2_608 1e0
 th_2_609 dth_2_609 -1e0
 th_2_609 absp_2_609 1e0
 th_2_609 absm_2_609 -1e0
 da_2_609 dda_2_608 1e0
 da_2_609 dth_2_609 1.382309853962949e-6
 da_2_609 dda_2_609 -1e0
 t_2_609 COST 1e0
 t_2_609 absp_2_609 -1e0
 t_2_609 absm_2_609 -1e0
 th_2_610 dth_2_609 1e0
 th_2_610 dth_2_610 -1e0
 th_2_610 absp_2_610 1e0
 th_2_610 absm_2_610 -1e0
 da_2_610 dda_2_609 1e0
 da_2_610 dth_2_610 1.382309853962949e-6
 da_2_610 dda_2_610 -1e0
 t_2_610 COST 1e0
 t_2_610 absp_2_610 -1e0
 t_2_610 absm_2_610 -1e0
 th_2_611 dth_2_610 1e0
 th_2_611 dth_2_611 -1e0
 th_2_611 absp_2_611 1e0
 th_2_611 absm_2_611 -1e0
 da_2_611 dda_2_610 1e0
 da_2_611 dth_2_611 1.382309853962949e-6
 da_2_611 dda_2_611 -1e0
 t_2_611 COST 1e0
 t_2_611 absp_2_611 -1e0
 t_2_611 absm_2_611 -1e0
 th_2_612 dth_2_611 1e0
 th_2_612 dth_2_612 -1e0
 th_2_612 absp_2_612 1e0
 th_2_612 absm_2_612 -1e0
 da_2_612 dda_2_611 1e0
 da_2_612 dth_2_612 1.382309853962949e-6
 da_2_612 dda_2_612 -1e0
 t_2_612 COST 1e0
 t_2_612 absp_2_612 -1e0
 t_2_612 absm_2_612 -1e0
 th_2_613 dth_2_612 1e0
 th_2_613 dth_2_613 -1e0
 th_2_613 absp_2_613 1e0
 th_2_613 absm_2_613 -1e0
 da_2_613 dda_2_612 1e0
 da_2_613 dth_2_613 1.382309853962949e-6
 da_2_613 dda_2_613 -1e0
 t_2_613 COST 1e0
 t_2_613 absp_2_613 -1e0
 t_2_613 absm_2_613 -1e0
 th_2_614 dth_2_613 1e0
 th_2_614 dth_2_614 -1e0
 th_2_614 absp_2_614 1e0
 th_2_614 absm_2_614 -1e0
 da_2_614 dda_2_613 1e0
 da_2_614 dth_2_614 1.382309853962949e-6
 da_2_614 dda_2_614 -1e0
 t_2_614 COST 1e0
 t_2_614 absp_2_614 -1e0
 t_2_614 absm_2_614 -1e0
 th_2_615 dth_2_614 1e0
 th_2_615 dth_2_615 -1e0
 th_2_615 absp_2_615 1e0
 th_2_615 absm_2_615 -1e0
 da_2_615 dda_2_614 1e0
 da_2_615 dth_2_615 1.382309853962949e-6
 da_2_615 dda_2_615 -1e0
 t_2_615 COST 1e0
 t_2_615 absp_2_615 -1e0
 t_2_615 absm_2_615 -1e0
 th_2_616 dth_2_615 1e0
 th_2_616 dth_2_616 -1e0
 th_2_616 absp_2_616 1e0
 th_2_616 absm_2_616 -1e0
 da_2_616 dda_2_615 1e0
 da_2_616 dth_2_616 1.382309853962949e-6
 da_2_616 dda_2_616 -1e0
 t_2_616 COST 1e0
 t_2_616 absp_2_616 -1e0
 t_2_616 absm_2_616 -1e0
 th_2_617 dth_2_616 1e0
 th_2_617 dth_2_617 -1e0
 th_2_617 absp_2_617 1e0
 th_2_617 absm_2_617 -1e0
 da_2_617 dda_2_616 1e0
 da_2_617 dth_2_617 1.382309853962949e-6
 da_2_617 dda_2_617 -1e0
 t_2_617 COST 1e0
 t_2_617 absp_2_617 -1e0
 t_2_617 absm_2_617 -1e0
 th_2_618 dth_2_617 1e0
 th_2_618 dth_2_618 -1e0
 th_2_618 absp_2_618 1e0
 th_2_618 absm_2_618 -1e0
 da_2_618 dda_2_617 1e0
 da_2_618 dth_2_618 1.382309853962949e-6
 da_2_618 dda_2_618 -1e0
 t_2_618 COST 1e0
 t_2_618 absp_2_618 -1e0
 t_2_618 absm_2_618 -1e0
 th_2_619 dth_2_618 1e0
 th_2_619 dth_2_619 -1e0
 th_2_619 absp_2_619 1e0
 th_2_619 absm_2_619 -1e0
 da_2_619 dda_2_618 1e0
 da_2_619 dth_2_619 1.382309853962949e-6
 da_2_619 dda_2_619 -1e0
 t_2_619 COST 1e0
 t_2_619 absp_2_619 -1e0
 t_2_619 absm_2_619 -1e0
 th_2_620 dth_2_619 1e0
 th_2_620 dth_2_620 -1e0
 th_2_620 absp_2_620 1e0
 th_2_620 absm_2_620 -1e0
 da_2_620 dda_2_619 1e0
 da_2_620 dth_2_620 1.382309853962949e-6
 da_2_620 dda_2_620 -1e0
 t_2_620 COST 1e0
 t_2_620 absp_2_620 -1e0
 t_2_620 absm_2_620 -1e0
 th_2_621 dth_2_620 1e0
 th_2_621 dth_2_621 -1e0
 th_2_621 absp_2_621 1e0
 th_2_621 absm_2_621 -1e0
 da_2_621 dda_2_620 1e0
 da_2_621 dth_2_621 1.382309853962949e-6
 da_2_621 dda_2_621 -1e0
 t_2_621 COST 1e0
 t_2_621 absp_2_621 -1e0
 t_2_621 absm_2_621 -1e0
 th_2_622 dth_2_621 1e0
 th_2_622 dth_2_622 -1e0
 th_2_622 absp_2_622 1e0
 th_2_622 absm_2_622 -1e0
 da_2_622 dda_2_621 1e0
 da_2_622 dth_2_622 1.382309853962949e-6
 da_2_622 dda_2_622 -1e0
 t_2_622 COST 1e0
 t_2_622 absp_2_622 -1e0
 t_2_622 absm_2_622 -1e0
 th_2_623 dth_2_622 1e0
 th_2_623 dth_2_623 -1e0
 th_2_623 absp_2_623 1e0
 th_2_623 absm_2_623 -1e0
 da_2_623 dda_2_622 1e0
 da_2_623 dth_2_623 1.382309853962949e-6
 da_2_623 dda_2_623 -1e0
 t_2_623 COST 1e0
 t_2_623 absp_2_623 -1e0
 t_2_623 absm_2_623 -1e0
 th_2_624 dth_2_623 1e0
 th_2_624 dth_2_624 -1e0
 th_2_624 absp_2_624 1e0
 th_2_624 absm_2_624 -1e0
 da_2_624 dda_2_623 1e0
 da_2_624 dth_2_624 1.382309853962949e-6
 da_2_624 dda_2_624 -1e0
 t_2_624 COST 1e0
 t_2_624 absp_2_624 -1e0
 t_2_624 absm_2_624 -1e0
 th_2_625 dth_2_624 1e0
 th_2_625 dth_2_625 -1e0
 th_2_625 absp_2_625 1e0
 th_2_625 absm_2_625 -1e0
 da_2_625 dda_2_624 1e0
 da_2_625 dth_2_625 1.382309853962949e-6
 da_2_625 dda_2_625 -1e0
 t_2_625 COST 1e0
 t_2_625 absp_2_625 -1e0
 t_2_625 absm_2_625 -1e0
 th_2_626 dth_2_625 1e0
 th_2_626 dth_2_626 -1e0
 th_2_626 absp_2_626 1e0
 th_2_626 absm_2_626 -1e0
 da_2_626 dda_2_625 1e0
 da_2_626 dth_2_626 1.382309853962949e-6
 da_2_626 dda_2_626 -1e0
 t_2_626 COST 1e0
 t_2_626 absp_2_626 -1e0
 t_2_626 absm_2_626 -1e0
 th_2_627 dth_2_626 1e0
 th_2_627 dth_2_627 -1e0
 th_2_627 absp_2_627 1e0
 th_2_627 absm_2_627 -1e0
 da_2_627 dda_2_626 1e0
 da_2_627 dth_2_627 1.382309853962949e-6
 da_2_627 dda_2_627 -1e0
 t_2_627 COST 1e0
 t_2_627 absp_2_627 -1e0
 t_2_627 absm_2_627 -1e0
 th_2_628 dth_2_627 1e0
 th_2_628 dth_2_628 -1e0
 th_2_628 absp_2_628 1e0
 th_2_628 absm_2_628 -1e0
 da_2_628 dda_2_627 1e0
 da_2_628 dth_2_628 1.382309853962949e-6
 da_2_628 dda_2_628 -1e0
 t_2_628 COST 1e0
 t_2_628 absp_2_628 -1e0
 t_2_628 absm_2_628 -1e0
 th_2_629 dth_2_628 1e0
 th_2_629 dth_2_629 -1e0
 th_2_629 absp_2_629 1e0
 th_2_629 absm_2_629 -1e0
 da_2_629 dda_2_628 1e0
 da_2_629 dth_2_629 1.382309853962949e-6
 da_2_629 dda_2_629 -1e0
 t_2_629 COST 1e0
 t_2_629 absp_2_629 -1e0
 t_2_629 absm_2_629 -1e0
 th_2_630 dth_2_629 1e0
 th_2_630 dth_2_630 -1e0
 th_2_630 absp_2_630 1e0
 th_2_630 absm_2_630 -1e0
 da_2_630 dda_2_629 1e0
 da_2_630 dth_2_630 1.382309853962949e-6
 da_2_630 dda_2_630 -1e0
 t_2_630 COST 1e0
 t_2_630 absp_2_630 -1e0
 t_2_630 absm_2_630 -1e0
 th_2_631 dth_2_630 1e0
 th_2_631 dth_2_631 -1e0
 th_2_631 absp_2_631 1e0
 th_2_631 absm_2_631 -1e0
 da_2_631 dda_2_630 1e0
 da_2_631 dth_2_631 1.382309853962949e-6
 da_2_631 dda_2_631 -1e0
 t_2_631 COST 1e0
 t_2_631 absp_2_631 -1e0
 t_2_631 absm_2_631 -1e0
 th_2_632 dth_2_631 1e0
 th_2_632 dth_2_632 -1e0
 th_2_632 absp_2_632 1e0
 th_2_632 absm_2_632 -1e0
 da_2_632 dda_2_631 1e0
 da_2_632 dth_2_632 1.382309853962949e-6
 da_2_632 dda_2_632 -1e0
 t_2_632 COST 1e0
 t_2_632 absp_2_632 -1e0
 t_2_632 absm_2_632 -1e0
 th_2_633 dth_2_632 1e0
 th_2_633 dth_2_633 -1e0
 th_2_633 absp_2_633 1e0
 th_2_633 absm_2_633 -1e0
 da_2_633 dda_2_632 1e0
 da_2_633 dth_2_633 1.382309853962949e-6
 da_2_633 dda_2_633 -1e0
 t_2_633 COST 1e0
 t_2_633 absp_2_633 -1e0
 t_2_633 absm_2_633 -1e0
 th_2_634 dth_2_633 1e0
 th_2_634 dth_2_634 -1e0
 th_2_634 absp_2_634 1e0
 th_2_634 absm_2_634 -1e0
 da_2_634 dda_2_633 1e0
 da_2_634 dth_2_634 1.382309853962949e-6
 da_2_634 dda_2_634 -1e0
 t_2_634 COST 1e0
 t_2_634 absp_2_634 -1e0
 t_2_634 absm_2_634 -1e0
 th_2_635 dth_2_634 1e0
 th_2_635 dth_2_635 -1e0
 th_2_635 absp_2_635 1e0
 th_2_635 absm_2_635 -1e0
 da_2_635 dda_2_634 1e0
 da_2_635 dth_2_635 1.382309853962949e-6
 da_2_635 dda_2_635 -1e0
 t_2_635 COST 1e0
 t_2_635 absp_2_635 -1e0
 t_2_635 absm_2_635 -1e0
 th_2_636 dth_2_635 1e0
 th_2_636 dth_2_636 -1e0
 th_2_636 absp_2_636 1e0
 th_2_636 absm_2_636 -1e0
 da_2_636 dda_2_635 1e0
 da_2_636 dth_2_636 1.382309853962949e-6
 da_2_636 dda_2_636 -1e0
 t_2_636 COST 1e0
 t_2_636 absp_2_636 -1e0
 t_2_636 absm_2_636 -1e0
 th_2_637 dth_2_636 1e0
 th_2_637 dth_2_637 -1e0
 th_2_637 absp_2_637 1e0
 th_2_637 absm_2_637 -1e0
 da_2_637 dda_2_636 1e0
 da_2_637 dth_2_637 1.382309853962949e-6
 da_2_637 dda_2_637 -1e0
 t_2_637 COST 1e0
 t_2_637 absp_2_637 -1e0
 t_2_637 absm_2_637 -1e0
 th_2_638 dth_2_637 1e0
 th_2_638 dth_2_638 -1e0
 th_2_638 absp_2_638 1e0
 th_2_638 absm_2_638 -1e0
 da_2_638 dda_2_637 1e0
 da_2_638 dth_2_638 1.382309853962949e-6
 da_2_638 dda_2_638 -1e0
 t_2_638 COST 1e0
 t_2_638 absp_2_638 -1e0
 t_2_638 absm_2_638 -1e0
 th_2_639 dth_2_638 1e0
 th_2_639 dth_2_639 -1e0
 th_2_639 absp_2_639 1e0
 th_2_639 absm_2_639 -1e0
 da_2_639 dda_2_638 1e0
 da_2_639 dth_2_639 1.382309853962949e-6
 da_2_639 dda_2_639 -1e0
 t_2_639 COST 1e0
 t_2_639 absp_2_639 -1e0
 t_2_639 absm_2_639 -1e0
 th_2_640 dth_2_639 1e0
 th_2_640 dth_2_640 -1e0
 th_2_640 absp_2_640 1e0
 th_2_640 absm_2_640 -1e0
 da_2_640 dda_2_639 1e0
 da_2_640 dth_2_640 1.382309853962949e-6
 da_2_640 dda_2_640 -1e0
 t_2_640 COST 1e0
 t_2_640 absp_2_640 -1e0
 t_2_640 absm_2_640 -1e0
 th_2_641 dth_2_640 1e0
 th_2_641 dth_2_641 -1e0
 th_2_641 absp_2_641 1e0
 th_2_641 absm_2_641 -1e0
 da_2_641 dda_2_640 1e0
 da_2_641 dth_2_641 1.382309853962949e-6
 da_2_641 dda_2_641 -1e0
 t_2_641 COST 1e0
 t_2_641 absp_2_641 -1e0
 t_2_641 absm_2_641 -1e0
 th_2_642 dth_2_641 1e0
 th_2_642 dth_2_642 -1e0
 th_2_642 absp_2_642 1e0
 th_2_642 absm_2_642 -1e0
 da_2_642 dda_2_641 1e0
 da_2_642 dth_2_642 1.382309853962949e-6
 da_2_642 dda_2_642 -1e0
 t_2_642 COST 1e0
 t_2_642 absp_2_642 -1e0
 t_2_642 absm_2_642 -1e0
 th_2_643 dth_2_642 1e0
 th_2_643 dth_2_643 -1e0
 th_2_643 absp_2_643 1e0
 th_2_643 absm_2_643 -1e0
 da_2_643 dda_2_642 1e0
 da_2_643 dth_2_643 1.382309853962949e-6
 da_2_643 dda_2_643 -1e0
 t_2_643 COST 1e0
 t_2_643 absp_2_643 -1e0
 t_2_643 absm_2_643 -1e0
 th_2_644 dth_2_643 1e0
 th_2_644 dth_2_644 -1e0
 th_2_644 absp_2_644 1e0
 th_2_644 absm_2_644 -1e0
 da_2_644 dda_2_643 1e0
 da_2_644 dth_2_644 1.382309853962949e-6
 da_2_644 dda_2_644 -1e0
 t_2_644 COST 1e0
 t_2_644 absp_2_644 -1e0
 t_2_644 absm_2_644 -1e0
 th_2_645 dth_2_644 1e0
 th_2_645 dth_2_645 -1e0
 th_2_645 absp_2_645 1e0
 th_2_645 absm_2_645 -1e0
 da_2_645 dda_2_644 1e0
 da_2_645 dth_2_645 1.382309853962949e-6
 da_2_645 dda_2_645 -1e0
 t_2_645 COST 1e0
 t_2_645 absp_2_645 -1e0
 t_2_645 absm_2_645 -1e0
 th_2_646 dth_2_645 1e0
 th_2_646 dth_2_646 -1e0
 th_2_646 absp_2_646 1e0
 th_2_646 absm_2_646 -1e0
 da_2_646 dda_2_645 1e0
 da_2_646 dth_2_646 1.382309853962949e-6
 da_2_646 dda_2_646 -1e0
 t_2_646 COST 1e0
 t_2_646 absp_2_646 -1e0
 t_2_646 absm_2_646 -1e0
 th_2_647 dth_2_646 1e0
 th_2_647 dth_2_647 -1e0
 th_2_647 absp_2_647 1e0
 th_2_647 absm_2_647 -1e0
 da_2_647 dda_2_646 1e0
 da_2_647 dth_2_647 1.382309853962949e-6
 da_2_647 dda_2_647 -1e0
 t_2_647 COST 1e0
 t_2_647 absp_2_647 -1e0
 t_2_647 absm_2_647 -1e0
 th_2_648 dth_2_647 1e0
 th_2_648 dth_2_648 -1e0
 th_2_648 absp_2_648 1e0
 th_2_648 absm_2_648 -1e0
 da_2_648 dda_2_647 1e0
 da_2_648 dth_2_648 1.382309853962949e-6
 da_2_648 dda_2_648 -1e0
 t_2_648 COST 1e0
 t_2_648 absp_2_648 -1e0
 t_2_648 absm_2_648 -1e0
 th_2_649 dth_2_648 1e0
 th_2_649 dth_2_649 -1e0
 th_2_649 absp_2_649 1e0
 th_2_649 absm_2_649 -1e0
 da_2_649 dda_2_648 1e0
 da_2_649 dth_2_649 1.382309853962949e-6
 da_2_649 dda_2_649 -1e0
 t_2_649 COST 1e0
 t_2_649 absp_2_649 -1e0
 t_2_649 absm_2_649 -1e0
 th_2_650 dth_2_649 1e0
 th_2_650 dth_2_650 -1e0
 th_2_650 absp_2_650 1e0
 th_2_650 absm_2_650 -1e0
 da_2_650 dda_2_649 1e0
 da_2_650 dth_2_650 1.382309853962949e-6
 da_2_650 dda_2_650 -1e0
 t_2_650 COST 1e0
 t_2_650 absp_2_650 -1e0
 t_2_650 absm_2_650 -1e0
 th_2_651 dth_2_650 1e0
 th_2_651 dth_2_651 -1e0
 th_2_651 absp_2_651 1e0
 th_2_651 absm_2_651 -1e0
 da_2_651 dda_2_650 1e0
 da_2_651 dth_2_651 1.382309853962949e-6
 da_2_651 dda_2_651 -1e0
 t_2_651 COST 1e0
 t_2_651 absp_2_651 -1e0
 t_2_651 absm_2_651 -1e0
 th_2_652 dth_2_651 1e0
 th_2_652 dth_2_652 -1e0
 th_2_652 absp_2_652 1e0
 th_2_652 absm_2_652 -1e0
 da_2_652 dda_2_651 1e0
 da_2_652 dth_2_652 1.382309853962949e-6
 da_2_652 dda_2_652 -1e0
 t_2_652 COST 1e0
 t_2_652 absp_2_652 -1e0
 t_2_652 absm_2_652 -1e0
 th_2_653 dth_2_652 1e0
 th_2_653 dth_2_653 -1e0
 th_2_653 absp_2_653 1e0
 th_2_653 absm_2_653 -1e0
 da_2_653 dda_2_652 1e0
 da_2_653 dth_2_653 1.382309853962949e-6
 da_2_653 dda_2_653 -1e0
 t_2_653 COST 1e0
 t_2_653 absp_2_653 -1e0
 t_2_653 absm_2_653 -1e0
 th_2_654 dth_2_653 1e0
 th_2_654 dth_2_654 -1e0
 th_2_654 absp_2_654 1e0
 th_2_654 absm_2_654 -1e0
 da_2_654 dda_2_653 1e0
 da_2_654 dth_2_654 1.382309853962949e-6
 da_2_654 dda_2_654 -1e0
 t_2_654 COST 1e0
 t_2_654 absp_2_654 -1e0
 t_2_654 absm_2_654 -1e0
 th_2_655 dth_2_654 1e0
 th_2_655 dth_2_655 -1e0
 th_2_655 absp_2_655 1e0
 th_2_655 absm_2_655 -1e0
 da_2_655 dda_2_654 1e0
 da_2_655 dth_2_655 1.382309853962949e-6
 da_2_655 dda_2_655 -1e0
 t_2_655 COST 1e0
 t_2_655 absp_2_655 -1e0
 t_2_655 absm_2_655 -1e0
 th_2_656 dth_2_655 1e0
 th_2_656 dth_2_656 -1e0
 th_2_656 absp_2_656 1e0
 th_2_656 absm_2_656 -1e0
 da_2_656 dda_2_655 1e0
 da_2_656 dth_2_656 1.382309853962949e-6
 da_2_656 dda_2_656 -1e0
 t_2_656 COST 1e0
 t_2_656 absp_2_656 -1e0
 t_2_656 absm_2_656 -1e0
 th_2_657 dth_2_656 1e0
 th_2_657 dth_2_657 -1e0
 th_2_657 absp_2_657 1e0
 th_2_657 absm_2_657 -1e0
 da_2_657 dda_2_656 1e0
 da_2_657 dth_2_657 1.382309853962949e-6
 da_2_657 dda_2_657 -1e0
 t_2_657 COST 1e0
 t_2_657 absp_2_657 -1e0
 t_2_657 absm_2_657 -1e0
 th_2_658 dth_2_657 1e0
 th_2_658 dth_2_658 -1e0
 th_2_658 absp_2_658 1e0
 th_2_658 absm_2_658 -1e0
 da_2_658 dda_2_657 1e0
 da_2_658 dth_2_658 1.382309853962949e-6
 da_2_658 dda_2_658 -1e0
 t_2_658 COST 1e0
 t_2_658 absp_2_658 -1e0
 t_2_658 absm_2_658 -1e0
 th_2_659 dth_2_658 1e0
 th_2_659 dth_2_659 -1e0
 th_2_659 absp_2_659 1e0
 th_2_659 absm_2_659 -1e0
 da_2_659 dda_2_658 1e0
 da_2_659 dth_2_659 1.382309853962949e-6
 da_2_659 dda_2_659 -1e0
 t_2_659 COST 1e0
 t_2_659 absp_2_659 -1e0
 t_2_659 absm_2_659 -1e0
 th_2_660 dth_2_659 1e0
 th_2_660 dth_2_660 -1e0
 th_2_660 absp_2_660 1e0
 th_2_660 absm_2_660 -1e0
 da_2_660 dda_2_659 1e0
 da_2_660 dth_2_660 1.382309853962949e-6
 da_2_660 dda_2_660 -1e0
 t_2_660 COST 1e0
 t_2_660 absp_2_660 -1e0
 t_2_660 absm_2_660 -1e0
 th_2_661 dth_2_660 1e0
 th_2_661 dth_2_661 -1e0
 th_2_661 absp_2_661 1e0
 th_2_661 absm_2_661 -1e0
 da_2_661 dda_2_660 1e0
 da_2_661 dth_2_661 1.382309853962949e-6
 da_2_661 dda_2_661 -1e0
 t_2_661 COST 1e0
 t_2_661 absp_2_661 -1e0
 t_2_661 absm_2_661 -1e0
 th_2_662 dth_2_661 1e0
 th_2_662 dth_2_662 -1e0
 th_2_662 absp_2_662 1e0
 th_2_662 absm_2_662 -1e0
 da_2_662 dda_2_661 1e0
 da_2_662 dth_2_662 1.382309853962949e-6
 da_2_662 dda_2_662 -1e0
 t_2_662 COST 1e0
 t_2_662 absp_2_662 -1e0
 t_2_662 absm_2_662 -1e0
 th_2_663 dth_2_662 1e0
 th_2_663 dth_2_663 -1e0
 th_2_663 absp_2_663 1e0
 th_2_663 absm_2_663 -1e0
 da_2_663 dda_2_662 1e0
 da_2_663 dth_2_663 1.382309853962949e-6
 da_2_663 dda_2_663 -1e0
 t_2_663 COST 1e0
 t_2_663 absp_2_663 -1e0
 t_2_663 absm_2_663 -1e0
 th_2_664 dth_2_663 1e0
 th_2_664 dth_2_664 -1e0
 th_2_664 absp_2_664 1e0
 th_2_664 absm_2_664 -1e0
 da_2_664 dda_2_663 1e0
 da_2_664 dth_2_664 1.382309853962949e-6
 da_2_664 dda_2_664 -1e0
 t_2_664 COST 1e0
 t_2_664 absp_2_664 -1e0
 t_2_664 absm_2_664 -1e0
 th_2_665 dth_2_664 1e0
 th_2_665 dth_2_665 -1e0
 th_2_665 absp_2_665 1e0
 th_2_665 absm_2_665 -1e0
 da_2_665 dda_2_664 1e0
 da_2_665 dth_2_665 1.382309853962949e-6
 da_2_665 dda_2_665 -1e0
 t_2_665 COST 1e0
 t_2_665 absp_2_665 -1e0
 t_2_665 absm_2_665 -1e0
 th_2_666 dth_2_665 1e0
 th_2_666 dth_2_666 -1e0
 th_2_666 absp_2_666 1e0
 th_2_666 absm_2_666 -1e0
 da_2_666 dda_2_665 1e0
 da_2_666 dth_2_666 1.382309853962949e-6
 da_2_666 dda_2_666 -1e0
 t_2_666 COST 1e0
 t_2_666 absp_2_666 -1e0
 t_2_666 absm_2_666 -1e0
 th_2_667 dth_2_666 1e0
 th_2_667 dth_2_667 -1e0
 th_2_667 absp_2_667 1e0
 th_2_667 absm_2_667 -1e0
 da_2_667 dda_2_666 1e0
 da_2_667 dth_2_667 1.382309853962949e-6
 da_2_667 dda_2_667 -1e0
 t_2_667 COST 1e0
 t_2_667 absp_2_667 -1e0
 t_2_667 absm_2_667 -1e0
 th_2_668 dth_2_667 1e0
 th_2_668 dth_2_668 -1e0
 th_2_668 absp_2_668 1e0
 th_2_668 absm_2_668 -1e0
 da_2_668 dda_2_667 1e0
 da_2_668 dth_2_668 1.382309853962949e-6
 da_2_668 dda_2_668 -1e0
 t_2_668 COST 1e0
 t_2_668 absp_2_668 -1e0
 t_2_668 absm_2_668 -1e0
 th_2_669 dth_2_668 1e0
 th_2_669 dth_2_669 -1e0
 th_2_669 absp_2_669 1e0
 th_2_669 absm_2_669 -1e0
 da_2_669 dda_2_668 1e0
 da_2_669 dth_2_669 1.382309853962949e-6
 da_2_669 dda_2_669 -1e0
 t_2_669 COST 1e0
 t_2_669 absp_2_669 -1e0
 t_2_669 absm_2_669 -1e0
 th_2_670 dth_2_669 1e0
 th_2_670 dth_2_670 -1e0
 th_2_670 absp_2_670 1e0
 th_2_670 absm_2_670 -1e0
 da_2_670 dda_2_669 1e0
 da_2_670 dth_2_670 1.382309853962949e-6
 da_2_670 dda_2_670 -1e0
 t_2_670 COST 1e0
 t_2_670 absp_2_670 -1e0
 t_2_670 absm_2_670 -1e0
 th_2_671 dth_2_670 1e0
 th_2_671 dth_2_671 -1e0
 th_2_671 absp_2_671 1e0
 th_2_671 absm_2_671 -1e0
 da_2_671 dda_2_670 1e0
 da_2_671 dth_2_671 1.382309853962949e-6
 da_2_671 dda_2_671 -1e0
 t_2_671 COST 1e0
 t_2_671 absp_2_671 -1e0
 t_2_671 absm_2_671 -1e0
 th_2_672 dth_2_671 1e0
 th_2_672 dth_2_672 -1e0
 th_2_672 absp_2_672 1e0
 th_2_672 absm_2_672 -1e0
 da_2_672 dda_2_671 1e0
 da_2_672 dth_2_672 1.382309853962949e-6
 da_2_672 dda_2_672 -1e0
 t_2_672 COST 1e0
 t_2_672 absp_2_672 -1e0
 t_2_672 absm_2_672 -1e0
 th_2_673 dth_2_672 1e0
 th_2_673 dth_2_673 -1e0
 th_2_673 absp_2_673 1e0
 th_2_673 absm_2_673 -1e0
 da_2_673 dda_2_672 1e0
 da_2_673 dth_2_673 1.382309853962949e-6
 da_2_673 dda_2_673 -1e0
 t_2_673 COST 1e0
 t_2_673 absp_2_673 -1e0
 t_2_673 absm_2_673 -1e0
 th_2_674 dth_2_673 1e0
 th_2_674 dth_2_674 -1e0
 th_2_674 absp_2_674 1e0
 th_2_674 absm_2_674 -1e0
 da_2_674 dda_2_673 1e0
 da_2_674 dth_2_674 1.382309853962949e-6
 da_2_674 dda_2_674 -1e0
 t_2_674 COST 1e0
 t_2_674 absp_2_674 -1e0
 t_2_674 absm_2_674 -1e0
 th_2_675 dth_2_674 1e0
 th_2_675 dth_2_675 -1e0
 th_2_675 absp_2_675 1e0
 th_2_675 absm_2_675 -1e0
 da_2_675 dda_2_674 1e0
 da_2_675 dth_2_675 1.382309853962949e-6
 da_2_675 dda_2_675 -1e0
 t_2_675 COST 1e0
 t_2_675 absp_2_675 -1e0
 t_2_675 absm_2_675 -1e0
 th_2_676 dth_2_675 1e0
 th_2_676 dth_2_676 -1e0
 th_2_676 absp_2_676 1e0
 th_2_676 absm_2_676 -1e0
 da_2_676 dda_2_675 1e0
 da_2_676 dth_2_676 1.382309853962949e-6
 da_2_676 dda_2_676 -1e0
 t_2_676 COST 1e0
 t_2_676 absp_2_676 -1e0
 t_2_676 absm_2_676 -1e0
 th_2_677 dth_2_676 1e0
 th_2_677 dth_2_677 -1e0
 th_2_677 absp_2_677 1e0
 th_2_677 absm_2_677 -1e0
 da_2_677 dda_2_676 1e0
 da_2_677 dth_2_677 1.382309853962949e-6
 da_2_677 dda_2_677 -1e0
 t_2_677 COST 1e0
 t_2_677 absp_2_677 -1e0
 t_2_677 absm_2_677 -1e0
 th_2_678 dth_2_677 1e0
 th_2_678 dth_2_678 -1e0
 th_2_678 absp_2_678 1e0
 th_2_678 absm_2_678 -1e0
 da_2_678 dda_2_677 1e0
 da_2_678 dth_2_678 1.382309853962949e-6
 da_2_678 dda_2_678 -1e0
 t_2_678 COST 1e0
 t_2_678 absp_2_678 -1e0
 t_2_678 absm_2_678 -1e0
 th_2_679 dth_2_678 1e0
 th_2_679 dth_2_679 -1e0
 th_2_679 absp_2_679 1e0
 th_2_679 absm_2_679 -1e0
 da_2_679 dda_2_678 1e0
 da_2_679 dth_2_679 1.382309853962949e-6
 da_2_679 dda_2_679 -1e0
 t_2_679 COST 1e0
 t_2_679 absp_2_679 -1e0
 t_2_679 absm_2_679 -1e0
 th_2_680 dth_2_679 1e0
 th_2_680 dth_2_680 -1e0
 th_2_680 absp_2_680 1e0
 th_2_680 absm_2_680 -1e0
 da_2_680 dda_2_679 1e0
 da_2_680 dth_2_680 1.382309853962949e-6
 da_2_680 dda_2_680 -1e0
 t_2_680 COST 1e0
 t_2_680 absp_2_680 -1e0
 t_2_680 absm_2_680 -1e0
 th_2_681 dth_2_680 1e0
 th_2_681 dth_2_681 -1e0
 th_2_681 absp_2_681 1e0
 th_2_681 absm_2_681 -1e0
 da_2_681 dda_2_680 1e0
 da_2_681 dth_2_681 1.382309853962949e-6
 da_2_681 dda_2_681 -1e0
 t_2_681 COST 1e0
 t_2_681 absp_2_681 -1e0
 t_2_681 absm_2_681 -1e0
 th_2_682 dth_2_681 1e0
 th_2_682 dth_2_682 -1e0
 th_2_682 absp_2_682 1e0
 th_2_682 absm_2_682 -1e0
 da_2_682 dda_2_681 1e0
 da_2_682 dth_2_682 1.382309853962949e-6
 da_2_682 dda_2_682 -1e0
 t_2_682 COST 1e0
 t_2_682 absp_2_682 -1e0
 t_2_682 absm_2_682 -1e0
 th_2_683 dth_2_682 1e0
 th_2_683 dth_2_683 -1e0
 th_2_683 absp_2_683 1e0
 th_2_683 absm_2_683 -1e0
 da_2_683 dda_2_682 1e0
 da_2_683 dth_2_683 1.382309853962949e-6
 da_2_683 dda_2_683 -1e0
 t_2_683 COST 1e0
 t_2_683 absp_2_683 -1e0
 t_2_683 absm_2_683 -1e0
 th_2_684 dth_2_683 1e0
 th_2_684 dth_2_684 -1e0
 th_2_684 absp_2_684 1e0
 th_2_684 absm_2_684 -1e0
 da_2_684 dda_2_683 1e0
 da_2_684 dth_2_684 1.382309853962949e-6
 da_2_684 dda_2_684 -1e0
 t_2_684 COST 1e0
 t_2_684 absp_2_684 -1e0
 t_2_684 absm_2_684 -1e0
 th_2_685 dth_2_684 1e0
 th_2_685 dth_2_685 -1e0
 th_2_685 absp_2_685 1e0
 th_2_685 absm_2_685 -1e0
 da_2_685 dda_2_684 1e0
 da_2_685 dth_2_685 1.382309853962949e-6
 da_2_685 dda_2_685 -1e0
 t_2_685 COST 1e0
 t_2_685 absp_2_685 -1e0
 t_2_685 absm_2_685 -1e0
 th_2_686 dth_2_685 1e0
 th_2_686 dth_2_686 -1e0
 th_2_686 absp_2_686 1e0
 th_2_686 absm_2_686 -1e0
 da_2_686 dda_2_685 1e0
 da_2_686 dth_2_686 1.382309853962949e-6
 da_2_686 dda_2_686 -1e0
 t_2_686 COST 1e0
 t_2_686 absp_2_686 -1e0
 t_2_686 absm_2_686 -1e0
 th_2_687 dth_2_686 1e0
 th_2_687 dth_2_687 -1e0
 th_2_687 absp_2_687 1e0
 th_2_687 absm_2_687 -1e0
 da_2_687 dda_2_686 1e0
 da_2_687 dth_2_687 1.382309853962949e-6
 da_2_687 dda_2_687 -1e0
 t_2_687 COST 1e0
 t_2_687 absp_2_687 -1e0
 t_2_687 absm_2_687 -1e0
 th_2_688 dth_2_687 1e0
 th_2_688 dth_2_688 -1e0
 th_2_688 absp_2_688 1e0
 th_2_688 absm_2_688 -1e0
 da_2_688 dda_2_687 1e0
 da_2_688 dth_2_688 1.382309853962949e-6
 da_2_688 dda_2_688 -1e0
 t_2_688 COST 1e0
 t_2_688 absp_2_688 -1e0
 t_2_688 absm_2_688 -1e0
 th_2_689 dth_2_688 1e0
 th_2_689 dth_2_689 -1e0
 th_2_689 absp_2_689 1e0
 th_2_689 absm_2_689 -1e0
 da_2_689 dda_2_688 1e0
 da_2_689 dth_2_689 1.382309853962949e-6
 da_2_689 dda_2_689 -1e0
 t_2_689 COST 1e0
 t_2_689 absp_2_689 -1e0
 t_2_689 absm_2_689 -1e0
 th_2_690 dth_2_689 1e0
 th_2_690 dth_2_690 -1e0
 th_2_690 absp_2_690 1e0
 th_2_690 absm_2_690 -1e0
 da_2_690 dda_2_689 1e0
 da_2_690 dth_2_690 1.382309853962949e-6
 da_2_690 dda_2_690 -1e0
 t_2_690 COST 1e0
 t_2_690 absp_2_690 -1e0
 t_2_690 absm_2_690 -1e0
 th_2_691 dth_2_690 1e0
 th_2_691 dth_2_691 -1e0
 th_2_691 absp_2_691 1e0
 th_2_691 absm_2_691 -1e0
 da_2_691 dda_2_690 1e0
 da_2_691 dth_2_691 1.382309853962949e-6
 da_2_691 dda_2_691 -1e0
 t_2_691 COST 1e0
 t_2_691 absp_2_691 -1e0
 t_2_691 absm_2_691 -1e0
 th_2_692 dth_2_691 1e0
 th_2_692 dth_2_692 -1e0
 th_2_692 absp_2_692 1e0
 th_2_692 absm_2_692 -1e0
 da_2_692 dda_2_691 1e0
 da_2_692 dth_2_692 1.382309853962949e-6
 da_2_692 dda_2_692 -1e0
 t_2_692 COST 1e0
 t_2_692 absp_2_692 -1e0
 t_2_692 absm_2_692 -1e0
 th_2_693 dth_2_692 1e0
 th_2_693 dth_2_693 -1e0
 th_2_693 absp_2_693 1e0
 th_2_693 absm_2_693 -1e0
 da_2_693 dda_2_692 1e0
 da_2_693 dth_2_693 1.382309853962949e-6
 da_2_693 dda_2_693 -1e0
 t_2_693 COST 1e0
 t_2_693 absp_2_693 -1e0
 t_2_693 absm_2_693 -1e0
 th_2_694 dth_2_693 1e0
 th_2_694 dth_2_694 -1e0
 th_2_694 absp_2_694 1e0
 th_2_694 absm_2_694 -1e0
 da_2_694 dda_2_693 1e0
 da_2_694 dth_2_694 1.382309853962949e-6
 da_2_694 dda_2_694 -1e0
 t_2_694 COST 1e0
 t_2_694 absp_2_694 -1e0
 t_2_694 absm_2_694 -1e0
 th_2_695 dth_2_694 1e0
 th_2_695 dth_2_695 -1e0
 th_2_695 absp_2_695 1e0
 th_2_695 absm_2_695 -1e0
 da_2_695 dda_2_694 1e0
 da_2_695 dth_2_695 1.382309853962949e-6
 da_2_695 dda_2_695 -1e0
 t_2_695 COST 1e0
 t_2_695 absp_2_695 -1e0
 t_2_695 absm_2_695 -1e0
 th_2_696 dth_2_695 1e0
 th_2_696 dth_2_696 -1e0
 th_2_696 absp_2_696 1e0
 th_2_696 absm_2_696 -1e0
 da_2_696 dda_2_695 1e0
 da_2_696 dth_2_696 1.382309853962949e-6
 da_2_696 dda_2_696 -1e0
 t_2_696 COST 1e0
 t_2_696 absp_2_696 -1e0
 t_2_696 absm_2_696 -1e0
 th_2_697 dth_2_696 1e0
 th_2_697 dth_2_697 -1e0
 th_2_697 absp_2_697 1e0
 th_2_697 absm_2_697 -1e0
 da_2_697 dda_2_696 1e0
 da_2_697 dth_2_697 1.382309853962949e-6
 da_2_697 dda_2_697 -1e0
 t_2_697 COST 1e0
 t_2_697 absp_2_697 -1e0
 t_2_697 absm_2_697 -1e0
 th_2_698 dth_2_697 1e0
 th_2_698 dth_2_698 -1e0
 th_2_698 absp_2_698 1e0
 th_2_698 absm_2_698 -1e0
 da_2_698 dda_2_697 1e0
 da_2_698 dth_2_698 1.382309853962949e-6
 da_2_698 dda_2_698 -1e0
 t_2_698 COST 1e0
 t_2_698 absp_2_698 -1e0
 t_2_698 absm_2_698 -1e0
 th_2_699 dth_2_698 1e0
 th_2_699 dth_2_699 -1e0
 th_2_699 absp_2_699 1e0
 th_2_699 absm_2_699 -1e0
 da_2_699 dda_2_698 1e0
 da_2_699 dth_2_699 1.382309853962949e-6
 da_2_699 dda_2_699 -1e0
 t_2_699 COST 1e0
 t_2_699 absp_2_699 -1e0
 t_2_699 absm_2_699 -1e0
 th_2_700 dth_2_699 1e0
 th_2_700 absp_2_700 1e0
 th_2_700 absm_2_700 -1e0
 da_2_700 dda_2_699 1e0
 t_2_700 COST 1e0
 t_2_700 absp_2_700 -1e0
 t_2_700 absm_2_700 -1e0
 th_3_2 dth_3_1 1e0
 th_3_2 dth_3_2 -1e0
 th_3_2 absp_3_2 1e0
 th_3_2 absm_3_2 -1e0
 da_3_2 dda_3_1 1e0
 da_3_2 dth_3_2 1.382309853962949e-6
 da_3_2 dda_3_2 -1e0
 t_3_2 COST 1e0
 t_3_2 absp_3_2 -1e0
 t_3_2 absm_3_2 -1e0
 th_3_3 dth_3_2 1e0
 th_3_3 dth_3_3 -1e0
 th_3_3 absp_3_3 1e0
 th_3_3 absm_3_3 -1e0
 da_3_3 dda_3_2 1e0
 da_3_3 dth_3_3 1.382309853962949e-6
 da_3_3 dda_3_3 -1e0
 t_3_3 COST 1e0
 t_3_3 absp_3_3 -1e0
 t_3_3 absm_3_3 -1e0
 th_3_4 dth_3_3 1e0
 th_3_4 dth_3_4 -1e0
 th_3_4 absp_3_4 1e0
 th_3_4 absm_3_4 -1e0
 da_3_4 dda_3_3 1e0
 da_3_4 dth_3_4 1.382309853962949e-6
 da_3_4 dda_3_4 -1e0
 t_3_4 COST 1e0
 t_3_4 absp_3_4 -1e0
 t_3_4 absm_3_4 -1e0
 th_3_5 dth_3_4 1e0
 th_3_5 dth_3_5 -1e0
 th_3_5 absp_3_5 1e0
 th_3_5 absm_3_5 -1e0
 da_3_5 dda_3_4 1e0
 da_3_5 dth_3_5 1.382309853962949e-6
 da_3_5 dda_3_5 -1e0
 t_3_5 COST 1e0
 t_3_5 absp_3_5 -1e0
 t_3_5 absm_3_5 -1e0
 th_3_6 dth_3_5 1e0
 th_3_6 dth_3_6 -1e0
 th_3_6 absp_3_6 1e0
 th_3_6 absm_3_6 -1e0
 da_3_6 dda_3_5 1e0
 da_3_6 dth_3_6 1.382309853962949e-6
 da_3_6 dda_3_6 -1e0
 t_3_6 COST 1e0
 t_3_6 absp_3_6 -1e0
 t_3_6 absm_3_6 -1e0
 th_3_7 dth_3_6 1e0
 th_3_7 dth_3_7 -1e0
 th_3_7 absp_3_7 1e0
 th_3_7 absm_3_7 -1e0
 da_3_7 dda_3_6 1e0
 da_3_7 dth_3_7 1.382309853962949e-6
 da_3_7 dda_3_7 -1e0
 t_3_7 COST 1e0
 t_3_7 absp_3_7 -1e0
 t_3_7 absm_3_7 -1e0
 th_3_8 dth_3_7 1e0
 th_3_8 dth_3_8 -1e0
 th_3_8 absp_3_8 1e0
 th_3_8 absm_3_8 -1e0
 da_3_8 dda_3_7 1e0
 da_3_8 dth_3_8 1.382309853962949e-6
 da_3_8 dda_3_8 -1e0
 t_3_8 COST 1e0
 t_3_8 absp_3_8 -1e0
 t_3_8 absm_3_8 -1e0
 th_3_9 dth_3_8 1e0
 th_3_9 dth_3_9 -1e0
 th_3_9 absp_3_9 1e0
 th_3_9 absm_3_9 -1e0
 da_3_9 dda_3_8 1e0
 da_3_9 dth_3_9 1.382309853962949e-6
 da_3_9 dda_3_9 -1e0
 t_3_9 COST 1e0
 t_3_9 absp_3_9 -1e0
 t_3_9 absm_3_9 -1e0
 th_3_10 dth_3_9 1e0
 th_3_10 dth_3_10 -1e0
 th_3_10 absp_3_10 1e0
 th_3_10 absm_3_10 -1e0
 da_3_10 dda_3_9 1e0
 da_3_10 dth_3_10 1.382309853962949e-6
 da_3_10 dda_3_10 -1e0
 t_3_10 COST 1e0
 t_3_10 absp_3_10 -1e0
 t_3_10 absm_3_10 -1e0
 th_3_11 dth_3_10 1e0
 th_3_11 dth_3_11 -1e0
 th_3_11 absp_3_11 1e0
 th_3_11 absm_3_11 -1e0
 da_3_11 dda_3_10 1e0
 da_3_11 dth_3_11 1.382309853962949e-6
 da_3_11 dda_3_11 -1e0
 t_3_11 COST 1e0
 t_3_11 absp_3_11 -1e0
 t_3_11 absm_3_11 -1e0
 th_3_12 dth_3_11 1e0
 th_3_12 dth_3_12 -1e0
 th_3_12 absp_3_12 1e0
 th_3_12 absm_3_12 -1e0
 da_3_12 dda_3_11 1e0
 da_3_12 dth_3_12 1.382309853962949e-6
 da_3_12 dda_3_12 -1e0
 t_3_12 COST 1e0
 t_3_12 absp_3_12 -1e0
 t_3_12 absm_3_12 -1e0
 th_3_13 dth_3_12 1e0
 th_3_13 dth_3_13 -1e0
 th_3_13 absp_3_13 1e0
 th_3_13 absm_3_13 -1e0
 da_3_13 dda_3_12 1e0
 da_3_13 dth_3_13 1.382309853962949e-6
 da_3_13 dda_3_13 -1e0
 t_3_13 COST 1e0
 t_3_13 absp_3_13 -1e0
 t_3_13 absm_3_13 -1e0
 th_3_14 dth_3_13 1e0
 th_3_14 dth_3_14 -1e0
 th_3_14 absp_3_14 1e0
 th_3_14 absm_3_14 -1e0
 da_3_14 dda_3_13 1e0
 da_3_14 dth_3_14 1.382309853962949e-6
 da_3_14 dda_3_14 -1e0
 t_3_14 COST 1e0
 t_3_14 absp_3_14 -1e0
 t_3_14 absm_3_14 -1e0
 th_3_15 dth_3_14 1e0
 th_3_15 dth_3_15 -1e0
 th_3_15 absp_3_15 1e0
 th_3_15 absm_3_15 -1e0
 da_3_15 dda_3_14 1e0
 da_3_15 dth_3_15 1.382309853962949e-6
 da_3_15 dda_3_15 -1e0
 t_3_15 COST 1e0
 t_3_15 absp_3_15 -1e0
 t_3_15 absm_3_15 -1e0
 th_3_16 dth_3_15 1e0
 th_3_16 dth_3_16 -1e0
 th_3_16 absp_3_16 1e0
 th_3_16 absm_3_16 -1e0
 da_3_16 dda_3_15 1e0
 da_3_16 dth_3_16 1.382309853962949e-6
 da_3_16 dda_3_16 -1e0
 t_3_16 COST 1e0
 t_3_16 absp_3_16 -1e0
 t_3_16 absm_3_16 -1e0
 th_3_17 dth_3_16 1e0
 th_3_17 dth_3_17 -1e0
 th_3_17 absp_3_17 1e0
 th_3_17 absm_3_17 -1e0
 da_3_17 dda_3_16 1e0
 da_3_17 dth_3_17 1.382309853962949e-6
 da_3_17 dda_3_17 -1e0
 t_3_17 COST 1e0
 t_3_17 absp_3_17 -1e0
 t_3_17 absm_3_17 -1e0
 th_3_18 dth_3_17 1e0
 th_3_18 dth_3_18 -1e0
 th_3_18 absp_3_18 1e0
 th_3_18 absm_3_18 -1e0
 da_3_18 dda_3_17 1e0
 da_3_18 dth_3_18 1.382309853962949e-6
 da_3_18 dda_3_18 -1e0
 t_3_18 COST 1e0
 t_3_18 absp_3_18 -1e0
 t_3_18 absm_3_18 -1e0
 th_3_19 dth_3_18 1e0
 th_3_19 dth_3_19 -1e0
 th_3_19 absp_3_19 1e0
 th_3_19 absm_3_19 -1e0
 da_3_19 dda_3_18 1e0
 da_3_19 dth_3_19 1.382309853962949e-6
 da_3_19 dda_3_19 -1e0
 t_3_19 COST 1e0
 t_3_19 absp_3_19 -1e0
 t_3_19 absm_3_19 -1e0
 th_3_20 dth_3_19 1e0
 th_3_20 dth_3_20 -1e0
 th_3_20 absp_3_20 1e0
 th_3_20 absm_3_20 -1e0
 da_3_20 dda_3_19 1e0
 da_3_20 dth_3_20 1.382309853962949e-6
 da_3_20 dda_3_20 -1e0
 t_3_20 COST 1e0
 t_3_20 absp_3_20 -1e0
 t_3_20 absm_3_20 -1e0
 th_3_21 dth_3_20 1e0
 th_3_21 dth_3_21 -1e0
 th_3_21 absp_3_21 1e0
 th_3_21 absm_3_21 -1e0
 da_3_21 dda_3_20 1e0
 da_3_21 dth_3_21 1.382309853962949e-6
 da_3_21 dda_3_21 -1e0
 t_3_21 COST 1e0
 t_3_21 absp_3_21 -1e0
 t_3_21 absm_3_21 -1e0
 th_3_22 dth_3_21 1e0
 th_3_22 dth_3_22 -1e0
 th_3_22 absp_3_22 1e0
 th_3_22 absm_3_22 -1e0
 da_3_22 dda_3_21 1e0
 da_3_22 dth_3_22 1.382309853962949e-6
 da_3_22 dda_3_22 -1e0
 t_3_22 COST 1e0
 t_3_22 absp_3_22 -1e0
 t_3_22 absm_3_22 -1e0
 th_3_23 dth_3_22 1e0
 th_3_23 dth_3_23 -1e0
 th_3_23 absp_3_23 1e0
 th_3_23 absm_3_23 -1e0
 da_3_23 dda_3_22 1e0
 da_3_23 dth_3_23 1.382309853962949e-6
 da_3_23 dda_3_23 -1e0
 t_3_23 COST 1e0
 t_3_23 absp_3_23 -1e0
 t_3_23 absm_3_23 -1e0
 th_3_24 dth_3_23 1e0
 th_3_24 dth_3_24 -1e0
 th_3_24 absp_3_24 1e0
 th_3_24 absm_3_24 -1e0
 da_3_24 dda_3_23 1e0
 da_3_24 dth_3_24 1.382309853962949e-6
 da_3_24 dda_3_24 -1e0
 t_3_24 COST 1e0
 t_3_24 absp_3_24 -1e0
 t_3_24 absm_3_24 -1e0
 th_3_25 dth_3_24 1e0
 th_3_25 dth_3_25 -1e0
 th_3_25 absp_3_25 1e0
 th_3_25 absm_3_25 -1e0
 da_3_25 dda_3_24 1e0
 da_3_25 dth_3_25 1.382309853962949e-6
 da_3_25 dda_3_25 -1e0
 t_3_25 COST 1e0
 t_3_25 absp_3_25 -1e0
 t_3_25 absm_3_25 -1e0
 th_3_26 dth_3_25 1e0
 th_3_26 dth_3_26 -1e0
 th_3_26 absp_3_26 1e0
 th_3_26 absm_3_26 -1e0
 da_3_26 dda_3_25 1e0
 da_3_26 dth_3_26 1.382309853962949e-6
 da_3_26 dda_3_26 -1e0
 t_3_26 COST 1e0
 t_3_26 absp_3_26 -1e0
 t_3_26 absm_3_26 -1e0
 th_3_27 dth_3_26 1e0
 th_3_27 dth_3_27 -1e0
 th_3_27 absp_3_27 1e0
 th_3_27 absm_3_27 -1e0
 da_3_27 dda_3_26 1e0
 da_3_27 dth_3_27 1.382309853962949e-6
 da_3_27 dda_3_27 -1e0
 t_3_27 COST 1e0
 t_3_27 absp_3_27 -1e0
 t_3_27 absm_3_27 -1e0
 th_3_28 dth_3_27 1e0
 th_3_28 dth_3_28 -1e0
 th_3_28 absp_3_28 1e0
 th_3_28 absm_3_28 -1e0
 da_3_28 dda_3_27 1e0
 da_3_28 dth_3_28 1.382309853962949e-6
 da_3_28 dda_3_28 -1e0
 t_3_28 COST 1e0
 t_3_28 absp_3_28 -1e0
 t_3_28 absm_3_28 -1e0
 th_3_29 dth_3_28 1e0
 th_3_29 dth_3_29 -1e0
 th_3_29 absp_3_29 1e0
 th_3_29 absm_3_29 -1e0
 da_3_29 dda_3_28 1e0
 da_3_29 dth_3_29 1.382309853962949e-6
 da_3_29 dda_3_29 -1e0
 t_3_29 COST 1e0
 t_3_29 absp_3_29 -1e0
 t_3_29 absm_3_29 -1e0
 th_3_30 dth_3_29 1e0
 th_3_30 dth_3_30 -1e0
 th_3_30 absp_3_30 1e0
 th_3_30 absm_3_30 -1e0
 da_3_30 dda_3_29 1e0
 da_3_30 dth_3_30 1.382309853962949e-6
 da_3_30 dda_3_30 -1e0
 t_3_30 COST 1e0
 t_3_30 absp_3_30 -1e0
 t_3_30 absm_3_30 -1e0
 th_3_31 dth_3_30 1e0
 th_3_31 dth_3_31 -1e0
 th_3_31 absp_3_31 1e0
 th_3_31 absm_3_31 -1e0
 da_3_31 dda_3_30 1e0
 da_3_31 dth_3_31 1.382309853962949e-6
 da_3_31 dda_3_31 -1e0
 t_3_31 COST 1e0
 t_3_31 absp_3_31 -1e0
 t_3_31 absm_3_31 -1e0
 th_3_32 dth_3_31 1e0
 th_3_32 dth_3_32 -1e0
 th_3_32 absp_3_32 1e0
 th_3_32 absm_3_32 -1e0
 da_3_32 dda_3_31 1e0
 da_3_32 dth_3_32 1.382309853962949e-6
 da_3_32 dda_3_32 -1e0
 t_3_32 COST 1e0
 t_3_32 absp_3_32 -1e0
 t_3_32 absm_3_32 -1e0
 th_3_33 dth_3_32 1e0
 th_3_33 dth_3_33 -1e0
 th_3_33 absp_3_33 1e0
 th_3_33 absm_3_33 -1e0
 da_3_33 dda_3_32 1e0
 da_3_33 dth_3_33 1.382309853962949e-6
 da_3_33 dda_3_33 -1e0
 t_3_33 COST 1e0
 t_3_33 absp_3_33 -1e0
 t_3_33 absm_3_33 -1e0
 th_3_34 dth_3_33 1e0
 th_3_34 dth_3_34 -1e0
 th_3_34 absp_3_34 1e0
 th_3_34 absm_3_34 -1e0
 da_3_34 dda_3_33 1e0
 da_3_34 dth_3_34 1.382309853962949e-6
 da_3_34 dda_3_34 -1e0
 t_3_34 COST 1e0
 t_3_34 absp_3_34 -1e0
 t_3_34 absm_3_34 -1e0
 th_3_35 dth_3_34 1e0
 th_3_35 dth_3_35 -1e0
 th_3_35 absp_3_35 1e0
 th_3_35 absm_3_35 -1e0
 da_3_35 dda_3_34 1e0
 da_3_35 dth_3_35 1.382309853962949e-6
 da_3_35 dda_3_35 -1e0
 t_3_35 COST 1e0
 t_3_35 absp_3_35 -1e0
 t_3_35 absm_3_35 -1e0
 th_3_36 dth_3_35 1e0
 th_3_36 dth_3_36 -1e0
 th_3_36 absp_3_36 1e0
 th_3_36 absm_3_36 -1e0
 da_3_36 dda_3_35 1e0
 da_3_36 dth_3_36 1.382309853962949e-6
 da_3_36 dda_3_36 -1e0
 t_3_36 COST 1e0
 t_3_36 absp_3_36 -1e0
 t_3_36 absm_3_36 -1e0
 th_3_37 dth_3_36 1e0
 th_3_37 dth_3_37 -1e0
 th_3_37 absp_3_37 1e0
 th_3_37 absm_3_37 -1e0
 da_3_37 dda_3_36 1e0
 da_3_37 dth_3_37 1.382309853962949e-6
 da_3_37 dda_3_37 -1e0
 t_3_37 COST 1e0
 t_3_37 absp_3_37 -1e0
 t_3_37 absm_3_37 -1e0
 th_3_38 dth_3_37 1e0
 th_3_38 dth_3_38 -1e0
 th_3_38 absp_3_38 1e0
 th_3_38 absm_3_38 -1e0
 da_3_38 dda_3_37 1e0
 da_3_38 dth_3_38 1.382309853962949e-6
 da_3_38 dda_3_38 -1e0
 t_3_38 COST 1e0
 t_3_38 absp_3_38 -1e0
 t_3_38 absm_3_38 -1e0
 th_3_39 dth_3_38 1e0
 th_3_39 dth_3_39 -1e0
 th_3_39 absp_3_39 1e0
 th_3_39 absm_3_39 -1e0
 da_3_39 dda_3_38 1e0
 da_3_39 dth_3_39 1.382309853962949e-6
 da_3_39 dda_3_39 -1e0
 t_3_39 COST 1e0
 t_3_39 absp_3_39 -1e0
 t_3_39 absm_3_39 -1e0
 th_3_40 dth_3_39 1e0
 th_3_40 dth_3_40 -1e0
 th_3_40 absp_3_40 1e0
 th_3_40 absm_3_40 -1e0
 da_3_40 dda_3_39 1e0
 da_3_40 dth_3_40 1.382309853962949e-6
 da_3_40 dda_3_40 -1e0
 t_3_40 COST 1e0
 t_3_40 absp_3_40 -1e0
 t_3_40 absm_3_40 -1e0
 th_3_41 dth_3_40 1e0
 th_3_41 dth_3_41 -1e0
 th_3_41 absp_3_41 1e0
 th_3_41 absm_3_41 -1e0
 da_3_41 dda_3_40 1e0
 da_3_41 dth_3_41 1.382309853962949e-6
 da_3_41 dda_3_41 -1e0
 t_3_41 COST 1e0
 t_3_41 absp_3_41 -1e0
 t_3_41 absm_3_41 -1e0
 th_3_42 dth_3_41 1e0
 th_3_42 dth_3_42 -1e0
 th_3_42 absp_3_42 1e0
 th_3_42 absm_3_42 -1e0
 da_3_42 dda_3_41 1e0
 da_3_42 dth_3_42 1.382309853962949e-6
 da_3_42 dda_3_42 -1e0
 t_3_42 COST 1e0
 t_3_42 absp_3_42 -1e0
 t_3_42 absm_3_42 -1e0
 th_3_43 dth_3_42 1e0
 th_3_43 dth_3_43 -1e0
 th_3_43 absp_3_43 1e0
 th_3_43 absm_3_43 -1e0
 da_3_43 dda_3_42 1e0
 da_3_43 dth_3_43 1.382309853962949e-6
 da_3_43 dda_3_43 -1e0
 t_3_43 COST 1e0
 t_3_43 absp_3_43 -1e0
 t_3_43 absm_3_43 -1e0
 th_3_44 dth_3_43 1e0
 th_3_44 dth_3_44 -1e0
 th_3_44 absp_3_44 1e0
 th_3_44 absm_3_44 -1e0
 da_3_44 dda_3_43 1e0
 da_3_44 dth_3_44 1.382309853962949e-6
 da_3_44 dda_3_44 -1e0
 t_3_44 COST 1e0
 t_3_44 absp_3_44 -1e0
 t_3_44 absm_3_44 -1e0
 th_3_45 dth_3_44 1e0
 th_3_45 dth_3_45 -1e0
 th_3_45 absp_3_45 1e0
 th_3_45 absm_3_45 -1e0
 da_3_45 dda_3_44 1e0
 da_3_45 dth_3_45 1.382309853962949e-6
 da_3_45 dda_3_45 -1e0
 t_3_45 COST 1e0
 t_3_45 absp_3_45 -1e0
 t_3_45 absm_3_45 -1e0
 th_3_46 dth_3_45 1e0
 th_3_46 dth_3_46 -1e0
 th_3_46 absp_3_46 1e0
 th_3_46 absm_3_46 -1e0
 da_3_46 dda_3_45 1e0
 da_3_46 dth_3_46 1.382309853962949e-6
 da_3_46 dda_3_46 -1e0
 t_3_46 COST 1e0
 t_3_46 absp_3_46 -1e0
 t_3_46 absm_3_46 -1e0
 th_3_47 dth_3_46 1e0
 th_3_47 dth_3_47 -1e0
 th_3_47 absp_3_47 1e0
 th_3_47 absm_3_47 -1e0
 da_3_47 dda_3_46 1e0
 da_3_47 dth_3_47 1.382309853962949e-6
 da_3_47 dda_3_47 -1e0
 t_3_47 COST 1e0
 t_3_47 absp_3_47 -1e0
 t_3_47 absm_3_47 -1e0
 th_3_48 dth_3_47 1e0
 th_3_48 dth_3_48 -1e0
 th_3_48 absp_3_48 1e0
 th_3_48 absm_3_48 -1e0
 da_3_48 dda_3_47 1e0
 da_3_48 dth_3_48 1.382309853962949e-6
 da_3_48 dda_3_48 -1e0
 t_3_48 COST 1e0
 t_3_48 absp_3_48 -1e0
 t_3_48 absm_3_48 -1e0
 th_3_49 dth_3_48 1e0
 th_3_49 dth_3_49 -1e0
 th_3_49 absp_3_49 1e0
 th_3_49 absm_3_49 -1e0
 da_3_49 dda_3_48 1e0
 da_3_49 dth_3_49 1.382309853962949e-6
 da_3_49 dda_3_49 -1e0
 t_3_49 COST 1e0
 t_3_49 absp_3_49 -1e0
 t_3_49 absm_3_49 -1e0
 th_3_50 dth_3_49 1e0
 th_3_50 dth_3_50 -1e0
 th_3_50 absp_3_50 1e0
 th_3_50 absm_3_50 -1e0
 da_3_50 dda_3_49 1e0
 da_3_50 dth_3_50 1.382309853962949e-6
 da_3_50 dda_3_50 -1e0
 t_3_50 COST 1e0
 t_3_50 absp_3_50 -1e0
 t_3_50 absm_3_50 -1e0
 th_3_51 dth_3_50 1e0
 th_3_51 dth_3_51 -1e0
 th_3_51 absp_3_51 1e0
 th_3_51 absm_3_51 -1e0
 da_3_51 dda_3_50 1e0
 da_3_51 dth_3_51 1.382309853962949e-6
 da_3_51 dda_3_51 -1e0
 t_3_51 COST 1e0
 t_3_51 absp_3_51 -1e0
 t_3_51 absm_3_51 -1e0
 th_3_52 dth_3_51 1e0
 th_3_52 dth_3_52 -1e0
 th_3_52 absp_3_52 1e0
 th_3_52 absm_3_52 -1e0
 da_3_52 dda_3_51 1e0
 da_3_52 dth_3_52 1.382309853962949e-6
 da_3_52 dda_3_52 -1e0
 t_3_52 COST 1e0
 t_3_52 absp_3_52 -1e0
 t_3_52 absm_3_52 -1e0
 th_3_53 dth_3_52 1e0
 th_3_53 dth_3_53 -1e0
 th_3_53 absp_3_53 1e0
 th_3_53 absm_3_53 -1e0
 da_3_53 dda_3_52 1e0
 da_3_53 dth_3_53 1.382309853962949e-6
 da_3_53 dda_3_53 -1e0
 t_3_53 COST 1e0
 t_3_53 absp_3_53 -1e0
 t_3_53 absm_3_53 -1e0
 th_3_54 dth_3_53 1e0
 th_3_54 dth_3_54 -1e0
 th_3_54 absp_3_54 1e0
 th_3_54 absm_3_54 -1e0
 da_3_54 dda_3_53 1e0
 da_3_54 dth_3_54 1.382309853962949e-6
 da_3_54 dda_3_54 -1e0
 t_3_54 COST 1e0
 t_3_54 absp_3_54 -1e0
 t_3_54 absm_3_54 -1e0
 th_3_55 dth_3_54 1e0
 th_3_55 dth_3_55 -1e0
 th_3_55 absp_3_55 1e0
 th_3_55 absm_3_55 -1e0
 da_3_55 dda_3_54 1e0
 da_3_55 dth_3_55 1.382309853962949e-6
 da_3_55 dda_3_55 -1e0
 t_3_55 COST 1e0
 t_3_55 absp_3_55 -1e0
 t_3_55 absm_3_55 -1e0
 th_3_56 dth_3_55 1e0
 th_3_56 dth_3_56 -1e0
 th_3_56 absp_3_56 1e0
 th_3_56 absm_3_56 -1e0
 da_3_56 dda_3_55 1e0
 da_3_56 dth_3_56 1.382309853962949e-6
 da_3_56 dda_3_56 -1e0
 t_3_56 COST 1e0
 t_3_56 absp_3_56 -1e0
 t_3_56 absm_3_56 -1e0
 th_3_57 dth_3_56 1e0
 th_3_57 dth_3_57 -1e0
 th_3_57 absp_3_57 1e0
 th_3_57 absm_3_57 -1e0
 da_3_57 dda_3_56 1e0
 da_3_57 dth_3_57 1.382309853962949e-6
 da_3_57 dda_3_57 -1e0
 t_3_57 COST 1e0
 t_3_57 absp_3_57 -1e0
 t_3_57 absm_3_57 -1e0
 th_3_58 dth_3_57 1e0
 th_3_58 dth_3_58 -1e0
 th_3_58 absp_3_58 1e0
 th_3_58 absm_3_58 -1e0
 da_3_58 dda_3_57 1e0
 da_3_58 dth_3_58 1.382309853962949e-6
 da_3_58 dda_3_58 -1e0
 t_3_58 COST 1e0
 t_3_58 absp_3_58 -1e0
 t_3_58 absm_3_58 -1e0
 th_3_59 dth_3_58 1e0
 th_3_59 dth_3_59 -1e0
 th_3_59 absp_3_59 1e0
 th_3_59 absm_3_59 -1e0
 da_3_59 dda_3_58 1e0
 da_3_59 dth_3_59 1.382309853962949e-6
 da_3_59 dda_3_59 -1e0
 t_3_59 COST 1e0
 t_3_59 absp_3_59 -1e0
 t_3_59 absm_3_59 -1e0
 th_3_60 dth_3_59 1e0
 th_3_60 dth_3_60 -1e0
 th_3_60 absp_3_60 1e0
 th_3_60 absm_3_60 -1e0
 da_3_60 dda_3_59 1e0
 da_3_60 dth_3_60 1.382309853962949e-6
 da_3_60 dda_3_60 -1e0
 t_3_60 COST 1e0
 t_3_60 absp_3_60 -1e0
 t_3_60 absm_3_60 -1e0
 th_3_61 dth_3_60 1e0
 th_3_61 dth_3_61 -1e0
 th_3_61 absp_3_61 1e0
 th_3_61 absm_3_61 -1e0
 da_3_61 dda_3_60 1e0
 da_3_61 dth_3_61 1.382309853962949e-6
 da_3_61 dda_3_61 -1e0
 t_3_61 COST 1e0
 t_3_61 absp_3_61 -1e0
 t_3_61 absm_3_61 -1e0
 th_3_62 dth_3_61 1e0
 th_3_62 dth_3_62 -1e0
 th_3_62 absp_3_62 1e0
 th_3_62 absm_3_62 -1e0
 da_3_62 dda_3_61 1e0
 da_3_62 dth_3_62 1.382309853962949e-6
 da_3_62 dda_3_62 -1e0
 t_3_62 COST 1e0
 t_3_62 absp_3_62 -1e0
 t_3_62 absm_3_62 -1e0
 th_3_63 dth_3_62 1e0
 th_3_63 dth_3_63 -1e0
 th_3_63 absp_3_63 1e0
 th_3_63 absm_3_63 -1e0
 da_3_63 dda_3_62 1e0
 da_3_63 dth_3_63 1.382309853962949e-6
 da_3_63 dda_3_63 -1e0
 t_3_63 COST 1e0
 t_3_63 absp_3_63 -1e0
 t_3_63 absm_3_63 -1e0
 th_3_64 dth_3_63 1e0
 th_3_64 dth_3_64 -1e0
 th_3_64 absp_3_64 1e0
 th_3_64 absm_3_64 -1e0
 da_3_64 dda_3_63 1e0
 da_3_64 dth_3_64 1.382309853962949e-6
 da_3_64 dda_3_64 -1e0
 t_3_64 COST 1e0
 t_3_64 absp_3_64 -1e0
 t_3_64 absm_3_64 -1e0
 th_3_65 dth_3_64 1e0
 th_3_65 dth_3_65 -1e0
 th_3_65 absp_3_65 1e0
 th_3_65 absm_3_65 -1e0
 da_3_65 dda_3_64 1e0
 da_3_65 dth_3_65 1.382309853962949e-6
 da_3_65 dda_3_65 -1e0
 t_3_65 COST 1e0
 t_3_65 absp_3_65 -1e0
 t_3_65 absm_3_65 -1e0
 th_3_66 dth_3_65 1e0
 th_3_66 dth_3_66 -1e0
 th_3_66 absp_3_66 1e0
 th_3_66 absm_3_66 -1e0
 da_3_66 dda_3_65 1e0
 da_3_66 dth_3_66 1.382309853962949e-6
 da_3_66 dda_3_66 -1e0
 t_3_66 COST 1e0
 t_3_66 absp_3_66 -1e0
 t_3_66 absm_3_66 -1e0
 th_3_67 dth_3_66 1e0
 th_3_67 dth_3_67 -1e0
 th_3_67 absp_3_67 1e0
 th_3_67 absm_3_67 -1e0
 da_3_67 dda_3_66 1e0
 da_3_67 dth_3_67 1.382309853962949e-6
 da_3_67 dda_3_67 -1e0
 t_3_67 COST 1e0
 t_3_67 absp_3_67 -1e0
 t_3_67 absm_3_67 -1e0
 th_3_68 dth_3_67 1e0
 th_3_68 dth_3_68 -1e0
 th_3_68 absp_3_68 1e0
 th_3_68 absm_3_68 -1e0
 da_3_68 dda_3_67 1e0
 da_3_68 dth_3_68 1.382309853962949e-6
 da_3_68 dda_3_68 -1e0
 t_3_68 COST 1e0
 t_3_68 absp_3_68 -1e0
 t_3_68 absm_3_68 -1e0
 th_3_69 dth_3_68 1e0
 th_3_69 dth_3_69 -1e0
 th_3_69 absp_3_69 1e0
 th_3_69 absm_3_69 -1e0
 da_3_69 dda_3_68 1e0
 da_3_69 dth_3_69 1.382309853962949e-6
 da_3_69 dda_3_69 -1e0
 t_3_69 COST 1e0
 t_3_69 absp_3_69 -1e0
 t_3_69 absm_3_69 -1e0
 th_3_70 dth_3_69 1e0
 th_3_70 dth_3_70 -1e0
 th_3_70 absp_3_70 1e0
 th_3_70 absm_3_70 -1e0
 da_3_70 dda_3_69 1e0
 da_3_70 dth_3_70 1.382309853962949e-6
 da_3_70 dda_3_70 -1e0
 t_3_70 COST 1e0
 t_3_70 absp_3_70 -1e0
 t_3_70 absm_3_70 -1e0
 th_3_71 dth_3_70 1e0
 th_3_71 dth_3_71 -1e0
 th_3_71 absp_3_71 1e0
 th_3_71 absm_3_71 -1e0
 da_3_71 dda_3_70 1e0
 da_3_71 dth_3_71 1.382309853962949e-6
 da_3_71 dda_3_71 -1e0
 t_3_71 COST 1e0
 t_3_71 absp_3_71 -1e0
 t_3_71 absm_3_71 -1e0
 th_3_72 dth_3_71 1e0
 th_3_72 dth_3_72 -1e0
 th_3_72 absp_3_72 1e0
 th_3_72 absm_3_72 -1e0
 da_3_72 dda_3_71 1e0
 da_3_72 dth_3_72 1.382309853962949e-6
 da_3_72 dda_3_72 -1e0
 t_3_72 COST 1e0
 t_3_72 absp_3_72 -1e0
 t_3_72 absm_3_72 -1e0
 th_3_73 dth_3_72 1e0
 th_3_73 dth_3_73 -1e0
 th_3_73 absp_3_73 1e0
 th_3_73 absm_3_73 -1e0
 da_3_73 dda_3_72 1e0
 da_3_73 dth_3_73 1.382309853962949e-6
 da_3_73 dda_3_73 -1e0
 t_3_73 COST 1e0
 t_3_73 absp_3_73 -1e0
 t_3_73 absm_3_73 -1e0
 th_3_74 dth_3_73 1e0
 th_3_74 dth_3_74 -1e0
 th_3_74 absp_3_74 1e0
 th_3_74 absm_3_74 -1e0
 da_3_74 dda_3_73 1e0
 da_3_74 dth_3_74 1.382309853962949e-6
 da_3_74 dda_3_74 -1e0
 t_3_74 COST 1e0
 t_3_74 absp_3_74 -1e0
 t_3_74 absm_3_74 -1e0
 th_3_75 dth_3_74 1e0
 th_3_75 dth_3_75 -1e0
 th_3_75 absp_3_75 1e0
 th_3_75 absm_3_75 -1e0
 da_3_75 dda_3_74 1e0
 da_3_75 dth_3_75 1.382309853962949e-6
 da_3_75 dda_3_75 -1e0
 t_3_75 COST 1e0
 t_3_75 absp_3_75 -1e0
 t_3_75 absm_3_75 -1e0
 th_3_76 dth_3_75 1e0
 th_3_76 dth_3_76 -1e0
 th_3_76 absp_3_76 1e0
 th_3_76 absm_3_76 -1e0
 da_3_76 dda_3_75 1e0
 da_3_76 dth_3_76 1.382309853962949e-6
 da_3_76 dda_3_76 -1e0
 t_3_76 COST 1e0
 t_3_76 absp_3_76 -1e0
 t_3_76 absm_3_76 -1e0
 th_3_77 dth_3_76 1e0
 th_3_77 dth_3_77 -1e0
 th_3_77 absp_3_77 1e0
 th_3_77 absm_3_77 -1e0
 da_3_77 dda_3_76 1e0
 da_3_77 dth_3_77 1.382309853962949e-6
 da_3_77 dda_3_77 -1e0
 t_3_77 COST 1e0
 t_3_77 absp_3_77 -1e0
 t_3_77 absm_3_77 -1e0
 th_3_78 dth_3_77 1e0
 th_3_78 dth_3_78 -1e0
 th_3_78 absp_3_78 1e0
 th_3_78 absm_3_78 -1e0
 da_3_78 dda_3_77 1e0
 da_3_78 dth_3_78 1.382309853962949e-6
 da_3_78 dda_3_78 -1e0
 t_3_78 COST 1e0
 t_3_78 absp_3_78 -1e0
 t_3_78 absm_3_78 -1e0
 th_3_79 dth_3_78 1e0
 th_3_79 dth_3_79 -1e0
 th_3_79 absp_3_79 1e0
 th_3_79 absm_3_79 -1e0
 da_3_79 dda_3_78 1e0
 da_3_79 dth_3_79 1.382309853962949e-6
 da_3_79 dda_3_79 -1e0
 t_3_79 COST 1e0
 t_3_79 absp_3_79 -1e0
 t_3_79 absm_3_79 -1e0
 th_3_80 dth_3_79 1e0
 th_3_80 dth_3_80 -1e0
 th_3_80 absp_3_80 1e0
 th_3_80 absm_3_80 -1e0
 da_3_80 dda_3_79 1e0
 da_3_80 dth_3_80 1.382309853962949e-6
 da_3_80 dda_3_80 -1e0
 t_3_80 COST 1e0
 t_3_80 absp_3_80 -1e0
 t_3_80 absm_3_80 -1e0
 th_3_81 dth_3_80 1e0
 th_3_81 dth_3_81 -1e0
 th_3_81 absp_3_81 1e0
 th_3_81 absm_3_81 -1e0
 da_3_81 dda_3_80 1e0
 da_3_81 dth_3_81 1.382309853962949e-6
 da_3_81 dda_3_81 -1e0
 t_3_81 COST 1e0
 t_3_81 absp_3_81 -1e0
 t_3_81 absm_3_81 -1e0
 th_3_82 dth_3_81 1e0
 th_3_82 dth_3_82 -1e0
 th_3_82 absp_3_82 1e0
 th_3_82 absm_3_82 -1e0
 da_3_82 dda_3_81 1e0
 da_3_82 dth_3_82 1.382309853962949e-6
 da_3_82 dda_3_82 -1e0
 t_3_82 COST 1e0
 t_3_82 absp_3_82 -1e0
 t_3_82 absm_3_82 -1e0
 th_3_83 dth_3_82 1e0
 th_3_83 dth_3_83 -1e0
 th_3_83 absp_3_83 1e0
 th_3_83 absm_3_83 -1e0
 da_3_83 dda_3_82 1e0
 da_3_83 dth_3_83 1.382309853962949e-6
 da_3_83 dda_3_83 -1e0
 t_3_83 COST 1e0
 t_3_83 absp_3_83 -1e0
 t_3_83 absm_3_83 -1e0
 th_3_84 dth_3_83 1e0
 th_3_84 dth_3_84 -1e0
 th_3_84 absp_3_84 1e0
 th_3_84 absm_3_84 -1e0
 da_3_84 dda_3_83 1e0
 da_3_84 dth_3_84 1.382309853962949e-6
 da_3_84 dda_3_84 -1e0
 t_3_84 COST 1e0
 t_3_84 absp_3_84 -1e0
 t_3_84 absm_3_84 -1e0
 th_3_85 dth_3_84 1e0
 th_3_85 dth_3_85 -1e0
 th_3_85 absp_3_85 1e0
 th_3_85 absm_3_85 -1e0
 da_3_85 dda_3_84 1e0
 da_3_85 dth_3_85 1.382309853962949e-6
 da_3_85 dda_3_85 -1e0
 t_3_85 COST 1e0
 t_3_85 absp_3_85 -1e0
 t_3_85 absm_3_85 -1e0
 th_3_86 dth_3_85 1e0
 th_3_86 dth_3_86 -1e0
 th_3_86 absp_3_86 1e0
 th_3_86 absm_3_86 -1e0
 da_3_86 dda_3_85 1e0
 da_3_86 dth_3_86 1.382309853962949e-6
 da_3_86 dda_3_86 -1e0
 t_3_86 COST 1e0
 t_3_86 absp_3_86 -1e0
 t_3_86 absm_3_86 -1e0
 th_3_87 dth_3_86 1e0
 th_3_87 dth_3_87 -1e0
 th_3_87 absp_3_87 1e0
 th_3_87 absm_3_87 -1e0
 da_3_87 dda_3_86 1e0
 da_3_87 dth_3_87 1.382309853962949e-6
 da_3_87 dda_3_87 -1e0
 t_3_87 COST 1e0
 t_3_87 absp_3_87 -1e0
 t_3_87 absm_3_87 -1e0
 th_3_88 dth_3_87 1e0
 th_3_88 dth_3_88 -1e0
 th_3_88 absp_3_88 1e0
 th_3_88 absm_3_88 -1e0
 da_3_88 dda_3_87 1e0
 da_3_88 dth_3_88 1.382309853962949e-6
 da_3_88 dda_3_88 -1e0
 t_3_88 COST 1e0
 t_3_88 absp_3_88 -1e0
 t_3_88 absm_3_88 -1e0
 th_3_89 dth_3_88 1e0
 th_3_89 dth_3_89 -1e0
 th_3_89 absp_3_89 1e0
 th_3_89 absm_3_89 -1e0
 da_3_89 dda_3_88 1e0
 da_3_89 dth_3_89 1.382309853962949e-6
 da_3_89 dda_3_89 -1e0
 t_3_89 COST 1e0
 t_3_89 absp_3_89 -1e0
 t_3_89 absm_3_89 -1e0
 th_3_90 dth_3_89 1e0
 th_3_90 dth_3_90 -1e0
 th_3_90 absp_3_90 1e0
 th_3_90 absm_3_90 -1e0
 da_3_90 dda_3_89 1e0
 da_3_90 dth_3_90 1.382309853962949e-6
 da_3_90 dda_3_90 -1e0
 t_3_90 COST 1e0
 t_3_90 absp_3_90 -1e0
 t_3_90 absm_3_90 -1e0
 th_3_91 dth_3_90 1e0
 th_3_91 dth_3_91 -1e0
 th_3_91 absp_3_91 1e0
 th_3_91 absm_3_91 -1e0
 da_3_91 dda_3_90 1e0
 da_3_91 dth_3_91 1.382309853962949e-6
 da_3_91 dda_3_91 -1e0
 t_3_91 COST 1e0
 t_3_91 absp_3_91 -1e0
 t_3_91 absm_3_91 -1e0
 th_3_92 dth_3_91 1e0
 th_3_92 dth_3_92 -1e0
 th_3_92 absp_3_92 1e0
 th_3_92 absm_3_92 -1e0
 da_3_92 dda_3_91 1e0
 da_3_92 dth_3_92 1.382309853962949e-6
 da_3_92 dda_3_92 -1e0
 t_3_92 COST 1e0
 t_3_92 absp_3_92 -1e0
 t_3_92 absm_3_92 -1e0
 th_3_93 dth_3_92 1e0
 th_3_93 dth_3_93 -1e0
 th_3_93 absp_3_93 1e0
 th_3_93 absm_3_93 -1e0
 da_3_93 dda_3_92 1e0
 da_3_93 dth_3_93 1.382309853962949e-6
 da_3_93 dda_3_93 -1e0
 t_3_93 COST 1e0
 t_3_93 absp_3_93 -1e0
 t_3_93 absm_3_93 -1e0
 th_3_94 dth_3_93 1e0
 th_3_94 dth_3_94 -1e0
 th_3_94 absp_3_94 1e0
 th_3_94 absm_3_94 -1e0
 da_3_94 dda_3_93 1e0
 da_3_94 dth_3_94 1.382309853962949e-6
 da_3_94 dda_3_94 -1e0
 t_3_94 COST 1e0
 t_3_94 absp_3_94 -1e0
 t_3_94 absm_3_94 -1e0
 th_3_95 dth_3_94 1e0
 th_3_95 dth_3_95 -1e0
 th_3_95 absp_3_95 1e0
 th_3_95 absm_3_95 -1e0
 da_3_95 dda_3_94 1e0
 da_3_95 dth_3_95 1.382309853962949e-6
 da_3_95 dda_3_95 -1e0
 t_3_95 COST 1e0
 t_3_95 absp_3_95 -1e0
 t_3_95 absm_3_95 -1e0
 th_3_96 dth_3_95 1e0
 th_3_96 dth_3_96 -1e0
 th_3_96 absp_3_96 1e0
 th_3_96 absm_3_96 -1e0
 da_3_96 dda_3_95 1e0
 da_3_96 dth_3_96 1.382309853962949e-6
 da_3_96 dda_3_96 -1e0
 t_3_96 COST 1e0
 t_3_96 absp_3_96 -1e0
 t_3_96 absm_3_96 -1e0
 th_3_97 dth_3_96 1e0
 th_3_97 dth_3_97 -1e0
 th_3_97 absp_3_97 1e0
 th_3_97 absm_3_97 -1e0
 da_3_97 dda_3_96 1e0
 da_3_97 dth_3_97 1.382309853962949e-6
 da_3_97 dda_3_97 -1e0
 t_3_97 COST 1e0
 t_3_97 absp_3_97 -1e0
 t_3_97 absm_3_97 -1e0
 th_3_98 dth_3_97 1e0
 th_3_98 dth_3_98 -1e0
 th_3_98 absp_3_98 1e0
 th_3_98 absm_3_98 -1e0
 da_3_98 dda_3_97 1e0
 da_3_98 dth_3_98 1.382309853962949e-6
 da_3_98 dda_3_98 -1e0
 t_3_98 COST 1e0
 t_3_98 absp_3_98 -1e0
 t_3_98 absm_3_98 -1e0
 th_3_99 dth_3_98 1e0
 th_3_99 dth_3_99 -1e0
 th_3_99 absp_3_99 1e0
 th_3_99 absm_3_99 -1e0
 da_3_99 dda_3_98 1e0
 da_3_99 dth_3_99 1.382309853962949e-6
 da_3_99 dda_3_99 -1e0
 t_3_99 COST 1e0
 t_3_99 absp_3_99 -1e0
 t_3_99 absm_3_99 -1e0
 th_3_100 dth_3_99 1e0
 th_3_100 dth_3_100 -1e0
 th_3_100 absp_3_100 1e0
 th_3_100 absm_3_100 -1e0
 da_3_100 dda_3_99 1e0
 da_3_100 dth_3_100 1.382309853962949e-6
 da_3_100 dda_3_100 -1e0
 t_3_100 COST 1e0
 t_3_100 absp_3_100 -1e0
 t_3_100 absm_3_100 -1e0
 th_3_101 dth_3_100 1e0
 th_3_101 dth_3_101 -1e0
 th_3_101 absp_3_101 1e0
 th_3_101 absm_3_101 -1e0
 da_3_101 dda_3_100 1e0
 da_3_101 dth_3_101 1.382309853962949e-6
 da_3_101 dda_3_101 -1e0
 t_3_101 COST 1e0
 t_3_101 absp_3_101 -1e0
 t_3_101 absm_3_101 -1e0
 th_3_102 dth_3_101 1e0
 th_3_102 dth_3_102 -1e0
 th_3_102 absp_3_102 1e0
 th_3_102 absm_3_102 -1e0
 da_3_102 dda_3_101 1e0
 da_3_102 dth_3_102 1.382309853962949e-6
 da_3_102 dda_3_102 -1e0
 t_3_102 COST 1e0
 t_3_102 absp_3_102 -1e0
 t_3_102 absm_3_102 -1e0
 th_3_103 dth_3_102 1e0
 th_3_103 dth_3_103 -1e0
 th_3_103 absp_3_103 1e0
 th_3_103 absm_3_103 -1e0
 da_3_103 dda_3_102 1e0
 da_3_103 dth_3_103 1.382309853962949e-6
 da_3_103 dda_3_103 -1e0
 t_3_103 COST 1e0
 t_3_103 absp_3_103 -1e0
 t_3_103 absm_3_103 -1e0
 th_3_104 dth_3_103 1e0
 th_3_104 dth_3_104 -1e0
 th_3_104 absp_3_104 1e0
 th_3_104 absm_3_104 -1e0
 da_3_104 dda_3_103 1e0
 da_3_104 dth_3_104 1.382309853962949e-6
 da_3_104 dda_3_104 -1e0
 t_3_104 COST 1e0
 t_3_104 absp_3_104 -1e0
 t_3_104 absm_3_104 -1e0
 th_3_105 dth_3_104 1e0
 th_3_105 dth_3_105 -1e0
 th_3_105 absp_3_105 1e0
 th_3_105 absm_3_105 -1e0
 da_3_105 dda_3_104 1e0
 da_3_105 dth_3_105 1.382309853962949e-6
 da_3_105 dda_3_105 -1e0
 t_3_105 COST 1e0
 t_3_105 absp_3_105 -1e0
 t_3_105 absm_3_105 -1e0
 th_3_106 dth_3_105 1e0
 th_3_106 dth_3_106 -1e0
 th_3_106 absp_3_106 1e0
 th_3_106 absm_3_106 -1e0
 da_3_106 dda_3_105 1e0
 da_3_106 dth_3_106 1.382309853962949e-6
 da_3_106 dda_3_106 -1e0
 t_3_106 COST 1e0
 t_3_106 absp_3_106 -1e0
 t_3_106 absm_3_106 -1e0
 th_3_107 dth_3_106 1e0
 th_3_107 dth_3_107 -1e0
 th_3_107 absp_3_107 1e0
 th_3_107 absm_3_107 -1e0
 da_3_107 dda_3_106 1e0
 da_3_107 dth_3_107 1.382309853962949e-6
 da_3_107 dda_3_107 -1e0
 t_3_107 COST 1e0
 t_3_107 absp_3_107 -1e0
 t_3_107 absm_3_107 -1e0
 th_3_108 dth_3_107 1e0
 th_3_108 dth_3_108 -1e0
 th_3_108 absp_3_108 1e0
 th_3_108 absm_3_108 -1e0
 da_3_108 dda_3_107 1e0
 da_3_108 dth_3_108 1.382309853962949e-6
 da_3_108 dda_3_108 -1e0
 t_3_108 COST 1e0
 t_3_108 absp_3_108 -1e0
 t_3_108 absm_3_108 -1e0
 th_3_109 dth_3_108 1e0
 th_3_109 dth_3_109 -1e0
 th_3_109 absp_3_109 1e0
 th_3_109 absm_3_109 -1e0
 da_3_109 dda_3_108 1e0
 da_3_109 dth_3_109 1.382309853962949e-6
 da_3_109 dda_3_109 -1e0
 t_3_109 COST 1e0
 t_3_109 absp_3_109 -1e0
 t_3_109 absm_3_109 -1e0
 th_3_110 dth_3_109 1e0
 th_3_110 dth_3_110 -1e0
 th_3_110 absp_3_110 1e0
 th_3_110 absm_3_110 -1e0
 da_3_110 dda_3_109 1e0
 da_3_110 dth_3_110 1.382309853962949e-6
 da_3_110 dda_3_110 -1e0
 t_3_110 COST 1e0
 t_3_110 absp_3_110 -1e0
 t_3_110 absm_3_110 -1e0
 th_3_111 dth_3_110 1e0
 th_3_111 dth_3_111 -1e0
 th_3_111 absp_3_111 1e0
 th_3_111 absm_3_111 -1e0
 da_3_111 dda_3_110 1e0
 da_3_111 dth_3_111 1.382309853962949e-6
 da_3_111 dda_3_111 -1e0
 t_3_111 COST 1e0
 t_3_111 absp_3_111 -1e0
 t_3_111 absm_3_111 -1e0
 th_3_112 dth_3_111 1e0
 th_3_112 dth_3_112 -1e0
 th_3_112 absp_3_112 1e0
 th_3_112 absm_3_112 -1e0
 da_3_112 dda_3_111 1e0
 da_3_112 dth_3_112 1.382309853962949e-6
 da_3_112 dda_3_112 -1e0
 t_3_112 COST 1e0
 t_3_112 absp_3_112 -1e0
 t_3_112 absm_3_112 -1e0
 th_3_113 dth_3_112 1e0
 th_3_113 dth_3_113 -1e0
 th_3_113 absp_3_113 1e0
 th_3_113 absm_3_113 -1e0
 da_3_113 dda_3_112 1e0
 da_3_113 dth_3_113 1.382309853962949e-6
 da_3_113 dda_3_113 -1e0
 t_3_113 COST 1e0
 t_3_113 absp_3_113 -1e0
 t_3_113 absm_3_113 -1e0
 th_3_114 dth_3_113 1e0
 th_3_114 dth_3_114 -1e0
 th_3_114 absp_3_114 1e0
 th_3_114 absm_3_114 -1e0
 da_3_114 dda_3_113 1e0
 da_3_114 dth_3_114 1.382309853962949e-6
 da_3_114 dda_3_114 -1e0
 t_3_114 COST 1e0
 t_3_114 absp_3_114 -1e0
 t_3_114 absm_3_114 -1e0
 th_3_115 dth_3_114 1e0
 th_3_115 dth_3_115 -1e0
 th_3_115 absp_3_115 1e0
 th_3_115 absm_3_115 -1e0
 da_3_115 dda_3_114 1e0
 da_3_115 dth_3_115 1.382309853962949e-6
 da_3_115 dda_3_115 -1e0
 t_3_115 COST 1e0
 t_3_115 absp_3_115 -1e0
 t_3_115 absm_3_115 -1e0
 th_3_116 dth_3_115 1e0
 th_3_116 dth_3_116 -1e0
 th_3_116 absp_3_116 1e0
 th_3_116 absm_3_116 -1e0
 da_3_116 dda_3_115 1e0
 da_3_116 dth_3_116 1.382309853962949e-6
 da_3_116 dda_3_116 -1e0
 t_3_116 COST 1e0
 t_3_116 absp_3_116 -1e0
 t_3_116 absm_3_116 -1e0
 th_3_117 dth_3_116 1e0
 th_3_117 dth_3_117 -1e0
 th_3_117 absp_3_117 1e0
 th_3_117 absm_3_117 -1e0
 da_3_117 dda_3_116 1e0
 da_3_117 dth_3_117 1.382309853962949e-6
 da_3_117 dda_3_117 -1e0
 t_3_117 COST 1e0
 t_3_117 absp_3_117 -1e0
 t_3_117 absm_3_117 -1e0
 th_3_118 dth_3_117 1e0
 th_3_118 dth_3_118 -1e0
 th_3_118 absp_3_118 1e0
 th_3_118 absm_3_118 -1e0
 da_3_118 dda_3_117 1e0
 da_3_118 dth_3_118 1.382309853962949e-6
 da_3_118 dda_3_118 -1e0
 t_3_118 COST 1e0
 t_3_118 absp_3_118 -1e0
 t_3_118 absm_3_118 -1e0
 th_3_119 dth_3_118 1e0
 th_3_119 dth_3_119 -1e0
 th_3_119 absp_3_119 1e0
 th_3_119 absm_3_119 -1e0
 da_3_119 dda_3_118 1e0
 da_3_119 dth_3_119 1.382309853962949e-6
 da_3_119 dda_3_119 -1e0
 t_3_119 COST 1e0
 t_3_119 absp_3_119 -1e0
 t_3_119 absm_3_119 -1e0
 th_3_120 dth_3_119 1e0
 th_3_120 dth_3_120 -1e0
 th_3_120 absp_3_120 1e0
 th_3_120 absm_3_120 -1e0
 da_3_120 dda_3_119 1e0
 da_3_120 dth_3_120 1.382309853962949e-6
 da_3_120 dda_3_120 -1e0
 t_3_120 COST 1e0
 t_3_120 absp_3_120 -1e0
 t_3_120 absm_3_120 -1e0
 th_3_121 dth_3_120 1e0
 th_3_121 dth_3_121 -1e0
 th_3_121 absp_3_121 1e0
 th_3_121 absm_3_121 -1e0
 da_3_121 dda_3_120 1e0
 da_3_121 dth_3_121 1.382309853962949e-6
 da_3_121 dda_3_121 -1e0
 t_3_121 COST 1e0
 t_3_121 absp_3_121 -1e0
 t_3_121 absm_3_121 -1e0
 th_3_122 dth_3_121 1e0
 th_3_122 dth_3_122 -1e0
 th_3_122 absp_3_122 1e0
 th_3_122 absm_3_122 -1e0
 da_3_122 dda_3_121 1e0
 da_3_122 dth_3_122 1.382309853962949e-6
 da_3_122 dda_3_122 -1e0
 t_3_122 COST 1e0
 t_3_122 absp_3_122 -1e0
 t_3_122 absm_3_122 -1e0
 th_3_123 dth_3_122 1e0
 th_3_123 dth_3_123 -1e0
 th_3_123 absp_3_123 1e0
 th_3_123 absm_3_123 -1e0
 da_3_123 dda_3_122 1e0
 da_3_123 dth_3_123 1.382309853962949e-6
 da_3_123 dda_3_123 -1e0
 t_3_123 COST 1e0
 t_3_123 absp_3_123 -1e0
 t_3_123 absm_3_123 -1e0
 th_3_124 dth_3_123 1e0
 th_3_124 dth_3_124 -1e0
 th_3_124 absp_3_124 1e0
 th_3_124 absm_3_124 -1e0
 da_3_124 dda_3_123 1e0
 da_3_124 dth_3_124 1.382309853962949e-6
 da_3_124 dda_3_124 -1e0
 t_3_124 COST 1e0
 t_3_124 absp_3_124 -1e0
 t_3_124 absm_3_124 -1e0
 th_3_125 dth_3_124 1e0
 th_3_125 dth_3_125 -1e0
 th_3_125 absp_3_125 1e0
 th_3_125 absm_3_125 -1e0
 da_3_125 dda_3_124 1e0
 da_3_125 dth_3_125 1.382309853962949e-6
 da_3_125 dda_3_125 -1e0
 t_3_125 COST 1e0
 t_3_125 absp_3_125 -1e0
 t_3_125 absm_3_125 -1e0
 th_3_126 dth_3_125 1e0
 th_3_126 dth_3_126 -1e0
 th_3_126 absp_3_126 1e0
 th_3_126 absm_3_126 -1e0
 da_3_126 dda_3_125 1e0
 da_3_126 dth_3_126 1.382309853962949e-6
 da_3_126 dda_3_126 -1e0
 t_3_126 COST 1e0
 t_3_126 absp_3_126 -1e0
 t_3_126 absm_3_126 -1e0
 th_3_127 dth_3_126 1e0
 th_3_127 dth_3_127 -1e0
 th_3_127 absp_3_127 1e0
 th_3_127 absm_3_127 -1e0
 da_3_127 dda_3_126 1e0
 da_3_127 dth_3_127 1.382309853962949e-6
 da_3_127 dda_3_127 -1e0
 t_3_127 COST 1e0
 t_3_127 absp_3_127 -1e0
 t_3_127 absm_3_127 -1e0
 th_3_128 dth_3_127 1e0
 th_3_128 dth_3_128 -1e0
 th_3_128 absp_3_128 1e0
 th_3_128 absm_3_128 -1e0
 da_3_128 dda_3_127 1e0
 da_3_128 dth_3_128 1.382309853962949e-6
 da_3_128 dda_3_128 -1e0
 t_3_128 COST 1e0
 t_3_128 absp_3_128 -1e0
 t_3_128 absm_3_128 -1e0
 th_3_129 dth_3_128 1e0
 th_3_129 dth_3_129 -1e0
 th_3_129 absp_3_129 1e0
 th_3_129 absm_3_129 -1e0
 da_3_129 dda_3_128 1e0
 da_3_129 dth_3_129 1.382309853962949e-6
 da_3_129 dda_3_129 -1e0
 t_3_129 COST 1e0
 t_3_129 absp_3_129 -1e0
 t_3_129 absm_3_129 -1e0
 th_3_130 dth_3_129 1e0
 th_3_130 dth_3_130 -1e0
 th_3_130 absp_3_130 1e0
 th_3_130 absm_3_130 -1e0
 da_3_130 dda_3_129 1e0
 da_3_130 dth_3_130 1.382309853962949e-6
 da_3_130 dda_3_130 -1e0
 t_3_130 COST 1e0
 t_3_130 absp_3_130 -1e0
 t_3_130 absm_3_130 -1e0
 th_3_131 dth_3_130 1e0
 th_3_131 dth_3_131 -1e0
 th_3_131 absp_3_131 1e0
 th_3_131 absm_3_131 -1e0
 da_3_131 dda_3_130 1e0
 da_3_131 dth_3_131 1.382309853962949e-6
 da_3_131 dda_3_131 -1e0
 t_3_131 COST 1e0
 t_3_131 absp_3_131 -1e0
 t_3_131 absm_3_131 -1e0
 th_3_132 dth_3_131 1e0
 th_3_132 dth_3_132 -1e0
 th_3_132 absp_3_132 1e0
 th_3_132 absm_3_132 -1e0
 da_3_132 dda_3_131 1e0
 da_3_132 dth_3_132 1.382309853962949e-6
 da_3_132 dda_3_132 -1e0
 t_3_132 COST 1e0
 t_3_132 absp_3_132 -1e0
 t_3_132 absm_3_132 -1e0
 th_3_133 dth_3_132 1e0
 th_3_133 dth_3_133 -1e0
 th_3_133 absp_3_133 1e0
 th_3_133 absm_3_133 -1e0
 da_3_133 dda_3_132 1e0
 da_3_133 dth_3_133 1.382309853962949e-6
 da_3_133 dda_3_133 -1e0
 t_3_133 COST 1e0
 t_3_133 absp_3_133 -1e0
 t_3_133 absm_3_133 -1e0
 th_3_134 dth_3_133 1e0
 th_3_134 dth_3_134 -1e0
 th_3_134 absp_3_134 1e0
 th_3_134 absm_3_134 -1e0
 da_3_134 dda_3_133 1e0
 da_3_134 dth_3_134 1.382309853962949e-6
 da_3_134 dda_3_134 -1e0
 t_3_134 COST 1e0
 t_3_134 absp_3_134 -1e0
 t_3_134 absm_3_134 -1e0
 th_3_135 dth_3_134 1e0
 th_3_135 dth_3_135 -1e0
 th_3_135 absp_3_135 1e0
 th_3_135 absm_3_135 -1e0
 da_3_135 dda_3_134 1e0
 da_3_135 dth_3_135 1.382309853962949e-6
 da_3_135 dda_3_135 -1e0
 t_3_135 COST 1e0
 t_3_135 absp_3_135 -1e0
 t_3_135 absm_3_135 -1e0
 th_3_136 dth_3_135 1e0
 th_3_136 dth_3_136 -1e0
 th_3_136 absp_3_136 1e0
 th_3_136 absm_3_136 -1e0
 da_3_136 dda_3_135 1e0
 da_3_136 dth_3_136 1.382309853962949e-6
 da_3_136 dda_3_136 -1e0
 t_3_136 COST 1e0
 t_3_136 absp_3_136 -1e0
 t_3_136 absm_3_136 -1e0
 th_3_137 dth_3_136 1e0
 th_3_137 dth_3_137 -1e0
 th_3_137 absp_3_137 1e0
 th_3_137 absm_3_137 -1e0
 da_3_137 dda_3_136 1e0
 da_3_137 dth_3_137 1.382309853962949e-6
 da_3_137 dda_3_137 -1e0
 t_3_137 COST 1e0
 t_3_137 absp_3_137 -1e0
 t_3_137 absm_3_137 -1e0
 th_3_138 dth_3_137 1e0
 th_3_138 dth_3_138 -1e0
 th_3_138 absp_3_138 1e0
 th_3_138 absm_3_138 -1e0
 da_3_138 dda_3_137 1e0
 da_3_138 dth_3_138 1.382309853962949e-6
 da_3_138 dda_3_138 -1e0
 t_3_138 COST 1e0
 t_3_138 absp_3_138 -1e0
 t_3_138 absm_3_138 -1e0
 th_3_139 dth_3_138 1e0
 th_3_139 dth_3_139 -1e0
 th_3_139 absp_3_139 1e0
 th_3_139 absm_3_139 -1e0
 da_3_139 dda_3_138 1e0
 da_3_139 dth_3_139 1.382309853962949e-6
 da_3_139 dda_3_139 -1e0
 t_3_139 COST 1e0
 t_3_139 absp_3_139 -1e0
 t_3_139 absm_3_139 -1e0
 th_3_140 dth_3_139 1e0
 th_3_140 dth_3_140 -1e0
 th_3_140 absp_3_140 1e0
 th_3_140 absm_3_140 -1e0
 da_3_140 dda_3_139 1e0
 da_3_140 dth_3_140 1.382309853962949e-6
 da_3_140 dda_3_140 -1e0
 t_3_140 COST 1e0
 t_3_140 absp_3_140 -1e0
 t_3_140 absm_3_140 -1e0
 th_3_141 dth_3_140 1e0
 th_3_141 dth_3_141 -1e0
 th_3_141 absp_3_141 1e0
 th_3_141 absm_3_141 -1e0
 da_3_141 dda_3_140 1e0
 da_3_141 dth_3_141 1.382309853962949e-6
 da_3_141 dda_3_141 -1e0
 t_3_141 COST 1e0
 t_3_141 absp_3_141 -1e0
 t_3_141 absm_3_141 -1e0
 th_3_142 dth_3_141 1e0
 th_3_142 dth_3_142 -1e0
 th_3_142 absp_3_142 1e0
 th_3_142 absm_3_142 -1e0
 da_3_142 dda_3_141 1e0
 da_3_142 dth_3_142 1.382309853962949e-6
 da_3_142 dda_3_142 -1e0
 t_3_142 COST 1e0
 t_3_142 absp_3_142 -1e0
 t_3_142 absm_3_142 -1e0
 th_3_143 dth_3_142 1e0
 th_3_143 dth_3_143 -1e0
 th_3_143 absp_3_143 1e0
 th_3_143 absm_3_143 -1e0
 da_3_143 dda_3_142 1e0
 da_3_143 dth_3_143 1.382309853962949e-6
 da_3_143 dda_3_143 -1e0
 t_3_143 COST 1e0
 t_3_143 absp_3_143 -1e0
 t_3_143 absm_3_143 -1e0
 th_3_144 dth_3_143 1e0
 th_3_144 dth_3_144 -1e0
 th_3_144 absp_3_144 1e0
 th_3_144 absm_3_144 -1e0
 da_3_144 dda_3_143 1e0
 da_3_144 dth_3_144 1.382309853962949e-6
 da_3_144 dda_3_144 -1e0
 t_3_144 COST 1e0
 t_3_144 absp_3_144 -1e0
 t_3_144 absm_3_144 -1e0
 th_3_145 dth_3_144 1e0
 th_3_145 dth_3_145 -1e0
 th_3_145 absp_3_145 1e0
 th_3_145 absm_3_145 -1e0
 da_3_145 dda_3_144 1e0
 da_3_145 dth_3_145 1.382309853962949e-6
 da_3_145 dda_3_145 -1e0
 t_3_145 COST 1e0
 t_3_145 absp_3_145 -1e0
 t_3_145 absm_3_145 -1e0
 th_3_146 dth_3_145 1e0
 th_3_146 dth_3_146 -1e0
 th_3_146 absp_3_146 1e0
 th_3_146 absm_3_146 -1e0
 da_3_146 dda_3_145 1e0
 da_3_146 dth_3_146 1.382309853962949e-6
 da_3_146 dda_3_146 -1e0
 t_3_146 COST 1e0
 t_3_146 absp_3_146 -1e0
 t_3_146 absm_3_146 -1e0
 th_3_147 dth_3_146 1e0
 th_3_147 dth_3_147 -1e0
 th_3_147 absp_3_147 1e0
 th_3_147 absm_3_147 -1e0
 da_3_147 dda_3_146 1e0
 da_3_147 dth_3_147 1.382309853962949e-6
 da_3_147 dda_3_147 -1e0
 t_3_147 COST 1e0
 t_3_147 absp_3_147 -1e0
 t_3_147 absm_3_147 -1e0
 th_3_148 dth_3_147 1e0
 th_3_148 dth_3_148 -1e0
 th_3_148 absp_3_148 1e0
 th_3_148 absm_3_148 -1e0
 da_3_148 dda_3_147 1e0
 da_3_148 dth_3_148 1.382309853962949e-6
 da_3_148 dda_3_148 -1e0
 t_3_148 COST 1e0
 t_3_148 absp_3_148 -1e0
 t_3_148 absm_3_148 -1e0
 th_3_149 dth_3_148 1e0
 th_3_149 dth_3_149 -1e0
 th_3_149 absp_3_149 1e0
 th_3_149 absm_3_149 -1e0
 da_3_149 dda_3_148 1e0
 da_3_149 dth_3_149 1.382309853962949e-6
 da_3_149 dda_3_149 -1e0
 t_3_149 COST 1e0
 t_3_149 absp_3_149 -1e0
 t_3_149 absm_3_149 -1e0
 th_3_150 dth_3_149 1e0
 th_3_150 dth_3_150 -1e0
 th_3_150 absp_3_150 1e0
 th_3_150 absm_3_150 -1e0
 da_3_150 dda_3_149 1e0
 da_3_150 dth_3_150 1.382309853962949e-6
 da_3_150 dda_3_150 -1e0
 t_3_150 COST 1e0
 t_3_150 absp_3_150 -1e0
 t_3_150 absm_3_150 -1e0
 th_3_151 dth_3_150 1e0
 th_3_151 dth_3_151 -1e0
 th_3_151 absp_3_151 1e0
 th_3_151 absm_3_151 -1e0
 da_3_151 dda_3_150 1e0
 da_3_151 dth_3_151 1.382309853962949e-6
 da_3_151 dda_3_151 -1e0
 t_3_151 COST 1e0
 t_3_151 absp_3_151 -1e0
 t_3_151 absm_3_151 -1e0
 th_3_152 dth_3_151 1e0
 th_3_152 dth_3_152 -1e0
 th_3_152 absp_3_152 1e0
 th_3_152 absm_3_152 -1e0
 da_3_152 dda_3_151 1e0
 da_3_152 dth_3_152 1.382309853962949e-6
 da_3_152 dda_3_152 -1e0
 t_3_152 COST 1e0
 t_3_152 absp_3_152 -1e0
 t_3_152 absm_3_152 -1e0
 th_3_153 dth_3_152 1e0
 th_3_153 dth_3_153 -1e0
 th_3_153 absp_3_153 1e0
 th_3_153 absm_3_153 -1e0
 da_3_153 dda_3_152 1e0
 da_3_153 dth_3_153 1.382309853962949e-6
 da_3_153 dda_3_153 -1e0
 t_3_153 COST 1e0
 t_3_153 absp_3_153 -1e0
 t_3_153 absm_3_153 -1e0
 th_3_154 dth_3_153 1e0
 th_3_154 dth_3_154 -1e0
 th_3_154 absp_3_154 1e0
 th_3_154 absm_3_154 -1e0
 da_3_154 dda_3_153 1e0
 da_3_154 dth_3_154 1.382309853962949e-6
 da_3_154 dda_3_154 -1e0
 t_3_154 COST 1e0
 t_3_154 absp_3_154 -1e0
 t_3_154 absm_3_154 -1e0
 th_3_155 dth_3_154 1e0
 th_3_155 dth_3_155 -1e0
 th_3_155 absp_3_155 1e0
 th_3_155 absm_3_155 -1e0
 da_3_155 dda_3_154 1e0
 da_3_155 dth_3_155 1.382309853962949e-6
 da_3_155 dda_3_155 -1e0
 t_3_155 COST 1e0
 t_3_155 absp_3_155 -1e0
 t_3_155 absm_3_155 -1e0
 th_3_156 dth_3_155 1e0
 th_3_156 dth_3_156 -1e0
 th_3_156 absp_3_156 1e0
 th_3_156 absm_3_156 -1e0
 da_3_156 dda_3_155 1e0
 da_3_156 dth_3_156 1.382309853962949e-6
 da_3_156 dda_3_156 -1e0
 t_3_156 COST 1e0
 t_3_156 absp_3_156 -1e0
 t_3_156 absm_3_156 -1e0
 th_3_157 dth_3_156 1e0
 th_3_157 dth_3_157 -1e0
 th_3_157 absp_3_157 1e0
 th_3_157 absm_3_157 -1e0
 da_3_157 dda_3_156 1e0
 da_3_157 dth_3_157 1.382309853962949e-6
 da_3_157 dda_3_157 -1e0
 t_3_157 COST 1e0
 t_3_157 absp_3_157 -1e0
 t_3_157 absm_3_157 -1e0
 th_3_158 dth_3_157 1e0
 th_3_158 dth_3_158 -1e0
 th_3_158 absp_3_158 1e0
 th_3_158 absm_3_158 -1e0
 da_3_158 dda_3_157 1e0
 da_3_158 dth_3_158 1.382309853962949e-6
 da_3_158 dda_3_158 -1e0
 t_3_158 COST 1e0
 t_3_158 absp_3_158 -1e0
 t_3_158 absm_3_158 -1e0
 th_3_159 dth_3_158 1e0
 th_3_159 dth_3_159 -1e0
 th_3_159 absp_3_159 1e0
 th_3_159 absm_3_159 -1e0
 da_3_159 dda_3_158 1e0
 da_3_159 dth_3_159 1.382309853962949e-6
 da_3_159 dda_3_159 -1e0
 t_3_159 COST 1e0
 t_3_159 absp_3_159 -1e0
 t_3_159 absm_3_159 -1e0
 th_3_160 dth_3_159 1e0
 th_3_160 dth_3_160 -1e0
 th_3_160 absp_3_160 1e0
 th_3_160 absm_3_160 -1e0
 da_3_160 dda_3_159 1e0
 da_3_160 dth_3_160 1.382309853962949e-6
 da_3_160 dda_3_160 -1e0
 t_3_160 COST 1e0
 t_3_160 absp_3_160 -1e0
 t_3_160 absm_3_160 -1e0
 th_3_161 dth_3_160 1e0
 th_3_161 dth_3_161 -1e0
 th_3_161 absp_3_161 1e0
 th_3_161 absm_3_161 -1e0
 da_3_161 dda_3_160 1e0
 da_3_161 dth_3_161 1.382309853962949e-6
 da_3_161 dda_3_161 -1e0
 t_3_161 COST 1e0
 t_3_161 absp_3_161 -1e0
 t_3_161 absm_3_161 -1e0
 th_3_162 dth_3_161 1e0
 th_3_162 dth_3_162 -1e0
 th_3_162 absp_3_162 1e0
 th_3_162 absm_3_162 -1e0
 da_3_162 dda_3_161 1e0
 da_3_162 dth_3_162 1.382309853962949e-6
 da_3_162 dda_3_162 -1e0
 t_3_162 COST 1e0
 t_3_162 absp_3_162 -1e0
 t_3_162 absm_3_162 -1e0
 th_3_163 dth_3_162 1e0
 th_3_163 dth_3_163 -1e0
 th_3_163 absp_3_163 1e0
 th_3_163 absm_3_163 -1e0
 da_3_163 dda_3_162 1e0
 da_3_163 dth_3_163 1.382309853962949e-6
 da_3_163 dda_3_163 -1e0
 t_3_163 COST 1e0
 t_3_163 absp_3_163 -1e0
 t_3_163 absm_3_163 -1e0
 th_3_164 dth_3_163 1e0
 th_3_164 dth_3_164 -1e0
 th_3_164 absp_3_164 1e0
 th_3_164 absm_3_164 -1e0
 da_3_164 dda_3_163 1e0
 da_3_164 dth_3_164 1.382309853962949e-6
 da_3_164 dda_3_164 -1e0
 t_3_164 COST 1e0
 t_3_164 absp_3_164 -1e0
 t_3_164 absm_3_164 -1e0
 th_3_165 dth_3_164 1e0
 th_3_165 dth_3_165 -1e0
 th_3_165 absp_3_165 1e0
 th_3_165 absm_3_165 -1e0
 da_3_165 dda_3_164 1e0
 da_3_165 dth_3_165 1.382309853962949e-6
 da_3_165 dda_3_165 -1e0
 t_3_165 COST 1e0
 t_3_165 absp_3_165 -1e0
 t_3_165 absm_3_165 -1e0
 th_3_166 dth_3_165 1e0
 th_3_166 dth_3_166 -1e0
 th_3_166 absp_3_166 1e0
 th_3_166 absm_3_166 -1e0
 da_3_166 dda_3_165 1e0
 da_3_166 dth_3_166 1.382309853962949e-6
 da_3_166 dda_3_166 -1e0
 t_3_166 COST 1e0
 t_3_166 absp_3_166 -1e0
 t_3_166 absm_3_166 -1e0
 th_3_167 dth_3_166 1e0
 th_3_167 dth_3_167 -1e0
 th_3_167 absp_3_167 1e0
 th_3_167 absm_3_167 -1e0
 da_3_167 dda_3_166 1e0
 da_3_167 dth_3_167 1.382309853962949e-6
 da_3_167 dda_3_167 -1e0
 t_3_167 COST 1e0
 t_3_167 absp_3_167 -1e0
 t_3_167 absm_3_167 -1e0
 th_3_168 dth_3_167 1e0
 th_3_168 dth_3_168 -1e0
 th_3_168 absp_3_168 1e0
 th_3_168 absm_3_168 -1e0
 da_3_168 dda_3_167 1e0
 da_3_168 dth_3_168 1.382309853962949e-6
 da_3_168 dda_3_168 -1e0
 t_3_168 COST 1e0
 t_3_168 absp_3_168 -1e0
 t_3_168 absm_3_168 -1e0
 th_3_169 dth_3_168 1e0
 th_3_169 dth_3_169 -1e0
 th_3_169 absp_3_169 1e0
 th_3_169 absm_3_169 -1e0
 da_3_169 dda_3_168 1e0
 da_3_169 dth_3_169 1.382309853962949e-6
 da_3_169 dda_3_169 -1e0
 t_3_169 COST 1e0
 t_3_169 absp_3_169 -1e0
 t_3_169 absm_3_169 -1e0
 th_3_170 dth_3_169 1e0
 th_3_170 dth_3_170 -1e0
 th_3_170 absp_3_170 1e0
 th_3_170 absm_3_170 -1e0
 da_3_170 dda_3_169 1e0
 da_3_170 dth_3_170 1.382309853962949e-6
 da_3_170 dda_3_170 -1e0
 t_3_170 COST 1e0
 t_3_170 absp_3_170 -1e0
 t_3_170 absm_3_170 -1e0
 th_3_171 dth_3_170 1e0
 th_3_171 dth_3_171 -1e0
 th_3_171 absp_3_171 1e0
 th_3_171 absm_3_171 -1e0
 da_3_171 dda_3_170 1e0
 da_3_171 dth_3_171 1.382309853962949e-6
 da_3_171 dda_3_171 -1e0
 t_3_171 COST 1e0
 t_3_171 absp_3_171 -1e0
 t_3_171 absm_3_171 -1e0
 th_3_172 dth_3_171 1e0
 th_3_172 dth_3_172 -1e0
 th_3_172 absp_3_172 1e0
 th_3_172 absm_3_172 -1e0
 da_3_172 dda_3_171 1e0
 da_3_172 dth_3_172 1.382309853962949e-6
 da_3_172 dda_3_172 -1e0
 t_3_172 COST 1e0
 t_3_172 absp_3_172 -1e0
 t_3_172 absm_3_172 -1e0
 th_3_173 dth_3_172 1e0
 th_3_173 dth_3_173 -1e0
 th_3_173 absp_3_173 1e0
 th_3_173 absm_3_173 -1e0
 da_3_173 dda_3_172 1e0
 da_3_173 dth_3_173 1.382309853962949e-6
 da_3_173 dda_3_173 -1e0
 t_3_173 COST 1e0
 t_3_173 absp_3_173 -1e0
 t_3_173 absm_3_173 -1e0
 th_3_174 dth_3_173 1e0
 th_3_174 dth_3_174 -1e0
 th_3_174 absp_3_174 1e0
 th_3_174 absm_3_174 -1e0
 da_3_174 dda_3_173 1e0
 da_3_174 dth_3_174 1.382309853962949e-6
 da_3_174 dda_3_174 -1e0
 t_3_174 COST 1e0
 t_3_174 absp_3_174 -1e0
 t_3_174 absm_3_174 -1e0
 th_3_175 dth_3_174 1e0
 th_3_175 dth_3_175 -1e0
 th_3_175 absp_3_175 1e0
 th_3_175 absm_3_175 -1e0
 da_3_175 dda_3_174 1e0
 da_3_175 dth_3_175 1.382309853962949e-6
 da_3_175 dda_3_175 -1e0
 t_3_175 COST 1e0
 t_3_175 absp_3_175 -1e0
 t_3_175 absm_3_175 -1e0
 th_3_176 dth_3_175 1e0
 th_3_176 dth_3_176 -1e0
 th_3_176 absp_3_176 1e0
 th_3_176 absm_3_176 -1e0
 da_3_176 dda_3_175 1e0
 da_3_176 dth_3_176 1.382309853962949e-6
 da_3_176 dda_3_176 -1e0
 t_3_176 COST 1e0
 t_3_176 absp_3_176 -1e0
 t_3_176 absm_3_176 -1e0
 th_3_177 dth_3_176 1e0
 th_3_177 dth_3_177 -1e0
 th_3_177 absp_3_177 1e0
 th_3_177 absm_3_177 -1e0
 da_3_177 dda_3_176 1e0
 da_3_177 dth_3_177 1.382309853962949e-6
 da_3_177 dda_3_177 -1e0
 t_3_177 COST 1e0
 t_3_177 absp_3_177 -1e0
 t_3_177 absm_3_177 -1e0
 th_3_178 dth_3_177 1e0
 th_3_178 dth_3_178 -1e0
 th_3_178 absp_3_178 1e0
 th_3_178 absm_3_178 -1e0
 da_3_178 dda_3_177 1e0
 da_3_178 dth_3_178 1.382309853962949e-6
 da_3_178 dda_3_178 -1e0
 t_3_178 COST 1e0
 t_3_178 absp_3_178 -1e0
 t_3_178 absm_3_178 -1e0
 th_3_179 dth_3_178 1e0
 th_3_179 dth_3_179 -1e0
 th_3_179 absp_3_179 1e0
 th_3_179 absm_3_179 -1e0
 da_3_179 dda_3_178 1e0
 da_3_179 dth_3_179 1.382309853962949e-6
 da_3_179 dda_3_179 -1e0
 t_3_179 COST 1e0
 t_3_179 absp_3_179 -1e0
 t_3_179 absm_3_179 -1e0
 th_3_180 dth_3_179 1e0
 th_3_180 dth_3_180 -1e0
 th_3_180 absp_3_180 1e0
 th_3_180 absm_3_180 -1e0
 da_3_180 dda_3_179 1e0
 da_3_180 dth_3_180 1.382309853962949e-6
 da_3_180 dda_3_180 -1e0
 t_3_180 COST 1e0
 t_3_180 absp_3_180 -1e0
 t_3_180 absm_3_180 -1e0
 th_3_181 dth_3_180 1e0
 th_3_181 dth_3_181 -1e0
 th_3_181 absp_3_181 1e0
 th_3_181 absm_3_181 -1e0
 da_3_181 dda_3_180 1e0
 da_3_181 dth_3_181 1.382309853962949e-6
 da_3_181 dda_3_181 -1e0
 t_3_181 COST 1e0
 t_3_181 absp_3_181 -1e0
 t_3_181 absm_3_181 -1e0
 th_3_182 dth_3_181 1e0
 th_3_182 dth_3_182 -1e0
 th_3_182 absp_3_182 1e0
 th_3_182 absm_3_182 -1e0
 da_3_182 dda_3_181 1e0
 da_3_182 dth_3_182 1.382309853962949e-6
 da_3_182 dda_3_182 -1e0
 t_3_182 COST 1e0
 t_3_182 absp_3_182 -1e0
 t_3_182 absm_3_182 -1e0
 th_3_183 dth_3_182 1e0
 th_3_183 dth_3_183 -1e0
 th_3_183 absp_3_183 1e0
 th_3_183 absm_3_183 -1e0
 da_3_183 dda_3_182 1e0
 da_3_183 dth_3_183 1.382309853962949e-6
 da_3_183 dda_3_183 -1e0
 t_3_183 COST 1e0
 t_3_183 absp_3_183 -1e0
 t_3_183 absm_3_183 -1e0
 th_3_184 dth_3_183 1e0
 th_3_184 dth_3_184 -1e0
 th_3_184 absp_3_184 1e0
 th_3_184 absm_3_184 -1e0
 da_3_184 dda_3_183 1e0
 da_3_184 dth_3_184 1.382309853962949e-6
 da_3_184 dda_3_184 -1e0
 t_3_184 COST 1e0
 t_3_184 absp_3_184 -1e0
 t_3_184 absm_3_184 -1e0
 th_3_185 dth_3_184 1e0
 th_3_185 dth_3_185 -1e0
 th_3_185 absp_3_185 1e0
 th_3_185 absm_3_185 -1e0
 da_3_185 dda_3_184 1e0
 da_3_185 dth_3_185 1.382309853962949e-6
 da_3_185 dda_3_185 -1e0
 t_3_185 COST 1e0
 t_3_185 absp_3_185 -1e0
 t_3_185 absm_3_185 -1e0
 th_3_186 dth_3_185 1e0
 th_3_186 dth_3_186 -1e0
 th_3_186 absp_3_186 1e0
 th_3_186 absm_3_186 -1e0
 da_3_186 dda_3_185 1e0
 da_3_186 dth_3_186 1.382309853962949e-6
 da_3_186 dda_3_186 -1e0
 t_3_186 COST 1e0
 t_3_186 absp_3_186 -1e0
 t_3_186 absm_3_186 -1e0
 th_3_187 dth_3_186 1e0
 th_3_187 dth_3_187 -1e0
 th_3_187 absp_3_187 1e0
 th_3_187 absm_3_187 -1e0
 da_3_187 dda_3_186 1e0
 da_3_187 dth_3_187 1.382309853962949e-6
 da_3_187 dda_3_187 -1e0
 t_3_187 COST 1e0
 t_3_187 absp_3_187 -1e0
 t_3_187 absm_3_187 -1e0
 th_3_188 dth_3_187 1e0
 th_3_188 dth_3_188 -1e0
 th_3_188 absp_3_188 1e0
 th_3_188 absm_3_188 -1e0
 da_3_188 dda_3_187 1e0
 da_3_188 dth_3_188 1.382309853962949e-6
 da_3_188 dda_3_188 -1e0
 t_3_188 COST 1e0
 t_3_188 absp_3_188 -1e0
 t_3_188 absm_3_188 -1e0
 th_3_189 dth_3_188 1e0
 th_3_189 dth_3_189 -1e0
 th_3_189 absp_3_189 1e0
 th_3_189 absm_3_189 -1e0
 da_3_189 dda_3_188 1e0
 da_3_189 dth_3_189 1.382309853962949e-6
 da_3_189 dda_3_189 -1e0
 t_3_189 COST 1e0
 t_3_189 absp_3_189 -1e0
 t_3_189 absm_3_189 -1e0
 th_3_190 dth_3_189 1e0
 th_3_190 dth_3_190 -1e0
 th_3_190 absp_3_190 1e0
 th_3_190 absm_3_190 -1e0
 da_3_190 dda_3_189 1e0
 da_3_190 dth_3_190 1.382309853962949e-6
 da_3_190 dda_3_190 -1e0
 t_3_190 COST 1e0
 t_3_190 absp_3_190 -1e0
 t_3_190 absm_3_190 -1e0
 th_3_191 dth_3_190 1e0
 th_3_191 dth_3_191 -1e0
 th_3_191 absp_3_191 1e0
 th_3_191 absm_3_191 -1e0
 da_3_191 dda_3_190 1e0
 da_3_191 dth_3_191 1.382309853962949e-6
 da_3_191 dda_3_191 -1e0
 t_3_191 COST 1e0
 t_3_191 absp_3_191 -1e0
 t_3_191 absm_3_191 -1e0
 th_3_192 dth_3_191 1e0
 th_3_192 dth_3_192 -1e0
 th_3_192 absp_3_192 1e0
 th_3_192 absm_3_192 -1e0
 da_3_192 dda_3_191 1e0
 da_3_192 dth_3_192 1.382309853962949e-6
 da_3_192 dda_3_192 -1e0
 t_3_192 COST 1e0
 t_3_192 absp_3_192 -1e0
 t_3_192 absm_3_192 -1e0
 th_3_193 dth_3_192 1e0
 th_3_193 dth_3_193 -1e0
 th_3_193 absp_3_193 1e0
 th_3_193 absm_3_193 -1e0
 da_3_193 dda_3_192 1e0
 da_3_193 dth_3_193 1.382309853962949e-6
 da_3_193 dda_3_193 -1e0
 t_3_193 COST 1e0
 t_3_193 absp_3_193 -1e0
 t_3_193 absm_3_193 -1e0
 th_3_194 dth_3_193 1e0
 th_3_194 dth_3_194 -1e0
 th_3_194 absp_3_194 1e0
 th_3_194 absm_3_194 -1e0
 da_3_194 dda_3_193 1e0
 da_3_194 dth_3_194 1.382309853962949e-6
 da_3_194 dda_3_194 -1e0
 t_3_194 COST 1e0
 t_3_194 absp_3_194 -1e0
 t_3_194 absm_3_194 -1e0
 th_3_195 dth_3_194 1e0
 th_3_195 dth_3_195 -1e0
 th_3_195 absp_3_195 1e0
 th_3_195 absm_3_195 -1e0
 da_3_195 dda_3_194 1e0
 da_3_195 dth_3_195 1.382309853962949e-6
 da_3_195 dda_3_195 -1e0
 t_3_195 COST 1e0
 t_3_195 absp_3_195 -1e0
 t_3_195 absm_3_195 -1e0
 th_3_196 dth_3_195 1e0
 th_3_196 dth_3_196 -1e0
 th_3_196 absp_3_196 1e0
 th_3_196 absm_3_196 -1e0
 da_3_196 dda_3_195 1e0
 da_3_196 dth_3_196 1.382309853962949e-6
 da_3_196 dda_3_196 -1e0
 t_3_196 COST 1e0
 t_3_196 absp_3_196 -1e0
 t_3_196 absm_3_196 -1e0
 th_3_197 dth_3_196 1e0
 th_3_197 dth_3_197 -1e0
 th_3_197 absp_3_197 1e0
 th_3_197 absm_3_197 -1e0
 da_3_197 dda_3_196 1e0
 da_3_197 dth_3_197 1.382309853962949e-6
 da_3_197 dda_3_197 -1e0
 t_3_197 COST 1e0
 t_3_197 absp_3_197 -1e0
 t_3_197 absm_3_197 -1e0
 th_3_198 dth_3_197 1e0
 th_3_198 dth_3_198 -1e0
 th_3_198 absp_3_198 1e0
 th_3_198 absm_3_198 -1e0
 da_3_198 dda_3_197 1e0
 da_3_198 dth_3_198 1.382309853962949e-6
 da_3_198 dda_3_198 -1e0
 t_3_198 COST 1e0
 t_3_198 absp_3_198 -1e0
 t_3_198 absm_3_198 -1e0
 th_3_199 dth_3_198 1e0
 th_3_199 dth_3_199 -1e0
 th_3_199 absp_3_199 1e0
 th_3_199 absm_3_199 -1e0
 da_3_199 dda_3_198 1e0
 da_3_199 dth_3_199 1.382309853962949e-6
 da_3_199 dda_3_199 -1e0
 t_3_199 COST 1e0
 t_3_199 absp_3_199 -1e0
 t_3_199 absm_3_199 -1e0
 th_3_200 dth_3_199 1e0
 th_3_200 dth_3_200 -1e0
 th_3_200 absp_3_200 1e0
 th_3_200 absm_3_200 -1e0
 da_3_200 dda_3_199 1e0
 da_3_200 dth_3_200 1.382309853962949e-6
 da_3_200 dda_3_200 -1e0
 t_3_200 COST 1e0
 t_3_200 absp_3_200 -1e0
 t_3_200 absm_3_200 -1e0
 th_3_201 dth_3_200 1e0
 th_3_201 dth_3_201 -1e0
 th_3_201 absp_3_201 1e0
 th_3_201 absm_3_201 -1e0
 da_3_201 dda_3_200 1e0
 da_3_201 dth_3_201 1.382309853962949e-6
 da_3_201 dda_3_201 -1e0
 t_3_201 COST 1e0
 t_3_201 absp_3_201 -1e0
 t_3_201 absm_3_201 -1e0
 th_3_202 dth_3_201 1e0
 th_3_202 dth_3_202 -1e0
 th_3_202 absp_3_202 1e0
 th_3_202 absm_3_202 -1e0
 da_3_202 dda_3_201 1e0
 da_3_202 dth_3_202 1.382309853962949e-6
 da_3_202 dda_3_202 -1e0
 t_3_202 COST 1e0
 t_3_202 absp_3_202 -1e0
 t_3_202 absm_3_202 -1e0
 th_3_203 dth_3_202 1e0
 th_3_203 dth_3_203 -1e0
 th_3_203 absp_3_203 1e0
 th_3_203 absm_3_203 -1e0
 da_3_203 dda_3_202 1e0
 da_3_203 dth_3_203 1.382309853962949e-6
 da_3_203 dda_3_203 -1e0
 t_3_203 COST 1e0
 t_3_203 absp_3_203 -1e0
 t_3_203 absm_3_203 -1e0
 th_3_204 dth_3_203 1e0
 th_3_204 dth_3_204 -1e0
 th_3_204 absp_3_204 1e0
 th_3_204 absm_3_204 -1e0
 da_3_204 dda_3_203 1e0
 da_3_204 dth_3_204 1.382309853962949e-6
 da_3_204 dda_3_204 -1e0
 t_3_204 COST 1e0
 t_3_204 absp_3_204 -1e0
 t_3_204 absm_3_204 -1e0
 th_3_205 dth_3_204 1e0
 th_3_205 dth_3_205 -1e0
 th_3_205 absp_3_205 1e0
 th_3_205 absm_3_205 -1e0
 da_3_205 dda_3_204 1e0
 da_3_205 dth_3_205 1.382309853962949e-6
 da_3_205 dda_3_205 -1e0
 t_3_205 COST 1e0
 t_3_205 absp_3_205 -1e0
 t_3_205 absm_3_205 -1e0
 th_3_206 dth_3_205 1e0
 th_3_206 dth_3_206 -1e0
 th_3_206 absp_3_206 1e0
 th_3_206 absm_3_206 -1e0
 da_3_206 dda_3_205 1e0
 da_3_206 dth_3_206 1.382309853962949e-6
 da_3_206 dda_3_206 -1e0
 t_3_206 COST 1e0
 t_3_206 absp_3_206 -1e0
 t_3_206 absm_3_206 -1e0
 th_3_207 dth_3_206 1e0
 th_3_207 dth_3_207 -1e0
 th_3_207 absp_3_207 1e0
 th_3_207 absm_3_207 -1e0
 da_3_207 dda_3_206 1e0
 da_3_207 dth_3_207 1.382309853962949e-6
 da_3_207 dda_3_207 -1e0
 t_3_207 COST 1e0
 t_3_207 absp_3_207 -1e0
 t_3_207 absm_3_207 -1e0
 th_3_208 dth_3_207 1e0
 th_3_208 dth_3_208 -1e0
 th_3_208 absp_3_208 1e0
 th_3_208 absm_3_208 -1e0
 da_3_208 dda_3_207 1e0
 da_3_208 dth_3_208 1.382309853962949e-6
 da_3_208 dda_3_208 -1e0
 t_3_208 COST 1e0
 t_3_208 absp_3_208 -1e0
 t_3_208 absm_3_208 -1e0
 th_3_209 dth_3_208 1e0
 th_3_209 dth_3_209 -1e0
 th_3_209 absp_3_209 1e0
 th_3_209 absm_3_209 -1e0
 da_3_209 dda_3_208 1e0
 da_3_209 dth_3_209 1.382309853962949e-6
 da_3_209 dda_3_209 -1e0
 t_3_209 COST 1e0
 t_3_209 absp_3_209 -1e0
 t_3_209 absm_3_209 -1e0
 th_3_210 dth_3_209 1e0
 th_3_210 dth_3_210 -1e0
 th_3_210 absp_3_210 1e0
 th_3_210 absm_3_210 -1e0
 da_3_210 dda_3_209 1e0
 da_3_210 dth_3_210 1.382309853962949e-6
 da_3_210 dda_3_210 -1e0
 t_3_210 COST 1e0
 t_3_210 absp_3_210 -1e0
 t_3_210 absm_3_210 -1e0
 th_3_211 dth_3_210 1e0
 th_3_211 dth_3_211 -1e0
 th_3_211 absp_3_211 1e0
 th_3_211 absm_3_211 -1e0
 da_3_211 dda_3_210 1e0
 da_3_211 dth_3_211 1.382309853962949e-6
 da_3_211 dda_3_211 -1e0
 t_3_211 COST 1e0
 t_3_211 absp_3_211 -1e0
 t_3_211 absm_3_211 -1e0
 th_3_212 dth_3_211 1e0
 th_3_212 dth_3_212 -1e0
 th_3_212 absp_3_212 1e0
 th_3_212 absm_3_212 -1e0
 da_3_212 dda_3_211 1e0
 da_3_212 dth_3_212 1.382309853962949e-6
 da_3_212 dda_3_212 -1e0
 t_3_212 COST 1e0
 t_3_212 absp_3_212 -1e0
 t_3_212 absm_3_212 -1e0
 th_3_213 dth_3_212 1e0
 th_3_213 dth_3_213 -1e0
 th_3_213 absp_3_213 1e0
 th_3_213 absm_3_213 -1e0
 da_3_213 dda_3_212 1e0
 da_3_213 dth_3_213 1.382309853962949e-6
 da_3_213 dda_3_213 -1e0
 t_3_213 COST 1e0
 t_3_213 absp_3_213 -1e0
 t_3_213 absm_3_213 -1e0
 th_3_214 dth_3_213 1e0
 th_3_214 dth_3_214 -1e0
 th_3_214 absp_3_214 1e0
 th_3_214 absm_3_214 -1e0
 da_3_214 dda_3_213 1e0
 da_3_214 dth_3_214 1.382309853962949e-6
 da_3_214 dda_3_214 -1e0
 t_3_214 COST 1e0
 t_3_214 absp_3_214 -1e0
 t_3_214 absm_3_214 -1e0
 th_3_215 dth_3_214 1e0
 th_3_215 dth_3_215 -1e0
 th_3_215 absp_3_215 1e0
 th_3_215 absm_3_215 -1e0
 da_3_215 dda_3_214 1e0
 da_3_215 dth_3_215 1.382309853962949e-6
 da_3_215 dda_3_215 -1e0
 t_3_215 COST 1e0
 t_3_215 absp_3_215 -1e0
 t_3_215 absm_3_215 -1e0
 th_3_216 dth_3_215 1e0
 th_3_216 dth_3_216 -1e0
 th_3_216 absp_3_216 1e0
 th_3_216 absm_3_216 -1e0
 da_3_216 dda_3_215 1e0
 da_3_216 dth_3_216 1.382309853962949e-6
 da_3_216 dda_3_216 -1e0
 t_3_216 COST 1e0
 t_3_216 absp_3_216 -1e0
 t_3_216 absm_3_216 -1e0
 th_3_217 dth_3_216 1e0
 th_3_217 dth_3_217 -1e0
 th_3_217 absp_3_217 1e0
 th_3_217 absm_3_217 -1e0
 da_3_217 dda_3_216 1e0
 da_3_217 dth_3_217 1.382309853962949e-6
 da_3_217 dda_3_217 -1e0
 t_3_217 COST 1e0
 t_3_217 absp_3_217 -1e0
 t_3_217 absm_3_217 -1e0
 th_3_218 dth_3_217 1e0
 th_3_218 dth_3_218 -1e0
 th_3_218 absp_3_218 1e0
 th_3_218 absm_3_218 -1e0
 da_3_218 dda_3_217 1e0
 da_3_218 dth_3_218 1.382309853962949e-6
 da_3_218 dda_3_218 -1e0
 t_3_218 COST 1e0
 t_3_218 absp_3_218 -1e0
 t_3_218 absm_3_218 -1e0
 th_3_219 dth_3_218 1e0
 th_3_219 dth_3_219 -1e0
 th_3_219 absp_3_219 1e0
 th_3_219 absm_3_219 -1e0
 da_3_219 dda_3_218 1e0
 da_3_219 dth_3_219 1.382309853962949e-6
 da_3_219 dda_3_219 -1e0
 t_3_219 COST 1e0
 t_3_219 absp_3_219 -1e0
 t_3_219 absm_3_219 -1e0
 th_3_220 dth_3_219 1e0
 th_3_220 dth_3_220 -1e0
 th_3_220 absp_3_220 1e0
 th_3_220 absm_3_220 -1e0
 da_3_220 dda_3_219 1e0
 da_3_220 dth_3_220 1.382309853962949e-6
 da_3_220 dda_3_220 -1e0
 t_3_220 COST 1e0
 t_3_220 absp_3_220 -1e0
 t_3_220 absm_3_220 -1e0
 th_3_221 dth_3_220 1e0
 th_3_221 dth_3_221 -1e0
 th_3_221 absp_3_221 1e0
 th_3_221 absm_3_221 -1e0
 da_3_221 dda_3_220 1e0
 da_3_221 dth_3_221 1.382309853962949e-6
 da_3_221 dda_3_221 -1e0
 t_3_221 COST 1e0
 t_3_221 absp_3_221 -1e0
 t_3_221 absm_3_221 -1e0
 th_3_222 dth_3_221 1e0
 th_3_222 dth_3_222 -1e0
 th_3_222 absp_3_222 1e0
 th_3_222 absm_3_222 -1e0
 da_3_222 dda_3_221 1e0
 da_3_222 dth_3_222 1.382309853962949e-6
 da_3_222 dda_3_222 -1e0
 t_3_222 COST 1e0
 t_3_222 absp_3_222 -1e0
 t_3_222 absm_3_222 -1e0
 th_3_223 dth_3_222 1e0
 th_3_223 dth_3_223 -1e0
 th_3_223 absp_3_223 1e0
 th_3_223 absm_3_223 -1e0
 da_3_223 dda_3_222 1e0
 da_3_223 dth_3_223 1.382309853962949e-6
 da_3_223 dda_3_223 -1e0
 t_3_223 COST 1e0
 t_3_223 absp_3_223 -1e0
 t_3_223 absm_3_223 -1e0
 th_3_224 dth_3_223 1e0
 th_3_224 dth_3_224 -1e0
 th_3_224 absp_3_224 1e0
 th_3_224 absm_3_224 -1e0
 da_3_224 dda_3_223 1e0
 da_3_224 dth_3_224 1.382309853962949e-6
 da_3_224 dda_3_224 -1e0
 t_3_224 COST 1e0
 t_3_224 absp_3_224 -1e0
 t_3_224 absm_3_224 -1e0
 th_3_225 dth_3_224 1e0
 th_3_225 dth_3_225 -1e0
 th_3_225 absp_3_225 1e0
 th_3_225 absm_3_225 -1e0
 da_3_225 dda_3_224 1e0
 da_3_225 dth_3_225 1.382309853962949e-6
 da_3_225 dda_3_225 -1e0
 t_3_225 COST 1e0
 t_3_225 absp_3_225 -1e0
 t_3_225 absm_3_225 -1e0
 th_3_226 dth_3_225 1e0
 th_3_226 dth_3_226 -1e0
 th_3_226 absp_3_226 1e0
 th_3_226 absm_3_226 -1e0
 da_3_226 dda_3_225 1e0
 da_3_226 dth_3_226 1.382309853962949e-6
 da_3_226 dda_3_226 -1e0
 t_3_226 COST 1e0
 t_3_226 absp_3_226 -1e0
 t_3_226 absm_3_226 -1e0
 th_3_227 dth_3_226 1e0
 th_3_227 dth_3_227 -1e0
 th_3_227 absp_3_227 1e0
 th_3_227 absm_3_227 -1e0
 da_3_227 dda_3_226 1e0
 da_3_227 dth_3_227 1.382309853962949e-6
 da_3_227 dda_3_227 -1e0
 t_3_227 COST 1e0
 t_3_227 absp_3_227 -1e0
 t_3_227 absm_3_227 -1e0
 th_3_228 dth_3_227 1e0
 th_3_228 dth_3_228 -1e0
 th_3_228 absp_3_228 1e0
 th_3_228 absm_3_228 -1e0
 da_3_228 dda_3_227 1e0
 da_3_228 dth_3_228 1.382309853962949e-6
 da_3_228 dda_3_228 -1e0
 t_3_228 COST 1e0
 t_3_228 absp_3_228 -1e0
 t_3_228 absm_3_228 -1e0
 th_3_229 dth_3_228 1e0
 th_3_229 dth_3_229 -1e0
 th_3_229 absp_3_229 1e0
 th_3_229 absm_3_229 -1e0
 da_3_229 dda_3_228 1e0
 da_3_229 dth_3_229 1.382309853962949e-6
 da_3_229 dda_3_229 -1e0
 t_3_229 COST 1e0
 t_3_229 absp_3_229 -1e0
 t_3_229 absm_3_229 -1e0
 th_3_230 dth_3_229 1e0
 th_3_230 dth_3_230 -1e0
 th_3_230 absp_3_230 1e0
 th_3_230 absm_3_230 -1e0
 da_3_230 dda_3_229 1e0
 da_3_230 dth_3_230 1.382309853962949e-6
 da_3_230 dda_3_230 -1e0
 t_3_230 COST 1e0
 t_3_230 absp_3_230 -1e0
 t_3_230 absm_3_230 -1e0
 th_3_231 dth_3_230 1e0
 th_3_231 dth_3_231 -1e0
 th_3_231 absp_3_231 1e0
 th_3_231 absm_3_231 -1e0
 da_3_231 dda_3_230 1e0
 da_3_231 dth_3_231 1.382309853962949e-6
 da_3_231 dda_3_231 -1e0
 t_3_231 COST 1e0
 t_3_231 absp_3_231 -1e0
 t_3_231 absm_3_231 -1e0
 th_3_232 dth_3_231 1e0
 th_3_232 dth_3_232 -1e0
 th_3_232 absp_3_232 1e0
 th_3_232 absm_3_232 -1e0
 da_3_232 dda_3_231 1e0
 da_3_232 dth_3_232 1.382309853962949e-6
 da_3_232 dda_3_232 -1e0
 t_3_232 COST 1e0
 t_3_232 absp_3_232 -1e0
 t_3_232 absm_3_232 -1e0
 th_3_233 dth_3_232 1e0
 th_3_233 dth_3_233 -1e0
 th_3_233 absp_3_233 1e0
 th_3_233 absm_3_233 -1e0
 da_3_233 dda_3_232 1e0
 da_3_233 dth_3_233 1.382309853962949e-6
 da_3_233 dda_3_233 -1e0
 t_3_233 COST 1e0
 t_3_233 absp_3_233 -1e0
 t_3_233 absm_3_233 -1e0
 th_3_234 dth_3_233 1e0
 th_3_234 dth_3_234 -1e0
 th_3_234 absp_3_234 1e0
 th_3_234 absm_3_234 -1e0
 da_3_234 dda_3_233 1e0
 da_3_234 dth_3_234 1.382309853962949e-6
 da_3_234 dda_3_234 -1e0
 t_3_234 COST 1e0
 t_3_234 absp_3_234 -1e0
 t_3_234 absm_3_234 -1e0
 th_3_235 dth_3_234 1e0
 th_3_235 dth_3_235 -1e0
 th_3_235 absp_3_235 1e0
 th_3_235 absm_3_235 -1e0
 da_3_235 dda_3_234 1e0
 da_3_235 dth_3_235 1.382309853962949e-6
 da_3_235 dda_3_235 -1e0
 t_3_235 COST 1e0
 t_3_235 absp_3_235 -1e0
 t_3_235 absm_3_235 -1e0
 th_3_236 dth_3_235 1e0
 th_3_236 dth_3_236 -1e0
 th_3_236 absp_3_236 1e0
 th_3_236 absm_3_236 -1e0
 da_3_236 dda_3_235 1e0
 da_3_236 dth_3_236 1.382309853962949e-6
 da_3_236 dda_3_236 -1e0
 t_3_236 COST 1e0
 t_3_236 absp_3_236 -1e0
 t_3_236 absm_3_236 -1e0
 th_3_237 dth_3_236 1e0
 th_3_237 dth_3_237 -1e0
 th_3_237 absp_3_237 1e0
 th_3_237 absm_3_237 -1e0
 da_3_237 dda_3_236 1e0
 da_3_237 dth_3_237 1.382309853962949e-6
 da_3_237 dda_3_237 -1e0
 t_3_237 COST 1e0
 t_3_237 absp_3_237 -1e0
 t_3_237 absm_3_237 -1e0
 th_3_238 dth_3_237 1e0
 th_3_238 dth_3_238 -1e0
 th_3_238 absp_3_238 1e0
 th_3_238 absm_3_238 -1e0
 da_3_238 dda_3_237 1e0
 da_3_238 dth_3_238 1.382309853962949e-6
 da_3_238 dda_3_238 -1e0
 t_3_238 COST 1e0
 t_3_238 absp_3_238 -1e0
 t_3_238 absm_3_238 -1e0
 th_3_239 dth_3_238 1e0
 th_3_239 dth_3_239 -1e0
 th_3_239 absp_3_239 1e0
 th_3_239 absm_3_239 -1e0
 da_3_239 dda_3_238 1e0
 da_3_239 dth_3_239 1.382309853962949e-6
 da_3_239 dda_3_239 -1e0
 t_3_239 COST 1e0
 t_3_239 absp_3_239 -1e0
 t_3_239 absm_3_239 -1e0
 th_3_240 dth_3_239 1e0
 th_3_240 dth_3_240 -1e0
 th_3_240 absp_3_240 1e0
 th_3_240 absm_3_240 -1e0
 da_3_240 dda_3_239 1e0
 da_3_240 dth_3_240 1.382309853962949e-6
 da_3_240 dda_3_240 -1e0
 t_3_240 COST 1e0
 t_3_240 absp_3_240 -1e0
 t_3_240 absm_3_240 -1e0
 th_3_241 dth_3_240 1e0
 th_3_241 dth_3_241 -1e0
 th_3_241 absp_3_241 1e0
 th_3_241 absm_3_241 -1e0
 da_3_241 dda_3_240 1e0
 da_3_241 dth_3_241 1.382309853962949e-6
 da_3_241 dda_3_241 -1e0
 t_3_241 COST 1e0
 t_3_241 absp_3_241 -1e0
 t_3_241 absm_3_241 -1e0
 th_3_242 dth_3_241 1e0
 th_3_242 dth_3_242 -1e0
 th_3_242 absp_3_242 1e0
 th_3_242 absm_3_242 -1e0
 da_3_242 dda_3_241 1e0
 da_3_242 dth_3_242 1.382309853962949e-6
 da_3_242 dda_3_242 -1e0
 t_3_242 COST 1e0
 t_3_242 absp_3_242 -1e0
 t_3_242 absm_3_242 -1e0
 th_3_243 dth_3_242 1e0
 th_3_243 dth_3_243 -1e0
 th_3_243 absp_3_243 1e0
 th_3_243 absm_3_243 -1e0
 da_3_243 dda_3_242 1e0
 da_3_243 dth_3_243 1.382309853962949e-6
 da_3_243 dda_3_243 -1e0
 t_3_243 COST 1e0
 t_3_243 absp_3_243 -1e0
 t_3_243 absm_3_243 -1e0
 th_3_244 dth_3_243 1e0
 th_3_244 dth_3_244 -1e0
 th_3_244 absp_3_244 1e0
 th_3_244 absm_3_244 -1e0
 da_3_244 dda_3_243 1e0
 da_3_244 dth_3_244 1.382309853962949e-6
 da_3_244 dda_3_244 -1e0
 t_3_244 COST 1e0
 t_3_244 absp_3_244 -1e0
 t_3_244 absm_3_244 -1e0
 th_3_245 dth_3_244 1e0
 th_3_245 dth_3_245 -1e0
 th_3_245 absp_3_245 1e0
 th_3_245 absm_3_245 -1e0
 da_3_245 dda_3_244 1e0
 da_3_245 dth_3_245 1.382309853962949e-6
 da_3_245 dda_3_245 -1e0
 t_3_245 COST 1e0
 t_3_245 absp_3_245 -1e0
 t_3_245 absm_3_245 -1e0
 th_3_246 dth_3_245 1e0
 th_3_246 dth_3_246 -1e0
 th_3_246 absp_3_246 1e0
 th_3_246 absm_3_246 -1e0
 da_3_246 dda_3_245 1e0
 da_3_246 dth_3_246 1.382309853962949e-6
 da_3_246 dda_3_246 -1e0
 t_3_246 COST 1e0
 t_3_246 absp_3_246 -1e0
 t_3_246 absm_3_246 -1e0
 th_3_247 dth_3_246 1e0
 th_3_247 dth_3_247 -1e0
 th_3_247 absp_3_247 1e0
 th_3_247 absm_3_247 -1e0
 da_3_247 dda_3_246 1e0
 da_3_247 dth_3_247 1.382309853962949e-6
 da_3_247 dda_3_247 -1e0
 t_3_247 COST 1e0
 t_3_247 absp_3_247 -1e0
 t_3_247 absm_3_247 -1e0
 th_3_248 dth_3_247 1e0
 th_3_248 dth_3_248 -1e0
 th_3_248 absp_3_248 1e0
 th_3_248 absm_3_248 -1e0
 da_3_248 dda_3_247 1e0
 da_3_248 dth_3_248 1.382309853962949e-6
 da_3_248 dda_3_248 -1e0
 t_3_248 COST 1e0
 t_3_248 absp_3_248 -1e0
 t_3_248 absm_3_248 -1e0
 th_3_249 dth_3_248 1e0
 th_3_249 dth_3_249 -1e0
 th_3_249 absp_3_249 1e0
 th_3_249 absm_3_249 -1e0
 da_3_249 dda_3_248 1e0
 da_3_249 dth_3_249 1.382309853962949e-6
 da_3_249 dda_3_249 -1e0
 t_3_249 COST 1e0
 t_3_249 absp_3_249 -1e0
 t_3_249 absm_3_249 -1e0
 th_3_250 dth_3_249 1e0
 th_3_250 dth_3_250 -1e0
 th_3_250 absp_3_250 1e0
 th_3_250 absm_3_250 -1e0
 da_3_250 dda_3_249 1e0
 da_3_250 dth_3_250 1.382309853962949e-6
 da_3_250 dda_3_250 -1e0
 t_3_250 COST 1e0
 t_3_250 absp_3_250 -1e0
 t_3_250 absm_3_250 -1e0
 th_3_251 dth_3_250 1e0
 th_3_251 dth_3_251 -1e0
 th_3_251 absp_3_251 1e0
 th_3_251 absm_3_251 -1e0
 da_3_251 dda_3_250 1e0
 da_3_251 dth_3_251 1.382309853962949e-6
 da_3_251 dda_3_251 -1e0
 t_3_251 COST 1e0
 t_3_251 absp_3_251 -1e0
 t_3_251 absm_3_251 -1e0
 th_3_252 dth_3_251 1e0
 th_3_252 dth_3_252 -1e0
 th_3_252 absp_3_252 1e0
 th_3_252 absm_3_252 -1e0
 da_3_252 dda_3_251 1e0
 da_3_252 dth_3_252 1.382309853962949e-6
 da_3_252 dda_3_252 -1e0
 t_3_252 COST 1e0
 t_3_252 absp_3_252 -1e0
 t_3_252 absm_3_252 -1e0
 th_3_253 dth_3_252 1e0
 th_3_253 dth_3_253 -1e0
 th_3_253 absp_3_253 1e0
 th_3_253 absm_3_253 -1e0
 da_3_253 dda_3_252 1e0
 da_3_253 dth_3_253 1.382309853962949e-6
 da_3_253 dda_3_253 -1e0
 t_3_253 COST 1e0
 t_3_253 absp_3_253 -1e0
 t_3_253 absm_3_253 -1e0
 th_3_254 dth_3_253 1e0
 th_3_254 dth_3_254 -1e0
 th_3_254 absp_3_254 1e0
 th_3_254 absm_3_254 -1e0
 da_3_254 dda_3_253 1e0
 da_3_254 dth_3_254 1.382309853962949e-6
 da_3_254 dda_3_254 -1e0
 t_3_254 COST 1e0
 t_3_254 absp_3_254 -1e0
 t_3_254 absm_3_254 -1e0
 th_3_255 dth_3_254 1e0
 th_3_255 dth_3_255 -1e0
 th_3_255 absp_3_255 1e0
 th_3_255 absm_3_255 -1e0
 da_3_255 dda_3_254 1e0
 da_3_255 dth_3_255 1.382309853962949e-6
 da_3_255 dda_3_255 -1e0
 t_3_255 COST 1e0
 t_3_255 absp_3_255 -1e0
 t_3_255 absm_3_255 -1e0
 th_3_256 dth_3_255 1e0
 th_3_256 dth_3_256 -1e0
 th_3_256 absp_3_256 1e0
 th_3_256 absm_3_256 -1e0
 da_3_256 dda_3_255 1e0
 da_3_256 dth_3_256 1.382309853962949e-6
 da_3_256 dda_3_256 -1e0
 t_3_256 COST 1e0
 t_3_256 absp_3_256 -1e0
 t_3_256 absm_3_256 -1e0
 th_3_257 dth_3_256 1e0
 th_3_257 dth_3_257 -1e0
 th_3_257 absp_3_257 1e0
 th_3_257 absm_3_257 -1e0
 da_3_257 dda_3_256 1e0
 da_3_257 dth_3_257 1.382309853962949e-6
 da_3_257 dda_3_257 -1e0
 t_3_257 COST 1e0
 t_3_257 absp_3_257 -1e0
 t_3_257 absm_3_257 -1e0
 th_3_258 dth_3_257 1e0
 th_3_258 dth_3_258 -1e0
 th_3_258 absp_3_258 1e0
 th_3_258 absm_3_258 -1e0
 da_3_258 dda_3_257 1e0
 da_3_258 dth_3_258 1.382309853962949e-6
 da_3_258 dda_3_258 -1e0
 t_3_258 COST 1e0
 t_3_258 absp_3_258 -1e0
 t_3_258 absm_3_258 -1e0
 th_3_259 dth_3_258 1e0
 th_3_259 dth_3_259 -1e0
 th_3_259 absp_3_259 1e0
 th_3_259 absm_3_259 -1e0
 da_3_259 dda_3_258 1e0
 da_3_259 dth_3_259 1.382309853962949e-6
 da_3_259 dda_3_259 -1e0
 t_3_259 COST 1e0
 t_3_259 absp_3_259 -1e0
 t_3_259 absm_3_259 -1e0
 th_3_260 dth_3_259 1e0
 th_3_260 dth_3_260 -1e0
 th_3_260 absp_3_260 1e0
 th_3_260 absm_3_260 -1e0
 da_3_260 dda_3_259 1e0
 da_3_260 dth_3_260 1.382309853962949e-6
 da_3_260 dda_3_260 -1e0
 t_3_260 COST 1e0
 t_3_260 absp_3_260 -1e0
 t_3_260 absm_3_260 -1e0
 th_3_261 dth_3_260 1e0
 th_3_261 dth_3_261 -1e0
 th_3_261 absp_3_261 1e0
 th_3_261 absm_3_261 -1e0
 da_3_261 dda_3_260 1e0
 da_3_261 dth_3_261 1.382309853962949e-6
 da_3_261 dda_3_261 -1e0
 t_3_261 COST 1e0
 t_3_261 absp_3_261 -1e0
 t_3_261 absm_3_261 -1e0
 th_3_262 dth_3_261 1e0
 th_3_262 dth_3_262 -1e0
 th_3_262 absp_3_262 1e0
 th_3_262 absm_3_262 -1e0
 da_3_262 dda_3_261 1e0
 da_3_262 dth_3_262 1.382309853962949e-6
 da_3_262 dda_3_262 -1e0
 t_3_262 COST 1e0
 t_3_262 absp_3_262 -1e0
 t_3_262 absm_3_262 -1e0
 th_3_263 dth_3_262 1e0
 th_3_263 dth_3_263 -1e0
 th_3_263 absp_3_263 1e0
 th_3_263 absm_3_263 -1e0
 da_3_263 dda_3_262 1e0
 da_3_263 dth_3_263 1.382309853962949e-6
 da_3_263 dda_3_263 -1e0
 t_3_263 COST 1e0
 t_3_263 absp_3_263 -1e0
 t_3_263 absm_3_263 -1e0
 th_3_264 dth_3_263 1e0
 th_3_264 dth_3_264 -1e0
 th_3_264 absp_3_264 1e0
 th_3_264 absm_3_264 -1e0
 da_3_264 dda_3_263 1e0
 da_3_264 dth_3_264 1.382309853962949e-6
 da_3_264 dda_3_264 -1e0
 t_3_264 COST 1e0
 t_3_264 absp_3_264 -1e0
 t_3_264 absm_3_264 -1e0
 th_3_265 dth_3_264 1e0
 th_3_265 dth_3_265 -1e0
 th_3_265 absp_3_265 1e0
 th_3_265 absm_3_265 -1e0
 da_3_265 dda_3_264 1e0
 da_3_265 dth_3_265 1.382309853962949e-6
 da_3_265 dda_3_265 -1e0
 t_3_265 COST 1e0
 t_3_265 absp_3_265 -1e0
 t_3_265 absm_3_265 -1e0
 th_3_266 dth_3_265 1e0
 th_3_266 dth_3_266 -1e0
 th_3_266 absp_3_266 1e0
 th_3_266 absm_3_266 -1e0
 da_3_266 dda_3_265 1e0
 da_3_266 dth_3_266 1.382309853962949e-6
 da_3_266 dda_3_266 -1e0
 t_3_266 COST 1e0
 t_3_266 absp_3_266 -1e0
 t_3_266 absm_3_266 -1e0
 th_3_267 dth_3_266 1e0
 th_3_267 dth_3_267 -1e0
 th_3_267 absp_3_267 1e0
 th_3_267 absm_3_267 -1e0
 da_3_267 dda_3_266 1e0
 da_3_267 dth_3_267 1.382309853962949e-6
 da_3_267 dda_3_267 -1e0
 t_3_267 COST 1e0
 t_3_267 absp_3_267 -1e0
 t_3_267 absm_3_267 -1e0
 th_3_268 dth_3_267 1e0
 th_3_268 dth_3_268 -1e0
 th_3_268 absp_3_268 1e0
 th_3_268 absm_3_268 -1e0
 da_3_268 dda_3_267 1e0
 da_3_268 dth_3_268 1.382309853962949e-6
 da_3_268 dda_3_268 -1e0
 t_3_268 COST 1e0
 t_3_268 absp_3_268 -1e0
 t_3_268 absm_3_268 -1e0
 th_3_269 dth_3_268 1e0
 th_3_269 dth_3_269 -1e0
 th_3_269 absp_3_269 1e0
 th_3_269 absm_3_269 -1e0
 da_3_269 dda_3_268 1e0
 da_3_269 dth_3_269 1.382309853962949e-6
 da_3_269 dda_3_269 -1e0
 t_3_269 COST 1e0
 t_3_269 absp_3_269 -1e0
 t_3_269 absm_3_269 -1e0
 th_3_270 dth_3_269 1e0
 th_3_270 dth_3_270 -1e0
 th_3_270 absp_3_270 1e0
 th_3_270 absm_3_270 -1e0
 da_3_270 dda_3_269 1e0
 da_3_270 dth_3_270 1.382309853962949e-6
 da_3_270 dda_3_270 -1e0
 t_3_270 COST 1e0
 t_3_270 absp_3_270 -1e0
 t_3_270 absm_3_270 -1e0
 th_3_271 dth_3_270 1e0
 th_3_271 dth_3_271 -1e0
 th_3_271 absp_3_271 1e0
 th_3_271 absm_3_271 -1e0
 da_3_271 dda_3_270 1e0
 da_3_271 dth_3_271 1.382309853962949e-6
 da_3_271 dda_3_271 -1e0
 t_3_271 COST 1e0
 t_3_271 absp_3_271 -1e0
 t_3_271 absm_3_271 -1e0
 th_3_272 dth_3_271 1e0
 th_3_272 dth_3_272 -1e0
 th_3_272 absp_3_272 1e0
 th_3_272 absm_3_272 -1e0
 da_3_272 dda_3_271 1e0
 da_3_272 dth_3_272 1.382309853962949e-6
 da_3_272 dda_3_272 -1e0
 t_3_272 COST 1e0
 t_3_272 absp_3_272 -1e0
 t_3_272 absm_3_272 -1e0
 th_3_273 dth_3_272 1e0
 th_3_273 dth_3_273 -1e0
 th_3_273 absp_3_273 1e0
 th_3_273 absm_3_273 -1e0
 da_3_273 dda_3_272 1e0
 da_3_273 dth_3_273 1.382309853962949e-6
 da_3_273 dda_3_273 -1e0
 t_3_273 COST 1e0
 t_3_273 absp_3_273 -1e0
 t_3_273 absm_3_273 -1e0
 th_3_274 dth_3_273 1e0
 th_3_274 dth_3_274 -1e0
 th_3_274 absp_3_274 1e0
 th_3_274 absm_3_274 -1e0
 da_3_274 dda_3_273 1e0
 da_3_274 dth_3_274 1.382309853962949e-6
 da_3_274 dda_3_274 -1e0
 t_3_274 COST 1e0
 t_3_274 absp_3_274 -1e0
 t_3_274 absm_3_274 -1e0
 th_3_275 dth_3_274 1e0
 th_3_275 dth_3_275 -1e0
 th_3_275 absp_3_275 1e0
 th_3_275 absm_3_275 -1e0
 da_3_275 dda_3_274 1e0
 da_3_275 dth_3_275 1.382309853962949e-6
 da_3_275 dda_3_275 -1e0
 t_3_275 COST 1e0
 t_3_275 absp_3_275 -1e0
 t_3_275 absm_3_275 -1e0
 th_3_276 dth_3_275 1e0
 th_3_276 dth_3_276 -1e0
 th_3_276 absp_3_276 1e0
 th_3_276 absm_3_276 -1e0
 da_3_276 dda_3_275 1e0
 da_3_276 dth_3_276 1.382309853962949e-6
 da_3_276 dda_3_276 -1e0
 t_3_276 COST 1e0
 t_3_276 absp_3_276 -1e0
 t_3_276 absm_3_276 -1e0
 th_3_277 dth_3_276 1e0
 th_3_277 dth_3_277 -1e0
 th_3_277 absp_3_277 1e0
 th_3_277 absm_3_277 -1e0
 da_3_277 dda_3_276 1e0
 da_3_277 dth_3_277 1.382309853962949e-6
 da_3_277 dda_3_277 -1e0
 t_3_277 COST 1e0
 t_3_277 absp_3_277 -1e0
 t_3_277 absm_3_277 -1e0
 th_3_278 dth_3_277 1e0
 th_3_278 dth_3_278 -1e0
 th_3_278 absp_3_278 1e0
 th_3_278 absm_3_278 -1e0
 da_3_278 dda_3_277 1e0
 da_3_278 dth_3_278 1.382309853962949e-6
 da_3_278 dda_3_278 -1e0
 t_3_278 COST 1e0
 t_3_278 absp_3_278 -1e0
 t_3_278 absm_3_278 -1e0
 th_3_279 dth_3_278 1e0
 th_3_279 dth_3_279 -1e0
 th_3_279 absp_3_279 1e0
 th_3_279 absm_3_279 -1e0
 da_3_279 dda_3_278 1e0
 da_3_279 dth_3_279 1.382309853962949e-6
 da_3_279 dda_3_279 -1e0
 t_3_279 COST 1e0
 t_3_279 absp_3_279 -1e0
 t_3_279 absm_3_279 -1e0
 th_3_280 dth_3_279 1e0
 th_3_280 dth_3_280 -1e0
 th_3_280 absp_3_280 1e0
 th_3_280 absm_3_280 -1e0
 da_3_280 dda_3_279 1e0
 da_3_280 dth_3_280 1.382309853962949e-6
 da_3_280 dda_3_280 -1e0
 t_3_280 COST 1e0
 t_3_280 absp_3_280 -1e0
 t_3_280 absm_3_280 -1e0
 th_3_281 dth_3_280 1e0
 th_3_281 dth_3_281 -1e0
 th_3_281 absp_3_281 1e0
 th_3_281 absm_3_281 -1e0
 da_3_281 dda_3_280 1e0
 da_3_281 dth_3_281 1.382309853962949e-6
 da_3_281 dda_3_281 -1e0
 t_3_281 COST 1e0
 t_3_281 absp_3_281 -1e0
 t_3_281 absm_3_281 -1e0
 th_3_282 dth_3_281 1e0
 th_3_282 dth_3_282 -1e0
 th_3_282 absp_3_282 1e0
 th_3_282 absm_3_282 -1e0
 da_3_282 dda_3_281 1e0
 da_3_282 dth_3_282 1.382309853962949e-6
 da_3_282 dda_3_282 -1e0
 t_3_282 COST 1e0
 t_3_282 absp_3_282 -1e0
 t_3_282 absm_3_282 -1e0
 th_3_283 dth_3_282 1e0
 th_3_283 dth_3_283 -1e0
 th_3_283 absp_3_283 1e0
 th_3_283 absm_3_283 -1e0
 da_3_283 dda_3_282 1e0
 da_3_283 dth_3_283 1.382309853962949e-6
 da_3_283 dda_3_283 -1e0
 t_3_283 COST 1e0
 t_3_283 absp_3_283 -1e0
 t_3_283 absm_3_283 -1e0
 th_3_284 dth_3_283 1e0
 th_3_284 dth_3_284 -1e0
 th_3_284 absp_3_284 1e0
 th_3_284 absm_3_284 -1e0
 da_3_284 dda_3_283 1e0
 da_3_284 dth_3_284 1.382309853962949e-6
 da_3_284 dda_3_284 -1e0
 t_3_284 COST 1e0
 t_3_284 absp_3_284 -1e0
 t_3_284 absm_3_284 -1e0
 th_3_285 dth_3_284 1e0
 th_3_285 dth_3_285 -1e0
 th_3_285 absp_3_285 1e0
 th_3_285 absm_3_285 -1e0
 da_3_285 dda_3_284 1e0
 da_3_285 dth_3_285 1.382309853962949e-6
 da_3_285 dda_3_285 -1e0
 t_3_285 COST 1e0
 t_3_285 absp_3_285 -1e0
 t_3_285 absm_3_285 -1e0
 th_3_286 dth_3_285 1e0
 th_3_286 dth_3_286 -1e0
 th_3_286 absp_3_286 1e0
 th_3_286 absm_3_286 -1e0
 da_3_286 dda_3_285 1e0
 da_3_286 dth_3_286 1.382309853962949e-6
 da_3_286 dda_3_286 -1e0
 t_3_286 COST 1e0
 t_3_286 absp_3_286 -1e0
 t_3_286 absm_3_286 -1e0
 th_3_287 dth_3_286 1e0
 th_3_287 dth_3_287 -1e0
 th_3_287 absp_3_287 1e0
 th_3_287 absm_3_287 -1e0
 da_3_287 dda_3_286 1e0
 da_3_287 dth_3_287 1.382309853962949e-6
 da_3_287 dda_3_287 -1e0
 t_3_287 COST 1e0
 t_3_287 absp_3_287 -1e0
 t_3_287 absm_3_287 -1e0
 th_3_288 dth_3_287 1e0
 th_3_288 dth_3_288 -1e0
 th_3_288 absp_3_288 1e0
 th_3_288 absm_3_288 -1e0
 da_3_288 dda_3_287 1e0
 da_3_288 dth_3_288 1.382309853962949e-6
 da_3_288 dda_3_288 -1e0
 t_3_288 COST 1e0
 t_3_288 absp_3_288 -1e0
 t_3_288 absm_3_288 -1e0
 th_3_289 dth_3_288 1e0
 th_3_289 dth_3_289 -1e0
 th_3_289 absp_3_289 1e0
 th_3_289 absm_3_289 -1e0
 da_3_289 dda_3_288 1e0
 da_3_289 dth_3_289 1.382309853962949e-6
 da_3_289 dda_3_289 -1e0
 t_3_289 COST 1e0
 t_3_289 absp_3_289 -1e0
 t_3_289 absm_3_289 -1e0
 th_3_290 dth_3_289 1e0
 th_3_290 dth_3_290 -1e0
 th_3_290 absp_3_290 1e0
 th_3_290 absm_3_290 -1e0
 da_3_290 dda_3_289 1e0
 da_3_290 dth_3_290 1.382309853962949e-6
 da_3_290 dda_3_290 -1e0
 t_3_290 COST 1e0
 t_3_290 absp_3_290 -1e0
 t_3_290 absm_3_290 -1e0
 th_3_291 dth_3_290 1e0
 th_3_291 dth_3_291 -1e0
 th_3_291 absp_3_291 1e0
 th_3_291 absm_3_291 -1e0
 da_3_291 dda_3_290 1e0
 da_3_291 dth_3_291 1.382309853962949e-6
 da_3_291 dda_3_291 -1e0
 t_3_291 COST 1e0
 t_3_291 absp_3_291 -1e0
 t_3_291 absm_3_291 -1e0
 th_3_292 dth_3_291 1e0
 th_3_292 dth_3_292 -1e0
 th_3_292 absp_3_292 1e0
 th_3_292 absm_3_292 -1e0
 da_3_292 dda_3_291 1e0
 da_3_292 dth_3_292 1.382309853962949e-6
 da_3_292 dda_3_292 -1e0
 t_3_292 COST 1e0
 t_3_292 absp_3_292 -1e0
 t_3_292 absm_3_292 -1e0
 th_3_293 dth_3_292 1e0
 th_3_293 dth_3_293 -1e0
 th_3_293 absp_3_293 1e0
 th_3_293 absm_3_293 -1e0
 da_3_293 dda_3_292 1e0
 da_3_293 dth_3_293 1.382309853962949e-6
 da_3_293 dda_3_293 -1e0
 t_3_293 COST 1e0
 t_3_293 absp_3_293 -1e0
 t_3_293 absm_3_293 -1e0
 th_3_294 dth_3_293 1e0
 th_3_294 dth_3_294 -1e0
 th_3_294 absp_3_294 1e0
 th_3_294 absm_3_294 -1e0
 da_3_294 dda_3_293 1e0
 da_3_294 dth_3_294 1.382309853962949e-6
 da_3_294 dda_3_294 -1e0
 t_3_294 COST 1e0
 t_3_294 absp_3_294 -1e0
 t_3_294 absm_3_294 -1e0
 th_3_295 dth_3_294 1e0
 th_3_295 dth_3_295 -1e0
 th_3_295 absp_3_295 1e0
 th_3_295 absm_3_295 -1e0
 da_3_295 dda_3_294 1e0
 da_3_295 dth_3_295 1.382309853962949e-6
 da_3_295 dda_3_295 -1e0
 t_3_295 COST 1e0
 t_3_295 absp_3_295 -1e0
 t_3_295 absm_3_295 -1e0
 th_3_296 dth_3_295 1e0
 th_3_296 dth_3_296 -1e0
 th_3_296 absp_3_296 1e0
 th_3_296 absm_3_296 -1e0
 da_3_296 dda_3_295 1e0
 da_3_296 dth_3_296 1.382309853962949e-6
 da_3_296 dda_3_296 -1e0
 t_3_296 COST 1e0
 t_3_296 absp_3_296 -1e0
 t_3_296 absm_3_296 -1e0
 th_3_297 dth_3_296 1e0
 th_3_297 dth_3_297 -1e0
 th_3_297 absp_3_297 1e0
 th_3_297 absm_3_297 -1e0
 da_3_297 dda_3_296 1e0
 da_3_297 dth_3_297 1.382309853962949e-6
 da_3_297 dda_3_297 -1e0
 t_3_297 COST 1e0
 t_3_297 absp_3_297 -1e0
 t_3_297 absm_3_297 -1e0
 th_3_298 dth_3_297 1e0
 th_3_298 dth_3_298 -1e0
 th_3_298 absp_3_298 1e0
 th_3_298 absm_3_298 -1e0
 da_3_298 dda_3_297 1e0
 da_3_298 dth_3_298 1.382309853962949e-6
 da_3_298 dda_3_298 -1e0
 t_3_298 COST 1e0
 t_3_298 absp_3_298 -1e0
 t_3_298 absm_3_298 -1e0
 th_3_299 dth_3_298 1e0
 th_3_299 dth_3_299 -1e0
 th_3_299 absp_3_299 1e0
 th_3_299 absm_3_299 -1e0
 da_3_299 dda_3_298 1e0
 da_3_299 dth_3_299 1.382309853962949e-6
 da_3_299 dda_3_299 -1e0
 t_3_299 COST 1e0
 t_3_299 absp_3_299 -1e0
 t_3_299 absm_3_299 -1e0
 th_3_300 dth_3_299 1e0
 th_3_300 dth_3_300 -1e0
 th_3_300 absp_3_300 1e0
 th_3_300 absm_3_300 -1e0
 da_3_300 dda_3_299 1e0
 da_3_300 dth_3_300 1.382309853962949e-6
 da_3_300 dda_3_300 -1e0
 t_3_300 COST 1e0
 t_3_300 absp_3_300 -1e0
 t_3_300 absm_3_300 -1e0
 th_3_301 dth_3_300 1e0
 th_3_301 dth_3_301 -1e0
 th_3_301 absp_3_301 1e0
 th_3_301 absm_3_301 -1e0
 da_3_301 dda_3_300 1e0
 da_3_301 dth_3_301 1.382309853962949e-6
 da_3_301 dda_3_301 -1e0
 t_3_301 COST 1e0
 t_3_301 absp_3_301 -1e0
 t_3_301 absm_3_301 -1e0
 th_3_302 dth_3_301 1e0
 th_3_302 dth_3_302 -1e0
 th_3_302 absp_3_302 1e0
 th_3_302 absm_3_302 -1e0
 da_3_302 dda_3_301 1e0
 da_3_302 dth_3_302 1.382309853962949e-6
 da_3_302 dda_3_302 -1e0
 t_3_302 COST 1e0
 t_3_302 absp_3_302 -1e0
 t_3_302 absm_3_302 -1e0
 th_3_303 dth_3_302 1e0
 th_3_303 dth_3_303 -1e0
 th_3_303 absp_3_303 1e0
 th_3_303 absm_3_303 -1e0
 da_3_303 dda_3_302 1e0
 da_3_303 dth_3_303 1.382309853962949e-6
 da_3_303 dda_3_303 -1e0
 t_3_303 COST 1e0
 t_3_303 absp_3_303 -1e0
 t_3_303 absm_3_303 -1e0
 th_3_304 dth_3_303 1e0
 th_3_304 dth_3_304 -1e0
 th_3_304 absp_3_304 1e0
 th_3_304 absm_3_304 -1e0
 da_3_304 dda_3_303 1e0
 da_3_304 dth_3_304 1.382309853962949e-6
 da_3_304 dda_3_304 -1e0
 t_3_304 COST 1e0
 t_3_304 absp_3_304 -1e0
 t_3_304 absm_3_304 -1e0
 th_3_305 dth_3_304 1e0
 th_3_305 dth_3_305 -1e0
 th_3_305 absp_3_305 1e0
 th_3_305 absm_3_305 -1e0
 da_3_305 dda_3_304 1e0
 da_3_305 dth_3_305 1.382309853962949e-6
 da_3_305 dda_3_305 -1e0
 t_3_305 COST 1e0
 t_3_305 absp_3_305 -1e0
 t_3_305 absm_3_305 -1e0
 th_3_306 dth_3_305 1e0
 th_3_306 dth_3_306 -1e0
 th_3_306 absp_3_306 1e0
 th_3_306 absm_3_306 -1e0
 da_3_306 dda_3_305 1e0
 da_3_306 dth_3_306 1.382309853962949e-6
 da_3_306 dda_3_306 -1e0
 t_3_306 COST 1e0
 t_3_306 absp_3_306 -1e0
 t_3_306 absm_3_306 -1e0
 th_3_307 dth_3_306 1e0
 th_3_307 dth_3_307 -1e0
 th_3_307 absp_3_307 1e0
 th_3_307 absm_3_307 -1e0
 da_3_307 dda_3_306 1e0
 da_3_307 dth_3_307 1.382309853962949e-6
 da_3_307 dda_3_307 -1e0
 t_3_307 COST 1e0
 t_3_307 absp_3_307 -1e0
 t_3_307 absm_3_307 -1e0
 th_3_308 dth_3_307 1e0
 th_3_308 dth_3_308 -1e0
 th_3_308 absp_3_308 1e0
 th_3_308 absm_3_308 -1e0
 da_3_308 dda_3_307 1e0
 da_3_308 dth_3_308 1.382309853962949e-6
 da_3_308 dda_3_308 -1e0
 t_3_308 COST 1e0
 t_3_308 absp_3_308 -1e0
 t_3_308 absm_3_308 -1e0
 th_3_309 dth_3_308 1e0
 th_3_309 dth_3_309 -1e0
 th_3_309 absp_3_309 1e0
 th_3_309 absm_3_309 -1e0
 da_3_309 dda_3_308 1e0
 da_3_309 dth_3_309 1.382309853962949e-6
 da_3_309 dda_3_309 -1e0
 t_3_309 COST 1e0
 t_3_309 absp_3_309 -1e0
 t_3_309 absm_3_309 -1e0
 th_3_310 dth_3_309 1e0
 th_3_310 dth_3_310 -1e0
 th_3_310 absp_3_310 1e0
 th_3_310 absm_3_310 -1e0
 da_3_310 dda_3_309 1e0
 da_3_310 dth_3_310 1.382309853962949e-6
 da_3_310 dda_3_310 -1e0
 t_3_310 COST 1e0
 t_3_310 absp_3_310 -1e0
 t_3_310 absm_3_310 -1e0
 th_3_311 dth_3_310 1e0
 th_3_311 dth_3_311 -1e0
 th_3_311 absp_3_311 1e0
 th_3_311 absm_3_311 -1e0
 da_3_311 dda_3_310 1e0
 da_3_311 dth_3_311 1.382309853962949e-6
 da_3_311 dda_3_311 -1e0
 t_3_311 COST 1e0
 t_3_311 absp_3_311 -1e0
 t_3_311 absm_3_311 -1e0
 th_3_312 dth_3_311 1e0
 th_3_312 dth_3_312 -1e0
 th_3_312 absp_3_312 1e0
 th_3_312 absm_3_312 -1e0
 da_3_312 dda_3_311 1e0
 da_3_312 dth_3_312 1.382309853962949e-6
 da_3_312 dda_3_312 -1e0
 t_3_312 COST 1e0
 t_3_312 absp_3_312 -1e0
 t_3_312 absm_3_312 -1e0
 th_3_313 dth_3_312 1e0
 th_3_313 dth_3_313 -1e0
 th_3_313 absp_3_313 1e0
 th_3_313 absm_3_313 -1e0
 da_3_313 dda_3_312 1e0
 da_3_313 dth_3_313 1.382309853962949e-6
 da_3_313 dda_3_313 -1e0
 t_3_313 COST 1e0
 t_3_313 absp_3_313 -1e0
 t_3_313 absm_3_313 -1e0
 th_3_314 dth_3_313 1e0
 th_3_314 dth_3_314 -1e0
 th_3_314 absp_3_314 1e0
 th_3_314 absm_3_314 -1e0
 da_3_314 dda_3_313 1e0
 da_3_314 dth_3_314 1.382309853962949e-6
 da_3_314 dda_3_314 -1e0
 t_3_314 COST 1e0
 t_3_314 absp_3_314 -1e0
 t_3_314 absm_3_314 -1e0
 th_3_315 dth_3_314 1e0
 th_3_315 dth_3_315 -1e0
 th_3_315 absp_3_315 1e0
 th_3_315 absm_3_315 -1e0
 da_3_315 dda_3_314 1e0
 da_3_315 dth_3_315 1.382309853962949e-6
 da_3_315 dda_3_315 -1e0
 t_3_315 COST 1e0
 t_3_315 absp_3_315 -1e0
 t_3_315 absm_3_315 -1e0
 th_3_316 dth_3_315 1e0
 th_3_316 dth_3_316 -1e0
 th_3_316 absp_3_316 1e0
 th_3_316 absm_3_316 -1e0
 da_3_316 dda_3_315 1e0
 da_3_316 dth_3_316 1.382309853962949e-6
 da_3_316 dda_3_316 -1e0
 t_3_316 COST 1e0
 t_3_316 absp_3_316 -1e0
 t_3_316 absm_3_316 -1e0
 th_3_317 dth_3_316 1e0
 th_3_317 dth_3_317 -1e0
 th_3_317 absp_3_317 1e0
 th_3_317 absm_3_317 -1e0
 da_3_317 dda_3_316 1e0
 da_3_317 dth_3_317 1.382309853962949e-6
 da_3_317 dda_3_317 -1e0
 t_3_317 COST 1e0
 t_3_317 absp_3_317 -1e0
 t_3_317 absm_3_317 -1e0
 th_3_318 dth_3_317 1e0
 th_3_318 dth_3_318 -1e0
 th_3_318 absp_3_318 1e0
 th_3_318 absm_3_318 -1e0
 da_3_318 dda_3_317 1e0
 da_3_318 dth_3_318 1.382309853962949e-6
 da_3_318 dda_3_318 -1e0
 t_3_318 COST 1e0
 t_3_318 absp_3_318 -1e0
 t_3_318 absm_3_318 -1e0
 th_3_319 dth_3_318 1e0
 th_3_319 dth_3_319 -1e0
 th_3_319 absp_3_319 1e0
 th_3_319 absm_3_319 -1e0
 da_3_319 dda_3_318 1e0
 da_3_319 dth_3_319 1.382309853962949e-6
 da_3_319 dda_3_319 -1e0
 t_3_319 COST 1e0
 t_3_319 absp_3_319 -1e0
 t_3_319 absm_3_319 -1e0
 th_3_320 dth_3_319 1e0
 th_3_320 dth_3_320 -1e0
 th_3_320 absp_3_320 1e0
 th_3_320 absm_3_320 -1e0
 da_3_320 dda_3_319 1e0
 da_3_320 dth_3_320 1.382309853962949e-6
 da_3_320 dda_3_320 -1e0
 t_3_320 COST 1e0
 t_3_320 absp_3_320 -1e0
 t_3_320 absm_3_320 -1e0
 th_3_321 dth_3_320 1e0
 th_3_321 dth_3_321 -1e0
 th_3_321 absp_3_321 1e0
 th_3_321 absm_3_321 -1e0
 da_3_321 dda_3_320 1e0
 da_3_321 dth_3_321 1.382309853962949e-6
 da_3_321 dda_3_321 -1e0
 t_3_321 COST 1e0
 t_3_321 absp_3_321 -1e0
 t_3_321 absm_3_321 -1e0
 th_3_322 dth_3_321 1e0
 th_3_322 dth_3_322 -1e0
 th_3_322 absp_3_322 1e0
 th_3_322 absm_3_322 -1e0
 da_3_322 dda_3_321 1e0
 da_3_322 dth_3_322 1.382309853962949e-6
 da_3_322 dda_3_322 -1e0
 t_3_322 COST 1e0
 t_3_322 absp_3_322 -1e0
 t_3_322 absm_3_322 -1e0
 th_3_323 dth_3_322 1e0
 th_3_323 dth_3_323 -1e0
 th_3_323 absp_3_323 1e0
 th_3_323 absm_3_323 -1e0
 da_3_323 dda_3_322 1e0
 da_3_323 dth_3_323 1.382309853962949e-6
 da_3_323 dda_3_323 -1e0
 t_3_323 COST 1e0
 t_3_323 absp_3_323 -1e0
 t_3_323 absm_3_323 -1e0
 th_3_324 dth_3_323 1e0
 th_3_324 dth_3_324 -1e0
 th_3_324 absp_3_324 1e0
 th_3_324 absm_3_324 -1e0
 da_3_324 dda_3_323 1e0
 da_3_324 dth_3_324 1.382309853962949e-6
 da_3_324 dda_3_324 -1e0
 t_3_324 COST 1e0
 t_3_324 absp_3_324 -1e0
 t_3_324 absm_3_324 -1e0
 th_3_325 dth_3_324 1e0
 th_3_325 dth_3_325 -1e0
 th_3_325 absp_3_325 1e0
 th_3_325 absm_3_325 -1e0
 da_3_325 dda_3_324 1e0
 da_3_325 dth_3_325 1.382309853962949e-6
 da_3_325 dda_3_325 -1e0
 t_3_325 COST 1e0
 t_3_325 absp_3_325 -1e0
 t_3_325 absm_3_325 -1e0
 th_3_326 dth_3_325 1e0
 th_3_326 dth_3_326 -1e0
 th_3_326 absp_3_326 1e0
 th_3_326 absm_3_326 -1e0
 da_3_326 dda_3_325 1e0
 da_3_326 dth_3_326 1.382309853962949e-6
 da_3_326 dda_3_326 -1e0
 t_3_326 COST 1e0
 t_3_326 absp_3_326 -1e0
 t_3_326 absm_3_326 -1e0
 th_3_327 dth_3_326 1e0
 th_3_327 dth_3_327 -1e0
 th_3_327 absp_3_327 1e0
 th_3_327 absm_3_327 -1e0
 da_3_327 dda_3_326 1e0
 da_3_327 dth_3_327 1.382309853962949e-6
 da_3_327 dda_3_327 -1e0
 t_3_327 COST 1e0
 t_3_327 absp_3_327 -1e0
 t_3_327 absm_3_327 -1e0
 th_3_328 dth_3_327 1e0
 th_3_328 dth_3_328 -1e0
 th_3_328 absp_3_328 1e0
 th_3_328 absm_3_328 -1e0
 da_3_328 dda_3_327 1e0
 da_3_328 dth_3_328 1.382309853962949e-6
 da_3_328 dda_3_328 -1e0
 t_3_328 COST 1e0
 t_3_328 absp_3_328 -1e0
 t_3_328 absm_3_328 -1e0
 th_3_329 dth_3_328 1e0
 th_3_329 dth_3_329 -1e0
 th_3_329 absp_3_329 1e0
 th_3_329 absm_3_329 -1e0
 da_3_329 dda_3_328 1e0
 da_3_329 dth_3_329 1.382309853962949e-6
 da_3_329 dda_3_329 -1e0
 t_3_329 COST 1e0
 t_3_329 absp_3_329 -1e0
 t_3_329 absm_3_329 -1e0
 th_3_330 dth_3_329 1e0
 th_3_330 dth_3_330 -1e0
 th_3_330 absp_3_330 1e0
 th_3_330 absm_3_330 -1e0
 da_3_330 dda_3_329 1e0
 da_3_330 dth_3_330 1.382309853962949e-6
 da_3_330 dda_3_330 -1e0
 t_3_330 COST 1e0
 t_3_330 absp_3_330 -1e0
 t_3_330 absm_3_330 -1e0
 th_3_331 dth_3_330 1e0
 th_3_331 dth_3_331 -1e0
 th_3_331 absp_3_331 1e0
 th_3_331 absm_3_331 -1e0
 da_3_331 dda_3_330 1e0
 da_3_331 dth_3_331 1.382309853962949e-6
 da_3_331 dda_3_331 -1e0
 t_3_331 COST 1e0
 t_3_331 absp_3_331 -1e0
 t_3_331 absm_3_331 -1e0
 th_3_332 dth_3_331 1e0
 th_3_332 dth_3_332 -1e0
 th_3_332 absp_3_332 1e0
 th_3_332 absm_3_332 -1e0
 da_3_332 dda_3_331 1e0
 da_3_332 dth_3_332 1.382309853962949e-6
 da_3_332 dda_3_332 -1e0
 t_3_332 COST 1e0
 t_3_332 absp_3_332 -1e0
 t_3_332 absm_3_332 -1e0
 th_3_333 dth_3_332 1e0
 th_3_333 dth_3_333 -1e0
 th_3_333 absp_3_333 1e0
 th_3_333 absm_3_333 -1e0
 da_3_333 dda_3_332 1e0
 da_3_333 dth_3_333 1.382309853962949e-6
 da_3_333 dda_3_333 -1e0
 t_3_333 COST 1e0
 t_3_333 absp_3_333 -1e0
 t_3_333 absm_3_333 -1e0
 th_3_334 dth_3_333 1e0
 th_3_334 dth_3_334 -1e0
 th_3_334 absp_3_334 1e0
 th_3_334 absm_3_334 -1e0
 da_3_334 dda_3_333 1e0
 da_3_334 dth_3_334 1.382309853962949e-6
 da_3_334 dda_3_334 -1e0
 t_3_334 COST 1e0
 t_3_334 absp_3_334 -1e0
 t_3_334 absm_3_334 -1e0
 th_3_335 dth_3_334 1e0
 th_3_335 dth_3_335 -1e0
 th_3_335 absp_3_335 1e0
 th_3_335 absm_3_335 -1e0
 da_3_335 dda_3_334 1e0
 da_3_335 dth_3_335 1.382309853962949e-6
 da_3_335 dda_3_335 -1e0
 t_3_335 COST 1e0
 t_3_335 absp_3_335 -1e0
 t_3_335 absm_3_335 -1e0
 th_3_336 dth_3_335 1e0
 th_3_336 dth_3_336 -1e0
 th_3_336 absp_3_336 1e0
 th_3_336 absm_3_336 -1e0
 da_3_336 dda_3_335 1e0
 da_3_336 dth_3_336 1.382309853962949e-6
 da_3_336 dda_3_336 -1e0
 t_3_336 COST 1e0
 t_3_336 absp_3_336 -1e0
 t_3_336 absm_3_336 -1e0
 th_3_337 dth_3_336 1e0
 th_3_337 dth_3_337 -1e0
 th_3_337 absp_3_337 1e0
 th_3_337 absm_3_337 -1e0
 da_3_337 dda_3_336 1e0
 da_3_337 dth_3_337 1.382309853962949e-6
 da_3_337 dda_3_337 -1e0
 t_3_337 COST 1e0
 t_3_337 absp_3_337 -1e0
 t_3_337 absm_3_337 -1e0
 th_3_338 dth_3_337 1e0
 th_3_338 dth_3_338 -1e0
 th_3_338 absp_3_338 1e0
 th_3_338 absm_3_338 -1e0
 da_3_338 dda_3_337 1e0
 da_3_338 dth_3_338 1.382309853962949e-6
 da_3_338 dda_3_338 -1e0
 t_3_338 COST 1e0
 t_3_338 absp_3_338 -1e0
 t_3_338 absm_3_338 -1e0
 th_3_339 dth_3_338 1e0
 th_3_339 dth_3_339 -1e0
 th_3_339 absp_3_339 1e0
 th_3_339 absm_3_339 -1e0
 da_3_339 dda_3_338 1e0
 da_3_339 dth_3_339 1.382309853962949e-6
 da_3_339 dda_3_339 -1e0
 t_3_339 COST 1e0
 t_3_339 absp_3_339 -1e0
 t_3_339 absm_3_339 -1e0
 th_3_340 dth_3_339 1e0
 th_3_340 dth_3_340 -1e0
 th_3_340 absp_3_340 1e0
 th_3_340 absm_3_340 -1e0
 da_3_340 dda_3_339 1e0
 da_3_340 dth_3_340 1.382309853962949e-6
 da_3_340 dda_3_340 -1e0
 t_3_340 COST 1e0
 t_3_340 absp_3_340 -1e0
 t_3_340 absm_3_340 -1e0
 th_3_341 dth_3_340 1e0
 th_3_341 dth_3_341 -1e0
 th_3_341 absp_3_341 1e0
 th_3_341 absm_3_341 -1e0
 da_3_341 dda_3_340 1e0
 da_3_341 dth_3_341 1.382309853962949e-6
 da_3_341 dda_3_341 -1e0
 t_3_341 COST 1e0
 t_3_341 absp_3_341 -1e0
 t_3_341 absm_3_341 -1e0
 th_3_342 dth_3_341 1e0
 th_3_342 dth_3_342 -1e0
 th_3_342 absp_3_342 1e0
 th_3_342 absm_3_342 -1e0
 da_3_342 dda_3_341 1e0
 da_3_342 dth_3_342 1.382309853962949e-6
 da_3_342 dda_3_342 -1e0
 t_3_342 COST 1e0
 t_3_342 absp_3_342 -1e0
 t_3_342 absm_3_342 -1e0
 th_3_343 dth_3_342 1e0
 th_3_343 dth_3_343 -1e0
 th_3_343 absp_3_343 1e0
 th_3_343 absm_3_343 -1e0
 da_3_343 dda_3_342 1e0
 da_3_343 dth_3_343 1.382309853962949e-6
 da_3_343 dda_3_343 -1e0
 t_3_343 COST 1e0
 t_3_343 absp_3_343 -1e0
 t_3_343 absm_3_343 -1e0
 th_3_344 dth_3_343 1e0
 th_3_344 dth_3_344 -1e0
 th_3_344 absp_3_344 1e0
 th_3_344 absm_3_344 -1e0
 da_3_344 dda_3_343 1e0
 da_3_344 dth_3_344 1.382309853962949e-6
 da_3_344 dda_3_344 -1e0
 t_3_344 COST 1e0
 t_3_344 absp_3_344 -1e0
 t_3_344 absm_3_344 -1e0
 th_3_345 dth_3_344 1e0
 th_3_345 dth_3_345 -1e0
 th_3_345 absp_3_345 1e0
 th_3_345 absm_3_345 -1e0
 da_3_345 dda_3_344 1e0
 da_3_345 dth_3_345 1.382309853962949e-6
 da_3_345 dda_3_345 -1e0
 t_3_345 COST 1e0
 t_3_345 absp_3_345 -1e0
 t_3_345 absm_3_345 -1e0
 th_3_346 dth_3_345 1e0
 th_3_346 dth_3_346 -1e0
 th_3_346 absp_3_346 1e0
 th_3_346 absm_3_346 -1e0
 da_3_346 dda_3_345 1e0
 da_3_346 dth_3_346 1.382309853962949e-6
 da_3_346 dda_3_346 -1e0
 t_3_346 COST 1e0
 t_3_346 absp_3_346 -1e0
 t_3_346 absm_3_346 -1e0
 th_3_347 dth_3_346 1e0
 th_3_347 dth_3_347 -1e0
 th_3_347 absp_3_347 1e0
 th_3_347 absm_3_347 -1e0
 da_3_347 dda_3_346 1e0
 da_3_347 dth_3_347 1.382309853962949e-6
 da_3_347 dda_3_347 -1e0
 t_3_347 COST 1e0
 t_3_347 absp_3_347 -1e0
 t_3_347 absm_3_347 -1e0
 th_3_348 dth_3_347 1e0
 th_3_348 dth_3_348 -1e0
 th_3_348 absp_3_348 1e0
 th_3_348 absm_3_348 -1e0
 da_3_348 dda_3_347 1e0
 da_3_348 dth_3_348 1.382309853962949e-6
 da_3_348 dda_3_348 -1e0
 t_3_348 COST 1e0
 t_3_348 absp_3_348 -1e0
 t_3_348 absm_3_348 -1e0
 th_3_349 dth_3_348 1e0
 th_3_349 dth_3_349 -1e0
 th_3_349 absp_3_349 1e0
 th_3_349 absm_3_349 -1e0
 da_3_349 dda_3_348 1e0
 da_3_349 dth_3_349 1.382309853962949e-6
 da_3_349 dda_3_349 -1e0
 t_3_349 COST 1e0
 t_3_349 absp_3_349 -1e0
 t_3_349 absm_3_349 -1e0
 th_3_350 dth_3_349 1e0
 th_3_350 dth_3_350 -1e0
 th_3_350 absp_3_350 1e0
 th_3_350 absm_3_350 -1e0
 da_3_350 dda_3_349 1e0
 da_3_350 dth_3_350 1.382309853962949e-6
 da_3_350 dda_3_350 -1e0
 t_3_350 COST 1e0
 t_3_350 absp_3_350 -1e0
 t_3_350 absm_3_350 -1e0
 th_3_351 dth_3_350 1e0
 th_3_351 dth_3_351 -1e0
 th_3_351 absp_3_351 1e0
 th_3_351 absm_3_351 -1e0
 da_3_351 dda_3_350 1e0
 da_3_351 dth_3_351 1.382309853962949e-6
 da_3_351 dda_3_351 -1e0
 t_3_351 COST 1e0
 t_3_351 absp_3_351 -1e0
 t_3_351 absm_3_351 -1e0
 th_3_352 dth_3_351 1e0
 th_3_352 dth_3_352 -1e0
 th_3_352 absp_3_352 1e0
 th_3_352 absm_3_352 -1e0
 da_3_352 dda_3_351 1e0
 da_3_352 dth_3_352 1.382309853962949e-6
 da_3_352 dda_3_352 -1e0
 t_3_352 COST 1e0
 t_3_352 absp_3_352 -1e0
 t_3_352 absm_3_352 -1e0
 th_3_353 dth_3_352 1e0
 th_3_353 dth_3_353 -1e0
 th_3_353 absp_3_353 1e0
 th_3_353 absm_3_353 -1e0
 da_3_353 dda_3_352 1e0
 da_3_353 dth_3_353 1.382309853962949e-6
 da_3_353 dda_3_353 -1e0
 t_3_353 COST 1e0
 t_3_353 absp_3_353 -1e0
 t_3_353 absm_3_353 -1e0
 th_3_354 dth_3_353 1e0
 th_3_354 dth_3_354 -1e0
 th_3_354 absp_3_354 1e0
 th_3_354 absm_3_354 -1e0
 da_3_354 dda_3_353 1e0
 da_3_354 dth_3_354 1.382309853962949e-6
 da_3_354 dda_3_354 -1e0
 t_3_354 COST 1e0
 t_3_354 absp_3_354 -1e0
 t_3_354 absm_3_354 -1e0
 th_3_355 dth_3_354 1e0
 th_3_355 dth_3_355 -1e0
 th_3_355 absp_3_355 1e0
 th_3_355 absm_3_355 -1e0
 da_3_355 dda_3_354 1e0
 da_3_355 dth_3_355 1.382309853962949e-6
 da_3_355 dda_3_355 -1e0
 t_3_355 COST 1e0
 t_3_355 absp_3_355 -1e0
 t_3_355 absm_3_355 -1e0
 th_3_356 dth_3_355 1e0
 th_3_356 dth_3_356 -1e0
 th_3_356 absp_3_356 1e0
 th_3_356 absm_3_356 -1e0
 da_3_356 dda_3_355 1e0
 da_3_356 dth_3_356 1.382309853962949e-6
 da_3_356 dda_3_356 -1e0
 t_3_356 COST 1e0
 t_3_356 absp_3_356 -1e0
 t_3_356 absm_3_356 -1e0
 th_3_357 dth_3_356 1e0
 th_3_357 dth_3_357 -1e0
 th_3_357 absp_3_357 1e0
 th_3_357 absm_3_357 -1e0
 da_3_357 dda_3_356 1e0
 da_3_357 dth_3_357 1.382309853962949e-6
 da_3_357 dda_3_357 -1e0
 t_3_357 COST 1e0
 t_3_357 absp_3_357 -1e0
 t_3_357 absm_3_357 -1e0
 th_3_358 dth_3_357 1e0
 th_3_358 dth_3_358 -1e0
 th_3_358 absp_3_358 1e0
 th_3_358 absm_3_358 -1e0
 da_3_358 dda_3_357 1e0
 da_3_358 dth_3_358 1.382309853962949e-6
 da_3_358 dda_3_358 -1e0
 t_3_358 COST 1e0
 t_3_358 absp_3_358 -1e0
 t_3_358 absm_3_358 -1e0
 th_3_359 dth_3_358 1e0
 th_3_359 dth_3_359 -1e0
 th_3_359 absp_3_359 1e0
 th_3_359 absm_3_359 -1e0
 da_3_359 dda_3_358 1e0
 da_3_359 dth_3_359 1.382309853962949e-6
 da_3_359 dda_3_359 -1e0
 t_3_359 COST 1e0
 t_3_359 absp_3_359 -1e0
 t_3_359 absm_3_359 -1e0
 th_3_360 dth_3_359 1e0
 th_3_360 dth_3_360 -1e0
 th_3_360 absp_3_360 1e0
 th_3_360 absm_3_360 -1e0
 da_3_360 dda_3_359 1e0
 da_3_360 dth_3_360 1.382309853962949e-6
 da_3_360 dda_3_360 -1e0
 t_3_360 COST 1e0
 t_3_360 absp_3_360 -1e0
 t_3_360 absm_3_360 -1e0
 th_3_361 dth_3_360 1e0
 th_3_361 dth_3_361 -1e0
 th_3_361 absp_3_361 1e0
 th_3_361 absm_3_361 -1e0
 da_3_361 dda_3_360 1e0
 da_3_361 dth_3_361 1.382309853962949e-6
 da_3_361 dda_3_361 -1e0
 t_3_361 COST 1e0
 t_3_361 absp_3_361 -1e0
 t_3_361 absm_3_361 -1e0
 th_3_362 dth_3_361 1e0
 th_3_362 dth_3_362 -1e0
 th_3_362 absp_3_362 1e0
 th_3_362 absm_3_362 -1e0
 da_3_362 dda_3_361 1e0
 da_3_362 dth_3_362 1.382309853962949e-6
 da_3_362 dda_3_362 -1e0
 t_3_362 COST 1e0
 t_3_362 absp_3_362 -1e0
 t_3_362 absm_3_362 -1e0
 th_3_363 dth_3_362 1e0
 th_3_363 dth_3_363 -1e0
 th_3_363 absp_3_363 1e0
 th_3_363 absm_3_363 -1e0
 da_3_363 dda_3_362 1e0
 da_3_363 dth_3_363 1.382309853962949e-6
 da_3_363 dda_3_363 -1e0
 t_3_363 COST 1e0
 t_3_363 absp_3_363 -1e0
 t_3_363 absm_3_363 -1e0
 th_3_364 dth_3_363 1e0
 th_3_364 dth_3_364 -1e0
 th_3_364 absp_3_364 1e0
 th_3_364 absm_3_364 -1e0
 da_3_364 dda_3_363 1e0
 da_3_364 dth_3_364 1.382309853962949e-6
 da_3_364 dda_3_364 -1e0
 t_3_364 COST 1e0
 t_3_364 absp_3_364 -1e0
 t_3_364 absm_3_364 -1e0
 th_3_365 dth_3_364 1e0
 th_3_365 dth_3_365 -1e0
 th_3_365 absp_3_365 1e0
 th_3_365 absm_3_365 -1e0
 da_3_365 dda_3_364 1e0
 da_3_365 dth_3_365 1.382309853962949e-6
 da_3_365 dda_3_365 -1e0
 t_3_365 COST 1e0
 t_3_365 absp_3_365 -1e0
 t_3_365 absm_3_365 -1e0
 th_3_366 dth_3_365 1e0
 th_3_366 dth_3_366 -1e0
 th_3_366 absp_3_366 1e0
 th_3_366 absm_3_366 -1e0
 da_3_366 dda_3_365 1e0
 da_3_366 dth_3_366 1.382309853962949e-6
 da_3_366 dda_3_366 -1e0
 t_3_366 COST 1e0
 t_3_366 absp_3_366 -1e0
 t_3_366 absm_3_366 -1e0
 th_3_367 dth_3_366 1e0
 th_3_367 dth_3_367 -1e0
 th_3_367 absp_3_367 1e0
 th_3_367 absm_3_367 -1e0
 da_3_367 dda_3_366 1e0
 da_3_367 dth_3_367 1.382309853962949e-6
 da_3_367 dda_3_367 -1e0
 t_3_367 COST 1e0
 t_3_367 absp_3_367 -1e0
 t_3_367 absm_3_367 -1e0
 th_3_368 dth_3_367 1e0
 th_3_368 dth_3_368 -1e0
 th_3_368 absp_3_368 1e0
 th_3_368 absm_3_368 -1e0
 da_3_368 dda_3_367 1e0
 da_3_368 dth_3_368 1.382309853962949e-6
 da_3_368 dda_3_368 -1e0
 t_3_368 COST 1e0
 t_3_368 absp_3_368 -1e0
 t_3_368 absm_3_368 -1e0
 th_3_369 dth_3_368 1e0
 th_3_369 dth_3_369 -1e0
 th_3_369 absp_3_369 1e0
 th_3_369 absm_3_369 -1e0
 da_3_369 dda_3_368 1e0
 da_3_369 dth_3_369 1.382309853962949e-6
 da_3_369 dda_3_369 -1e0
 t_3_369 COST 1e0
 t_3_369 absp_3_369 -1e0
 t_3_369 absm_3_369 -1e0
 th_3_370 dth_3_369 1e0
 th_3_370 dth_3_370 -1e0
 th_3_370 absp_3_370 1e0
 th_3_370 absm_3_370 -1e0
 da_3_370 dda_3_369 1e0
 da_3_370 dth_3_370 1.382309853962949e-6
 da_3_370 dda_3_370 -1e0
 t_3_370 COST 1e0
 t_3_370 absp_3_370 -1e0
 t_3_370 absm_3_370 -1e0
 th_3_371 dth_3_370 1e0
 th_3_371 dth_3_371 -1e0
 th_3_371 absp_3_371 1e0
 th_3_371 absm_3_371 -1e0
 da_3_371 dda_3_370 1e0
 da_3_371 dth_3_371 1.382309853962949e-6
 da_3_371 dda_3_371 -1e0
 t_3_371 COST 1e0
 t_3_371 absp_3_371 -1e0
 t_3_371 absm_3_371 -1e0
 th_3_372 dth_3_371 1e0
 th_3_372 dth_3_372 -1e0
 th_3_372 absp_3_372 1e0
 th_3_372 absm_3_372 -1e0
 da_3_372 dda_3_371 1e0
 da_3_372 dth_3_372 1.382309853962949e-6
 da_3_372 dda_3_372 -1e0
 t_3_372 COST 1e0
 t_3_372 absp_3_372 -1e0
 t_3_372 absm_3_372 -1e0
 th_3_373 dth_3_372 1e0
 th_3_373 dth_3_373 -1e0
 th_3_373 absp_3_373 1e0
 th_3_373 absm_3_373 -1e0
 da_3_373 dda_3_372 1e0
 da_3_373 dth_3_373 1.382309853962949e-6
 da_3_373 dda_3_373 -1e0
 t_3_373 COST 1e0
 t_3_373 absp_3_373 -1e0
 t_3_373 absm_3_373 -1e0
 th_3_374 dth_3_373 1e0
 th_3_374 dth_3_374 -1e0
 th_3_374 absp_3_374 1e0
 th_3_374 absm_3_374 -1e0
 da_3_374 dda_3_373 1e0
 da_3_374 dth_3_374 1.382309853962949e-6
 da_3_374 dda_3_374 -1e0
 t_3_374 COST 1e0
 t_3_374 absp_3_374 -1e0
 t_3_374 absm_3_374 -1e0
 th_3_375 dth_3_374 1e0
 th_3_375 dth_3_375 -1e0
 th_3_375 absp_3_375 1e0
 th_3_375 absm_3_375 -1e0
 da_3_375 dda_3_374 1e0
 da_3_375 dth_3_375 1.382309853962949e-6
 da_3_375 dda_3_375 -1e0
 t_3_375 COST 1e0
 t_3_375 absp_3_375 -1e0
 t_3_375 absm_3_375 -1e0
 th_3_376 dth_3_375 1e0
 th_3_376 dth_3_376 -1e0
 th_3_376 absp_3_376 1e0
 th_3_376 absm_3_376 -1e0
 da_3_376 dda_3_375 1e0
 da_3_376 dth_3_376 1.382309853962949e-6
 da_3_376 dda_3_376 -1e0
 t_3_376 COST 1e0
 t_3_376 absp_3_376 -1e0
 t_3_376 absm_3_376 -1e0
 th_3_377 dth_3_376 1e0
 th_3_377 dth_3_377 -1e0
 th_3_377 absp_3_377 1e0
 th_3_377 absm_3_377 -1e0
 da_3_377 dda_3_376 1e0
 da_3_377 dth_3_377 1.382309853962949e-6
 da_3_377 dda_3_377 -1e0
 t_3_377 COST 1e0
 t_3_377 absp_3_377 -1e0
 t_3_377 absm_3_377 -1e0
 th_3_378 dth_3_377 1e0
 th_3_378 dth_3_378 -1e0
 th_3_378 absp_3_378 1e0
 th_3_378 absm_3_378 -1e0
 da_3_378 dda_3_377 1e0
 da_3_378 dth_3_378 1.382309853962949e-6
 da_3_378 dda_3_378 -1e0
 t_3_378 COST 1e0
 t_3_378 absp_3_378 -1e0
 t_3_378 absm_3_378 -1e0
 th_3_379 dth_3_378 1e0
 th_3_379 dth_3_379 -1e0
 th_3_379 absp_3_379 1e0
 th_3_379 absm_3_379 -1e0
 da_3_379 dda_3_378 1e0
 da_3_379 dth_3_379 1.382309853962949e-6
 da_3_379 dda_3_379 -1e0
 t_3_379 COST 1e0
 t_3_379 absp_3_379 -1e0
 t_3_379 absm_3_379 -1e0
 th_3_380 dth_3_379 1e0
 th_3_380 dth_3_380 -1e0
 th_3_380 absp_3_380 1e0
 th_3_380 absm_3_380 -1e0
 da_3_380 dda_3_379 1e0
 da_3_380 dth_3_380 1.382309853962949e-6
 da_3_380 dda_3_380 -1e0
 t_3_380 COST 1e0
 t_3_380 absp_3_380 -1e0
 t_3_380 absm_3_380 -1e0
 th_3_381 dth_3_380 1e0
 th_3_381 dth_3_381 -1e0
 th_3_381 absp_3_381 1e0
 th_3_381 absm_3_381 -1e0
 da_3_381 dda_3_380 1e0
 da_3_381 dth_3_381 1.382309853962949e-6
 da_3_381 dda_3_381 -1e0
 t_3_381 COST 1e0
 t_3_381 absp_3_381 -1e0
 t_3_381 absm_3_381 -1e0
 th_3_382 dth_3_381 1e0
 th_3_382 dth_3_382 -1e0
 th_3_382 absp_3_382 1e0
 th_3_382 absm_3_382 -1e0
 da_3_382 dda_3_381 1e0
 da_3_382 dth_3_382 1.382309853962949e-6
 da_3_382 dda_3_382 -1e0
 t_3_382 COST 1e0
 t_3_382 absp_3_382 -1e0
 t_3_382 absm_3_382 -1e0
 th_3_383 dth_3_382 1e0
 th_3_383 dth_3_383 -1e0
 th_3_383 absp_3_383 1e0
 th_3_383 absm_3_383 -1e0
 da_3_383 dda_3_382 1e0
 da_3_383 dth_3_383 1.382309853962949e-6
 da_3_383 dda_3_383 -1e0
 t_3_383 COST 1e0
 t_3_383 absp_3_383 -1e0
 t_3_383 absm_3_383 -1e0
 th_3_384 dth_3_383 1e0
 th_3_384 dth_3_384 -1e0
 th_3_384 absp_3_384 1e0
 th_3_384 absm_3_384 -1e0
 da_3_384 dda_3_383 1e0
 da_3_384 dth_3_384 1.382309853962949e-6
 da_3_384 dda_3_384 -1e0
 t_3_384 COST 1e0
 t_3_384 absp_3_384 -1e0
 t_3_384 absm_3_384 -1e0
 th_3_385 dth_3_384 1e0
 th_3_385 dth_3_385 -1e0
 th_3_385 absp_3_385 1e0
 th_3_385 absm_3_385 -1e0
 da_3_385 dda_3_384 1e0
 da_3_385 dth_3_385 1.382309853962949e-6
 da_3_385 dda_3_385 -1e0
 t_3_385 COST 1e0
 t_3_385 absp_3_385 -1e0
 t_3_385 absm_3_385 -1e0
 th_3_386 dth_3_385 1e0
 th_3_386 dth_3_386 -1e0
 th_3_386 absp_3_386 1e0
 th_3_386 absm_3_386 -1e0
 da_3_386 dda_3_385 1e0
 da_3_386 dth_3_386 1.382309853962949e-6
 da_3_386 dda_3_386 -1e0
 t_3_386 COST 1e0
 t_3_386 absp_3_386 -1e0
 t_3_386 absm_3_386 -1e0
 th_3_387 dth_3_386 1e0
 th_3_387 dth_3_387 -1e0
 th_3_387 absp_3_387 1e0
 th_3_387 absm_3_387 -1e0
 da_3_387 dda_3_386 1e0
 da_3_387 dth_3_387 1.382309853962949e-6
 da_3_387 dda_3_387 -1e0
 t_3_387 COST 1e0
 t_3_387 absp_3_387 -1e0
 t_3_387 absm_3_387 -1e0
 th_3_388 dth_3_387 1e0
 th_3_388 dth_3_388 -1e0
 th_3_388 absp_3_388 1e0
 th_3_388 absm_3_388 -1e0
 da_3_388 dda_3_387 1e0
 da_3_388 dth_3_388 1.382309853962949e-6
 da_3_388 dda_3_388 -1e0
 t_3_388 COST 1e0
 t_3_388 absp_3_388 -1e0
 t_3_388 absm_3_388 -1e0
 th_3_389 dth_3_388 1e0
 th_3_389 dth_3_389 -1e0
 th_3_389 absp_3_389 1e0
 th_3_389 absm_3_389 -1e0
 da_3_389 dda_3_388 1e0
 da_3_389 dth_3_389 1.382309853962949e-6
 da_3_389 dda_3_389 -1e0
 t_3_389 COST 1e0
 t_3_389 absp_3_389 -1e0
 t_3_389 absm_3_389 -1e0
 th_3_390 dth_3_389 1e0
 th_3_390 dth_3_390 -1e0
 th_3_390 absp_3_390 1e0
 th_3_390 absm_3_390 -1e0
 da_3_390 dda_3_389 1e0
 da_3_390 dth_3_390 1.382309853962949e-6
 da_3_390 dda_3_390 -1e0
 t_3_390 COST 1e0
 t_3_390 absp_3_390 -1e0
 t_3_390 absm_3_390 -1e0
 th_3_391 dth_3_390 1e0
 th_3_391 dth_3_391 -1e0
 th_3_391 absp_3_391 1e0
 th_3_391 absm_3_391 -1e0
 da_3_391 dda_3_390 1e0
 da_3_391 dth_3_391 1.382309853962949e-6
 da_3_391 dda_3_391 -1e0
 t_3_391 COST 1e0
 t_3_391 absp_3_391 -1e0
 t_3_391 absm_3_391 -1e0
 th_3_392 dth_3_391 1e0
 th_3_392 dth_3_392 -1e0
 th_3_392 absp_3_392 1e0
 th_3_392 absm_3_392 -1e0
 da_3_392 dda_3_391 1e0
 da_3_392 dth_3_392 1.382309853962949e-6
 da_3_392 dda_3_392 -1e0
 t_3_392 COST 1e0
 t_3_392 absp_3_392 -1e0
 t_3_392 absm_3_392 -1e0
 th_3_393 dth_3_392 1e0
 th_3_393 dth_3_393 -1e0
 th_3_393 absp_3_393 1e0
 th_3_393 absm_3_393 -1e0
 da_3_393 dda_3_392 1e0
 da_3_393 dth_3_393 1.382309853962949e-6
 da_3_393 dda_3_393 -1e0
 t_3_393 COST 1e0
 t_3_393 absp_3_393 -1e0
 t_3_393 absm_3_393 -1e0
 th_3_394 dth_3_393 1e0
 th_3_394 dth_3_394 -1e0
 th_3_394 absp_3_394 1e0
 th_3_394 absm_3_394 -1e0
 da_3_394 dda_3_393 1e0
 da_3_394 dth_3_394 1.382309853962949e-6
 da_3_394 dda_3_394 -1e0
 t_3_394 COST 1e0
 t_3_394 absp_3_394 -1e0
 t_3_394 absm_3_394 -1e0
 th_3_395 dth_3_394 1e0
 th_3_395 dth_3_395 -1e0
 th_3_395 absp_3_395 1e0
 th_3_395 absm_3_395 -1e0
 da_3_395 dda_3_394 1e0
 da_3_395 dth_3_395 1.382309853962949e-6
 da_3_395 dda_3_395 -1e0
 t_3_395 COST 1e0
 t_3_395 absp_3_395 -1e0
 t_3_395 absm_3_395 -1e0
 th_3_396 dth_3_395 1e0
 th_3_396 dth_3_396 -1e0
 th_3_396 absp_3_396 1e0
 th_3_396 absm_3_396 -1e0
 da_3_396 dda_3_395 1e0
 da_3_396 dth_3_396 1.382309853962949e-6
 da_3_396 dda_3_396 -1e0
 t_3_396 COST 1e0
 t_3_396 absp_3_396 -1e0
 t_3_396 absm_3_396 -1e0
 th_3_397 dth_3_396 1e0
 th_3_397 dth_3_397 -1e0
 th_3_397 absp_3_397 1e0
 th_3_397 absm_3_397 -1e0
 da_3_397 dda_3_396 1e0
 da_3_397 dth_3_397 1.382309853962949e-6
 da_3_397 dda_3_397 -1e0
 t_3_397 COST 1e0
 t_3_397 absp_3_397 -1e0
 t_3_397 absm_3_397 -1e0
 th_3_398 dth_3_397 1e0
 th_3_398 dth_3_398 -1e0
 th_3_398 absp_3_398 1e0
 th_3_398 absm_3_398 -1e0
 da_3_398 dda_3_397 1e0
 da_3_398 dth_3_398 1.382309853962949e-6
 da_3_398 dda_3_398 -1e0
 t_3_398 COST 1e0
 t_3_398 absp_3_398 -1e0
 t_3_398 absm_3_398 -1e0
 th_3_399 dth_3_398 1e0
 th_3_399 dth_3_399 -1e0
 th_3_399 absp_3_399 1e0
 th_3_399 absm_3_399 -1e0
 da_3_399 dda_3_398 1e0
 da_3_399 dth_3_399 1.382309853962949e-6
 da_3_399 dda_3_399 -1e0
 t_3_399 COST 1e0
 t_3_399 absp_3_399 -1e0
 t_3_399 absm_3_399 -1e0
 th_3_400 dth_3_399 1e0
 th_3_400 dth_3_400 -1e0
 th_3_400 absp_3_400 1e0
 th_3_400 absm_3_400 -1e0
 da_3_400 dda_3_399 1e0
 da_3_400 dth_3_400 1.382309853962949e-6
 da_3_400 dda_3_400 -1e0
 t_3_400 COST 1e0
 t_3_400 absp_3_400 -1e0
 t_3_400 absm_3_400 -1e0
 th_3_401 dth_3_400 1e0
 th_3_401 dth_3_401 -1e0
 th_3_401 absp_3_401 1e0
 th_3_401 absm_3_401 -1e0
 da_3_401 dda_3_400 1e0
 da_3_401 dth_3_401 1.382309853962949e-6
 da_3_401 dda_3_401 -1e0
 t_3_401 COST 1e0
 t_3_401 absp_3_401 -1e0
 t_3_401 absm_3_401 -1e0
 th_3_402 dth_3_401 1e0
 th_3_402 dth_3_402 -1e0
 th_3_402 absp_3_402 1e0
 th_3_402 absm_3_402 -1e0
 da_3_402 dda_3_401 1e0
 da_3_402 dth_3_402 1.382309853962949e-6
 da_3_402 dda_3_402 -1e0
 t_3_402 COST 1e0
 t_3_402 absp_3_402 -1e0
 t_3_402 absm_3_402 -1e0
 th_3_403 dth_3_402 1e0
 th_3_403 dth_3_403 -1e0
 th_3_403 absp_3_403 1e0
 th_3_403 absm_3_403 -1e0
 da_3_403 dda_3_402 1e0
 da_3_403 dth_3_403 1.382309853962949e-6
 da_3_403 dda_3_403 -1e0
 t_3_403 COST 1e0
 t_3_403 absp_3_403 -1e0
 t_3_403 absm_3_403 -1e0
 th_3_404 dth_3_403 1e0
 th_3_404 dth_3_404 -1e0
 th_3_404 absp_3_404 1e0
 th_3_404 absm_3_404 -1e0
 da_3_404 dda_3_403 1e0
 da_3_404 dth_3_404 1.382309853962949e-6
 da_3_404 dda_3_404 -1e0
 t_3_404 COST 1e0
 t_3_404 absp_3_404 -1e0
 t_3_404 absm_3_404 -1e0
 th_3_405 dth_3_404 1e0
 th_3_405 dth_3_405 -1e0
 th_3_405 absp_3_405 1e0
 th_3_405 absm_3_405 -1e0
 da_3_405 dda_3_404 1e0
 da_3_405 dth_3_405 1.382309853962949e-6
 da_3_405 dda_3_405 -1e0
 t_3_405 COST 1e0
 t_3_405 absp_3_405 -1e0
 t_3_405 absm_3_405 -1e0
 th_3_406 dth_3_405 1e0
 th_3_406 dth_3_406 -1e0
 th_3_406 absp_3_406 1e0
 th_3_406 absm_3_406 -1e0
 da_3_406 dda_3_405 1e0
 da_3_406 dth_3_406 1.382309853962949e-6
 da_3_406 dda_3_406 -1e0
 t_3_406 COST 1e0
 t_3_406 absp_3_406 -1e0
 t_3_406 absm_3_406 -1e0
 th_3_407 dth_3_406 1e0
 th_3_407 dth_3_407 -1e0
 th_3_407 absp_3_407 1e0
 th_3_407 absm_3_407 -1e0
 da_3_407 dda_3_406 1e0
 da_3_407 dth_3_407 1.382309853962949e-6
 da_3_407 dda_3_407 -1e0
 t_3_407 COST 1e0
 t_3_407 absp_3_407 -1e0
 t_3_407 absm_3_407 -1e0
 th_3_408 dth_3_407 1e0
 th_3_408 dth_3_408 -1e0
 th_3_408 absp_3_408 1e0
 th_3_408 absm_3_408 -1e0
 da_3_408 dda_3_407 1e0
 da_3_408 dth_3_408 1.382309853962949e-6
 da_3_408 dda_3_408 -1e0
 t_3_408 COST 1e0
 t_3_408 absp_3_408 -1e0
 t_3_408 absm_3_408 -1e0
 th_3_409 dth_3_408 1e0
 th_3_409 dth_3_409 -1e0
 th_3_409 absp_3_409 1e0
 th_3_409 absm_3_409 -1e0
 da_3_409 dda_3_408 1e0
 da_3_409 dth_3_409 1.382309853962949e-6
 da_3_409 dda_3_409 -1e0
 t_3_409 COST 1e0
 t_3_409 absp_3_409 -1e0
 t_3_409 absm_3_409 -1e0
 th_3_410 dth_3_409 1e0
 th_3_410 dth_3_410 -1e0
 th_3_410 absp_3_410 1e0
 th_3_410 absm_3_410 -1e0
 da_3_410 dda_3_409 1e0
 da_3_410 dth_3_410 1.382309853962949e-6
 da_3_410 dda_3_410 -1e0
 t_3_410 COST 1e0
 t_3_410 absp_3_410 -1e0
 t_3_410 absm_3_410 -1e0
 th_3_411 dth_3_410 1e0
 th_3_411 dth_3_411 -1e0
 th_3_411 absp_3_411 1e0
 th_3_411 absm_3_411 -1e0
 da_3_411 dda_3_410 1e0
 da_3_411 dth_3_411 1.382309853962949e-6
 da_3_411 dda_3_411 -1e0
 t_3_411 COST 1e0
 t_3_411 absp_3_411 -1e0
 t_3_411 absm_3_411 -1e0
 th_3_412 dth_3_411 1e0
 th_3_412 dth_3_412 -1e0
 th_3_412 absp_3_412 1e0
 th_3_412 absm_3_412 -1e0
 da_3_412 dda_3_411 1e0
 da_3_412 dth_3_412 1.382309853962949e-6
 da_3_412 dda_3_412 -1e0
 t_3_412 COST 1e0
 t_3_412 absp_3_412 -1e0
 t_3_412 absm_3_412 -1e0
 th_3_413 dth_3_412 1e0
 th_3_413 dth_3_413 -1e0
 th_3_413 absp_3_413 1e0
 th_3_413 absm_3_413 -1e0
 da_3_413 dda_3_412 1e0
 da_3_413 dth_3_413 1.382309853962949e-6
 da_3_413 dda_3_413 -1e0
 t_3_413 COST 1e0
 t_3_413 absp_3_413 -1e0
 t_3_413 absm_3_413 -1e0
 th_3_414 dth_3_413 1e0
 th_3_414 dth_3_414 -1e0
 th_3_414 absp_3_414 1e0
 th_3_414 absm_3_414 -1e0
 da_3_414 dda_3_413 1e0
 da_3_414 dth_3_414 1.382309853962949e-6
 da_3_414 dda_3_414 -1e0
 t_3_414 COST 1e0
 t_3_414 absp_3_414 -1e0
 t_3_414 absm_3_414 -1e0
 th_3_415 dth_3_414 1e0
 th_3_415 dth_3_415 -1e0
 th_3_415 absp_3_415 1e0
 th_3_415 absm_3_415 -1e0
 da_3_415 dda_3_414 1e0
 da_3_415 dth_3_415 1.382309853962949e-6
 da_3_415 dda_3_415 -1e0
 t_3_415 COST 1e0
 t_3_415 absp_3_415 -1e0
 t_3_415 absm_3_415 -1e0
 th_3_416 dth_3_415 1e0
 th_3_416 dth_3_416 -1e0
 th_3_416 absp_3_416 1e0
 th_3_416 absm_3_416 -1e0
 da_3_416 dda_3_415 1e0
 da_3_416 dth_3_416 1.382309853962949e-6
 da_3_416 dda_3_416 -1e0
 t_3_416 COST 1e0
 t_3_416 absp_3_416 -1e0
 t_3_416 absm_3_416 -1e0
 th_3_417 dth_3_416 1e0
 th_3_417 dth_3_417 -1e0
 th_3_417 absp_3_417 1e0
 th_3_417 absm_3_417 -1e0
 da_3_417 dda_3_416 1e0
 da_3_417 dth_3_417 1.382309853962949e-6
 da_3_417 dda_3_417 -1e0
 t_3_417 COST 1e0
 t_3_417 absp_3_417 -1e0
 t_3_417 absm_3_417 -1e0
 th_3_418 dth_3_417 1e0
 th_3_418 dth_3_418 -1e0
 th_3_418 absp_3_418 1e0
 th_3_418 absm_3_418 -1e0
 da_3_418 dda_3_417 1e0
 da_3_418 dth_3_418 1.382309853962949e-6
 da_3_418 dda_3_418 -1e0
 t_3_418 COST 1e0
 t_3_418 absp_3_418 -1e0
 t_3_418 absm_3_418 -1e0
 th_3_419 dth_3_418 1e0
 th_3_419 dth_3_419 -1e0
 th_3_419 absp_3_419 1e0
 th_3_419 absm_3_419 -1e0
 da_3_419 dda_3_418 1e0
 da_3_419 dth_3_419 1.382309853962949e-6
 da_3_419 dda_3_419 -1e0
 t_3_419 COST 1e0
 t_3_419 absp_3_419 -1e0
 t_3_419 absm_3_419 -1e0
 th_3_420 dth_3_419 1e0
 th_3_420 dth_3_420 -1e0
 th_3_420 absp_3_420 1e0
 th_3_420 absm_3_420 -1e0
 da_3_420 dda_3_419 1e0
 da_3_420 dth_3_420 1.382309853962949e-6
 da_3_420 dda_3_420 -1e0
 t_3_420 COST 1e0
 t_3_420 absp_3_420 -1e0
 t_3_420 absm_3_420 -1e0
 th_3_421 dth_3_420 1e0
 th_3_421 dth_3_421 -1e0
 th_3_421 absp_3_421 1e0
 th_3_421 absm_3_421 -1e0
 da_3_421 dda_3_420 1e0
 da_3_421 dth_3_421 1.382309853962949e-6
 da_3_421 dda_3_421 -1e0
 t_3_421 COST 1e0
 t_3_421 absp_3_421 -1e0
 t_3_421 absm_3_421 -1e0
 th_3_422 dth_3_421 1e0
 th_3_422 dth_3_422 -1e0
 th_3_422 absp_3_422 1e0
 th_3_422 absm_3_422 -1e0
 da_3_422 dda_3_421 1e0
 da_3_422 dth_3_422 1.382309853962949e-6
 da_3_422 dda_3_422 -1e0
 t_3_422 COST 1e0
 t_3_422 absp_3_422 -1e0
 t_3_422 absm_3_422 -1e0
 th_3_423 dth_3_422 1e0
 th_3_423 dth_3_423 -1e0
 th_3_423 absp_3_423 1e0
 th_3_423 absm_3_423 -1e0
 da_3_423 dda_3_422 1e0
 da_3_423 dth_3_423 1.382309853962949e-6
 da_3_423 dda_3_423 -1e0
 t_3_423 COST 1e0
 t_3_423 absp_3_423 -1e0
 t_3_423 absm_3_423 -1e0
 th_3_424 dth_3_423 1e0
 th_3_424 dth_3_424 -1e0
 th_3_424 absp_3_424 1e0
 th_3_424 absm_3_424 -1e0
 da_3_424 dda_3_423 1e0
 da_3_424 dth_3_424 1.382309853962949e-6
 da_3_424 dda_3_424 -1e0
 t_3_424 COST 1e0
 t_3_424 absp_3_424 -1e0
 t_3_424 absm_3_424 -1e0
 th_3_425 dth_3_424 1e0
 th_3_425 dth_3_425 -1e0
 th_3_425 absp_3_425 1e0
 th_3_425 absm_3_425 -1e0
 da_3_425 dda_3_424 1e0
 da_3_425 dth_3_425 1.382309853962949e-6
 da_3_425 dda_3_425 -1e0
 t_3_425 COST 1e0
 t_3_425 absp_3_425 -1e0
 t_3_425 absm_3_425 -1e0
 th_3_426 dth_3_425 1e0
 th_3_426 dth_3_426 -1e0
 th_3_426 absp_3_426 1e0
 th_3_426 absm_3_426 -1e0
 da_3_426 dda_3_425 1e0
 da_3_426 dth_3_426 1.382309853962949e-6
 da_3_426 dda_3_426 -1e0
 t_3_426 COST 1e0
 t_3_426 absp_3_426 -1e0
 t_3_426 absm_3_426 -1e0
 th_3_427 dth_3_426 1e0
 th_3_427 dth_3_427 -1e0
 th_3_427 absp_3_427 1e0
 th_3_427 absm_3_427 -1e0
 da_3_427 dda_3_426 1e0
 da_3_427 dth_3_427 1.382309853962949e-6
 da_3_427 dda_3_427 -1e0
 t_3_427 COST 1e0
 t_3_427 absp_3_427 -1e0
 t_3_427 absm_3_427 -1e0
 th_3_428 dth_3_427 1e0
 th_3_428 dth_3_428 -1e0
 th_3_428 absp_3_428 1e0
 th_3_428 absm_3_428 -1e0
 da_3_428 dda_3_427 1e0
 da_3_428 dth_3_428 1.382309853962949e-6
 da_3_428 dda_3_428 -1e0
 t_3_428 COST 1e0
 t_3_428 absp_3_428 -1e0
 t_3_428 absm_3_428 -1e0
 th_3_429 dth_3_428 1e0
 th_3_429 dth_3_429 -1e0
 th_3_429 absp_3_429 1e0
 th_3_429 absm_3_429 -1e0
 da_3_429 dda_3_428 1e0
 da_3_429 dth_3_429 1.382309853962949e-6
 da_3_429 dda_3_429 -1e0
 t_3_429 COST 1e0
 t_3_429 absp_3_429 -1e0
 t_3_429 absm_3_429 -1e0
 th_3_430 dth_3_429 1e0
 th_3_430 dth_3_430 -1e0
 th_3_430 absp_3_430 1e0
 th_3_430 absm_3_430 -1e0
 da_3_430 dda_3_429 1e0
 da_3_430 dth_3_430 1.382309853962949e-6
 da_3_430 dda_3_430 -1e0
 t_3_430 COST 1e0
 t_3_430 absp_3_430 -1e0
 t_3_430 absm_3_430 -1e0
 th_3_431 dth_3_430 1e0
 th_3_431 dth_3_431 -1e0
 th_3_431 absp_3_431 1e0
 th_3_431 absm_3_431 -1e0
 da_3_431 dda_3_430 1e0
 da_3_431 dth_3_431 1.382309853962949e-6
 da_3_431 dda_3_431 -1e0
 t_3_431 COST 1e0
 t_3_431 absp_3_431 -1e0
 t_3_431 absm_3_431 -1e0
 th_3_432 dth_3_431 1e0
 th_3_432 dth_3_432 -1e0
 th_3_432 absp_3_432 1e0
 th_3_432 absm_3_432 -1e0
 da_3_432 dda_3_431 1e0
 da_3_432 dth_3_432 1.382309853962949e-6
 da_3_432 dda_3_432 -1e0
 t_3_432 COST 1e0
 t_3_432 absp_3_432 -1e0
 t_3_432 absm_3_432 -1e0
 th_3_433 dth_3_432 1e0
 th_3_433 dth_3_433 -1e0
 th_3_433 absp_3_433 1e0
 th_3_433 absm_3_433 -1e0
 da_3_433 dda_3_432 1e0
 da_3_433 dth_3_433 1.382309853962949e-6
 da_3_433 dda_3_433 -1e0
 t_3_433 COST 1e0
 t_3_433 absp_3_433 -1e0
 t_3_433 absm_3_433 -1e0
 th_3_434 dth_3_433 1e0
 th_3_434 dth_3_434 -1e0
 th_3_434 absp_3_434 1e0
 th_3_434 absm_3_434 -1e0
 da_3_434 dda_3_433 1e0
 da_3_434 dth_3_434 1.382309853962949e-6
 da_3_434 dda_3_434 -1e0
 t_3_434 COST 1e0
 t_3_434 absp_3_434 -1e0
 t_3_434 absm_3_434 -1e0
 th_3_435 dth_3_434 1e0
 th_3_435 dth_3_435 -1e0
 th_3_435 absp_3_435 1e0
 th_3_435 absm_3_435 -1e0
 da_3_435 dda_3_434 1e0
 da_3_435 dth_3_435 1.382309853962949e-6
 da_3_435 dda_3_435 -1e0
 t_3_435 COST 1e0
 t_3_435 absp_3_435 -1e0
 t_3_435 absm_3_435 -1e0
 th_3_436 dth_3_435 1e0
 th_3_436 dth_3_436 -1e0
 th_3_436 absp_3_436 1e0
 th_3_436 absm_3_436 -1e0
 da_3_436 dda_3_435 1e0
 da_3_436 dth_3_436 1.382309853962949e-6
 da_3_436 dda_3_436 -1e0
 t_3_436 COST 1e0
 t_3_436 absp_3_436 -1e0
 t_3_436 absm_3_436 -1e0
 th_3_437 dth_3_436 1e0
 th_3_437 dth_3_437 -1e0
 th_3_437 absp_3_437 1e0
 th_3_437 absm_3_437 -1e0
 da_3_437 dda_3_436 1e0
 da_3_437 dth_3_437 1.382309853962949e-6
 da_3_437 dda_3_437 -1e0
 t_3_437 COST 1e0
 t_3_437 absp_3_437 -1e0
 t_3_437 absm_3_437 -1e0
 th_3_438 dth_3_437 1e0
 th_3_438 dth_3_438 -1e0
 th_3_438 absp_3_438 1e0
 th_3_438 absm_3_438 -1e0
 da_3_438 dda_3_437 1e0
 da_3_438 dth_3_438 1.382309853962949e-6
 da_3_438 dda_3_438 -1e0
 t_3_438 COST 1e0
 t_3_438 absp_3_438 -1e0
 t_3_438 absm_3_438 -1e0
 th_3_439 dth_3_438 1e0
 th_3_439 dth_3_439 -1e0
 th_3_439 absp_3_439 1e0
 th_3_439 absm_3_439 -1e0
 da_3_439 dda_3_438 1e0
 da_3_439 dth_3_439 1.382309853962949e-6
 da_3_439 dda_3_439 -1e0
 t_3_439 COST 1e0
 t_3_439 absp_3_439 -1e0
 t_3_439 absm_3_439 -1e0
 th_3_440 dth_3_439 1e0
 th_3_440 dth_3_440 -1e0
 th_3_440 absp_3_440 1e0
 th_3_440 absm_3_440 -1e0
 da_3_440 dda_3_439 1e0
 da_3_440 dth_3_440 1.382309853962949e-6
 da_3_440 dda_3_440 -1e0
 t_3_440 COST 1e0
 t_3_440 absp_3_440 -1e0
 t_3_440 absm_3_440 -1e0
 th_3_441 dth_3_440 1e0
 th_3_441 dth_3_441 -1e0
 th_3_441 absp_3_441 1e0
 th_3_441 absm_3_441 -1e0
 da_3_441 dda_3_440 1e0
 da_3_441 dth_3_441 1.382309853962949e-6
 da_3_441 dda_3_441 -1e0
 t_3_441 COST 1e0
 t_3_441 absp_3_441 -1e0
 t_3_441 absm_3_441 -1e0
 th_3_442 dth_3_441 1e0
 th_3_442 dth_3_442 -1e0
 th_3_442 absp_3_442 1e0
 th_3_442 absm_3_442 -1e0
 da_3_442 dda_3_441 1e0
 da_3_442 dth_3_442 1.382309853962949e-6
 da_3_442 dda_3_442 -1e0
 t_3_442 COST 1e0
 t_3_442 absp_3_442 -1e0
 t_3_442 absm_3_442 -1e0
 th_3_443 dth_3_442 1e0
 th_3_443 dth_3_443 -1e0
 th_3_443 absp_3_443 1e0
 th_3_443 absm_3_443 -1e0
 da_3_443 dda_3_442 1e0
 da_3_443 dth_3_443 1.382309853962949e-6
 da_3_443 dda_3_443 -1e0
 t_3_443 COST 1e0
 t_3_443 absp_3_443 -1e0
 t_3_443 absm_3_443 -1e0
 th_3_444 dth_3_443 1e0
 th_3_444 dth_3_444 -1e0
 th_3_444 absp_3_444 1e0
 th_3_444 absm_3_444 -1e0
 da_3_444 dda_3_443 1e0
 da_3_444 dth_3_444 1.382309853962949e-6
 da_3_444 dda_3_444 -1e0
 t_3_444 COST 1e0
 t_3_444 absp_3_444 -1e0
 t_3_444 absm_3_444 -1e0
 th_3_445 dth_3_444 1e0
 th_3_445 dth_3_445 -1e0
 th_3_445 absp_3_445 1e0
 th_3_445 absm_3_445 -1e0
 da_3_445 dda_3_444 1e0
 da_3_445 dth_3_445 1.382309853962949e-6
 da_3_445 dda_3_445 -1e0
 t_3_445 COST 1e0
 t_3_445 absp_3_445 -1e0
 t_3_445 absm_3_445 -1e0
 th_3_446 dth_3_445 1e0
 th_3_446 dth_3_446 -1e0
 th_3_446 absp_3_446 1e0
 th_3_446 absm_3_446 -1e0
 da_3_446 dda_3_445 1e0
 da_3_446 dth_3_446 1.382309853962949e-6
 da_3_446 dda_3_446 -1e0
 t_3_446 COST 1e0
 t_3_446 absp_3_446 -1e0
 t_3_446 absm_3_446 -1e0
 th_3_447 dth_3_446 1e0
 th_3_447 dth_3_447 -1e0
 th_3_447 absp_3_447 1e0
 th_3_447 absm_3_447 -1e0
 da_3_447 dda_3_446 1e0
 da_3_447 dth_3_447 1.382309853962949e-6
 da_3_447 dda_3_447 -1e0
 t_3_447 COST 1e0
 t_3_447 absp_3_447 -1e0
 t_3_447 absm_3_447 -1e0
 th_3_448 dth_3_447 1e0
 th_3_448 dth_3_448 -1e0
 th_3_448 absp_3_448 1e0
 th_3_448 absm_3_448 -1e0
 da_3_448 dda_3_447 1e0
 da_3_448 dth_3_448 1.382309853962949e-6
 da_3_448 dda_3_448 -1e0
 t_3_448 COST 1e0
 t_3_448 absp_3_448 -1e0
 t_3_448 absm_3_448 -1e0
 th_3_449 dth_3_448 1e0
 th_3_449 dth_3_449 -1e0
 th_3_449 absp_3_449 1e0
 th_3_449 absm_3_449 -1e0
 da_3_449 dda_3_448 1e0
 da_3_449 dth_3_449 1.382309853962949e-6
 da_3_449 dda_3_449 -1e0
 t_3_449 COST 1e0
 t_3_449 absp_3_449 -1e0
 t_3_449 absm_3_449 -1e0
 th_3_450 dth_3_449 1e0
 th_3_450 dth_3_450 -1e0
 th_3_450 absp_3_450 1e0
 th_3_450 absm_3_450 -1e0
 da_3_450 dda_3_449 1e0
 da_3_450 dth_3_450 1.382309853962949e-6
 da_3_450 dda_3_450 -1e0
 t_3_450 COST 1e0
 t_3_450 absp_3_450 -1e0
 t_3_450 absm_3_450 -1e0
 th_3_451 dth_3_450 1e0
 th_3_451 dth_3_451 -1e0
 th_3_451 absp_3_451 1e0
 th_3_451 absm_3_451 -1e0
 da_3_451 dda_3_450 1e0
 da_3_451 dth_3_451 1.382309853962949e-6
 da_3_451 dda_3_451 -1e0
 t_3_451 COST 1e0
 t_3_451 absp_3_451 -1e0
 t_3_451 absm_3_451 -1e0
 th_3_452 dth_3_451 1e0
 th_3_452 dth_3_452 -1e0
 th_3_452 absp_3_452 1e0
 th_3_452 absm_3_452 -1e0
 da_3_452 dda_3_451 1e0
 da_3_452 dth_3_452 1.382309853962949e-6
 da_3_452 dda_3_452 -1e0
 t_3_452 COST 1e0
 t_3_452 absp_3_452 -1e0
 t_3_452 absm_3_452 -1e0
 th_3_453 dth_3_452 1e0
 th_3_453 dth_3_453 -1e0
 th_3_453 absp_3_453 1e0
 th_3_453 absm_3_453 -1e0
 da_3_453 dda_3_452 1e0
 da_3_453 dth_3_453 1.382309853962949e-6
 da_3_453 dda_3_453 -1e0
 t_3_453 COST 1e0
 t_3_453 absp_3_453 -1e0
 t_3_453 absm_3_453 -1e0
 th_3_454 dth_3_453 1e0
 th_3_454 dth_3_454 -1e0
 th_3_454 absp_3_454 1e0
 th_3_454 absm_3_454 -1e0
 da_3_454 dda_3_453 1e0
 da_3_454 dth_3_454 1.382309853962949e-6
 da_3_454 dda_3_454 -1e0
 t_3_454 COST 1e0
 t_3_454 absp_3_454 -1e0
 t_3_454 absm_3_454 -1e0
 th_3_455 dth_3_454 1e0
 th_3_455 dth_3_455 -1e0
 th_3_455 absp_3_455 1e0
 th_3_455 absm_3_455 -1e0
 da_3_455 dda_3_454 1e0
 da_3_455 dth_3_455 1.382309853962949e-6
 da_3_455 dda_3_455 -1e0
 t_3_455 COST 1e0
 t_3_455 absp_3_455 -1e0
 t_3_455 absm_3_455 -1e0
 th_3_456 dth_3_455 1e0
 th_3_456 dth_3_456 -1e0
 th_3_456 absp_3_456 1e0
 th_3_456 absm_3_456 -1e0
 da_3_456 dda_3_455 1e0
 da_3_456 dth_3_456 1.382309853962949e-6
 da_3_456 dda_3_456 -1e0
 t_3_456 COST 1e0
 t_3_456 absp_3_456 -1e0
 t_3_456 absm_3_456 -1e0
 th_3_457 dth_3_456 1e0
 th_3_457 dth_3_457 -1e0
 th_3_457 absp_3_457 1e0
 th_3_457 absm_3_457 -1e0
 da_3_457 dda_3_456 1e0
 da_3_457 dth_3_457 1.382309853962949e-6
 da_3_457 dda_3_457 -1e0
 t_3_457 COST 1e0
 t_3_457 absp_3_457 -1e0
 t_3_457 absm_3_457 -1e0
 th_3_458 dth_3_457 1e0
 th_3_458 dth_3_458 -1e0
 th_3_458 absp_3_458 1e0
 th_3_458 absm_3_458 -1e0
 da_3_458 dda_3_457 1e0
 da_3_458 dth_3_458 1.382309853962949e-6
 da_3_458 dda_3_458 -1e0
 t_3_458 COST 1e0
 t_3_458 absp_3_458 -1e0
 t_3_458 absm_3_458 -1e0
 th_3_459 dth_3_458 1e0
 th_3_459 dth_3_459 -1e0
 th_3_459 absp_3_459 1e0
 th_3_459 absm_3_459 -1e0
 da_3_459 dda_3_458 1e0
 da_3_459 dth_3_459 1.382309853962949e-6
 da_3_459 dda_3_459 -1e0
 t_3_459 COST 1e0
 t_3_459 absp_3_459 -1e0
 t_3_459 absm_3_459 -1e0
 th_3_460 dth_3_459 1e0
 th_3_460 dth_3_460 -1e0
 th_3_460 absp_3_460 1e0
 th_3_460 absm_3_460 -1e0
 da_3_460 dda_3_459 1e0
 da_3_460 dth_3_460 1.382309853962949e-6
 da_3_460 dda_3_460 -1e0
 t_3_460 COST 1e0
 t_3_460 absp_3_460 -1e0
 t_3_460 absm_3_460 -1e0
 th_3_461 dth_3_460 1e0
 th_3_461 dth_3_461 -1e0
 th_3_461 absp_3_461 1e0
 th_3_461 absm_3_461 -1e0
 da_3_461 dda_3_460 1e0
 da_3_461 dth_3_461 1.382309853962949e-6
 da_3_461 dda_3_461 -1e0
 t_3_461 COST 1e0
 t_3_461 absp_3_461 -1e0
 t_3_461 absm_3_461 -1e0
 th_3_462 dth_3_461 1e0
 th_3_462 dth_3_462 -1e0
 th_3_462 absp_3_462 1e0
 th_3_462 absm_3_462 -1e0
 da_3_462 dda_3_461 1e0
 da_3_462 dth_3_462 1.382309853962949e-6
 da_3_462 dda_3_462 -1e0
 t_3_462 COST 1e0
 t_3_462 absp_3_462 -1e0
 t_3_462 absm_3_462 -1e0
 th_3_463 dth_3_462 1e0
 th_3_463 dth_3_463 -1e0
 th_3_463 absp_3_463 1e0
 th_3_463 absm_3_463 -1e0
 da_3_463 dda_3_462 1e0
 da_3_463 dth_3_463 1.382309853962949e-6
 da_3_463 dda_3_463 -1e0
 t_3_463 COST 1e0
 t_3_463 absp_3_463 -1e0
 t_3_463 absm_3_463 -1e0
 th_3_464 dth_3_463 1e0
 th_3_464 dth_3_464 -1e0
 th_3_464 absp_3_464 1e0
 th_3_464 absm_3_464 -1e0
 da_3_464 dda_3_463 1e0
 da_3_464 dth_3_464 1.382309853962949e-6
 da_3_464 dda_3_464 -1e0
 t_3_464 COST 1e0
 t_3_464 absp_3_464 -1e0
 t_3_464 absm_3_464 -1e0
 th_3_465 dth_3_464 1e0
 th_3_465 dth_3_465 -1e0
 th_3_465 absp_3_465 1e0
 th_3_465 absm_3_465 -1e0
 da_3_465 dda_3_464 1e0
 da_3_465 dth_3_465 1.382309853962949e-6
 da_3_465 dda_3_465 -1e0
 t_3_465 COST 1e0
 t_3_465 absp_3_465 -1e0
 t_3_465 absm_3_465 -1e0
 th_3_466 dth_3_465 1e0
 th_3_466 dth_3_466 -1e0
 th_3_466 absp_3_466 1e0
 th_3_466 absm_3_466 -1e0
 da_3_466 dda_3_465 1e0
 da_3_466 dth_3_466 1.382309853962949e-6
 da_3_466 dda_3_466 -1e0
 t_3_466 COST 1e0
 t_3_466 absp_3_466 -1e0
 t_3_466 absm_3_466 -1e0
 th_3_467 dth_3_466 1e0
 th_3_467 dth_3_467 -1e0
 th_3_467 absp_3_467 1e0
 th_3_467 absm_3_467 -1e0
 da_3_467 dda_3_466 1e0
 da_3_467 dth_3_467 1.382309853962949e-6
 da_3_467 dda_3_467 -1e0
 t_3_467 COST 1e0
 t_3_467 absp_3_467 -1e0
 t_3_467 absm_3_467 -1e0
 th_3_468 dth_3_467 1e0
 th_3_468 dth_3_468 -1e0
 th_3_468 absp_3_468 1e0
 th_3_468 absm_3_468 -1e0
 da_3_468 dda_3_467 1e0
 da_3_468 dth_3_468 1.382309853962949e-6
 da_3_468 dda_3_468 -1e0
 t_3_468 COST 1e0
 t_3_468 absp_3_468 -1e0
 t_3_468 absm_3_468 -1e0
 th_3_469 dth_3_468 1e0
 th_3_469 dth_3_469 -1e0
 th_3_469 absp_3_469 1e0
 th_3_469 absm_3_469 -1e0
 da_3_469 dda_3_468 1e0
 da_3_469 dth_3_469 1.382309853962949e-6
 da_3_469 dda_3_469 -1e0
 t_3_469 COST 1e0
 t_3_469 absp_3_469 -1e0
 t_3_469 absm_3_469 -1e0
 th_3_470 dth_3_469 1e0
 th_3_470 dth_3_470 -1e0
 th_3_470 absp_3_470 1e0
 th_3_470 absm_3_470 -1e0
 da_3_470 dda_3_469 1e0
 da_3_470 dth_3_470 1.382309853962949e-6
 da_3_470 dda_3_470 -1e0
 t_3_470 COST 1e0
 t_3_470 absp_3_470 -1e0
 t_3_470 absm_3_470 -1e0
 th_3_471 dth_3_470 1e0
 th_3_471 dth_3_471 -1e0
 th_3_471 absp_3_471 1e0
 th_3_471 absm_3_471 -1e0
 da_3_471 dda_3_470 1e0
 da_3_471 dth_3_471 1.382309853962949e-6
 da_3_471 dda_3_471 -1e0
 t_3_471 COST 1e0
 t_3_471 absp_3_471 -1e0
 t_3_471 absm_3_471 -1e0
 th_3_472 dth_3_471 1e0
 th_3_472 dth_3_472 -1e0
 th_3_472 absp_3_472 1e0
 th_3_472 absm_3_472 -1e0
 da_3_472 dda_3_471 1e0
 da_3_472 dth_3_472 1.382309853962949e-6
 da_3_472 dda_3_472 -1e0
 t_3_472 COST 1e0
 t_3_472 absp_3_472 -1e0
 t_3_472 absm_3_472 -1e0
 th_3_473 dth_3_472 1e0
 th_3_473 dth_3_473 -1e0
 th_3_473 absp_3_473 1e0
 th_3_473 absm_3_473 -1e0
 da_3_473 dda_3_472 1e0
 da_3_473 dth_3_473 1.382309853962949e-6
 da_3_473 dda_3_473 -1e0
 t_3_473 COST 1e0
 t_3_473 absp_3_473 -1e0
 t_3_473 absm_3_473 -1e0
 th_3_474 dth_3_473 1e0
 th_3_474 dth_3_474 -1e0
 th_3_474 absp_3_474 1e0
 th_3_474 absm_3_474 -1e0
 da_3_474 dda_3_473 1e0
 da_3_474 dth_3_474 1.382309853962949e-6
 da_3_474 dda_3_474 -1e0
 t_3_474 COST 1e0
 t_3_474 absp_3_474 -1e0
 t_3_474 absm_3_474 -1e0
 th_3_475 dth_3_474 1e0
 th_3_475 dth_3_475 -1e0
 th_3_475 absp_3_475 1e0
 th_3_475 absm_3_475 -1e0
 da_3_475 dda_3_474 1e0
 da_3_475 dth_3_475 1.382309853962949e-6
 da_3_475 dda_3_475 -1e0
 t_3_475 COST 1e0
 t_3_475 absp_3_475 -1e0
 t_3_475 absm_3_475 -1e0
 th_3_476 dth_3_475 1e0
 th_3_476 dth_3_476 -1e0
 th_3_476 absp_3_476 1e0
 th_3_476 absm_3_476 -1e0
 da_3_476 dda_3_475 1e0
 da_3_476 dth_3_476 1.382309853962949e-6
 da_3_476 dda_3_476 -1e0
 t_3_476 COST 1e0
 t_3_476 absp_3_476 -1e0
 t_3_476 absm_3_476 -1e0
 th_3_477 dth_3_476 1e0
 th_3_477 dth_3_477 -1e0
 th_3_477 absp_3_477 1e0
 th_3_477 absm_3_477 -1e0
 da_3_477 dda_3_476 1e0
 da_3_477 dth_3_477 1.382309853962949e-6
 da_3_477 dda_3_477 -1e0
 t_3_477 COST 1e0
 t_3_477 absp_3_477 -1e0
 t_3_477 absm_3_477 -1e0
 th_3_478 dth_3_477 1e0
 th_3_478 dth_3_478 -1e0
 th_3_478 absp_3_478 1e0
 th_3_478 absm_3_478 -1e0
 da_3_478 dda_3_477 1e0
 da_3_478 dth_3_478 1.382309853962949e-6
 da_3_478 dda_3_478 -1e0
 t_3_478 COST 1e0
 t_3_478 absp_3_478 -1e0
 t_3_478 absm_3_478 -1e0
 th_3_479 dth_3_478 1e0
 th_3_479 dth_3_479 -1e0
 th_3_479 absp_3_479 1e0
 th_3_479 absm_3_479 -1e0
 da_3_479 dda_3_478 1e0
 da_3_479 dth_3_479 1.382309853962949e-6
 da_3_479 dda_3_479 -1e0
 t_3_479 COST 1e0
 t_3_479 absp_3_479 -1e0
 t_3_479 absm_3_479 -1e0
 th_3_480 dth_3_479 1e0
 th_3_480 dth_3_480 -1e0
 th_3_480 absp_3_480 1e0
 th_3_480 absm_3_480 -1e0
 da_3_480 dda_3_479 1e0
 da_3_480 dth_3_480 1.382309853962949e-6
 da_3_480 dda_3_480 -1e0
 t_3_480 COST 1e0
 t_3_480 absp_3_480 -1e0
 t_3_480 absm_3_480 -1e0
 th_3_481 dth_3_480 1e0
 th_3_481 dth_3_481 -1e0
 th_3_481 absp_3_481 1e0
 th_3_481 absm_3_481 -1e0
 da_3_481 dda_3_480 1e0
 da_3_481 dth_3_481 1.382309853962949e-6
 da_3_481 dda_3_481 -1e0
 t_3_481 COST 1e0
 t_3_481 absp_3_481 -1e0
 t_3_481 absm_3_481 -1e0
 th_3_482 dth_3_481 1e0
 th_3_482 dth_3_482 -1e0
 th_3_482 absp_3_482 1e0
 th_3_482 absm_3_482 -1e0
 da_3_482 dda_3_481 1e0
 da_3_482 dth_3_482 1.382309853962949e-6
 da_3_482 dda_3_482 -1e0
 t_3_482 COST 1e0
 t_3_482 absp_3_482 -1e0
 t_3_482 absm_3_482 -1e0
 th_3_483 dth_3_482 1e0
 th_3_483 dth_3_483 -1e0
 th_3_483 absp_3_483 1e0
 th_3_483 absm_3_483 -1e0
 da_3_483 dda_3_482 1e0
 da_3_483 dth_3_483 1.382309853962949e-6
 da_3_483 dda_3_483 -1e0
 t_3_483 COST 1e0
 t_3_483 absp_3_483 -1e0
 t_3_483 absm_3_483 -1e0
 th_3_484 dth_3_483 1e0
 th_3_484 dth_3_484 -1e0
 th_3_484 absp_3_484 1e0
 th_3_484 absm_3_484 -1e0
 da_3_484 dda_3_483 1e0
 da_3_484 dth_3_484 1.382309853962949e-6
 da_3_484 dda_3_484 -1e0
 t_3_484 COST 1e0
 t_3_484 absp_3_484 -1e0
 t_3_484 absm_3_484 -1e0
 th_3_485 dth_3_484 1e0
 th_3_485 dth_3_485 -1e0
 th_3_485 absp_3_485 1e0
 th_3_485 absm_3_485 -1e0
 da_3_485 dda_3_484 1e0
 da_3_485 dth_3_485 1.382309853962949e-6
 da_3_485 dda_3_485 -1e0
 t_3_485 COST 1e0
 t_3_485 absp_3_485 -1e0
 t_3_485 absm_3_485 -1e0
 th_3_486 dth_3_485 1e0
 th_3_486 dth_3_486 -1e0
 th_3_486 absp_3_486 1e0
 th_3_486 absm_3_486 -1e0
 da_3_486 dda_3_485 1e0
 da_3_486 dth_3_486 1.382309853962949e-6
 da_3_486 dda_3_486 -1e0
 t_3_486 COST 1e0
 t_3_486 absp_3_486 -1e0
 t_3_486 absm_3_486 -1e0
 th_3_487 dth_3_486 1e0
 th_3_487 dth_3_487 -1e0
 th_3_487 absp_3_487 1e0
 th_3_487 absm_3_487 -1e0
 da_3_487 dda_3_486 1e0
 da_3_487 dth_3_487 1.382309853962949e-6
 da_3_487 dda_3_487 -1e0
 t_3_487 COST 1e0
 t_3_487 absp_3_487 -1e0
 t_3_487 absm_3_487 -1e0
 th_3_488 dth_3_487 1e0
 th_3_488 dth_3_488 -1e0
 th_3_488 absp_3_488 1e0
 th_3_488 absm_3_488 -1e0
 da_3_488 dda_3_487 1e0
 da_3_488 dth_3_488 1.382309853962949e-6
 da_3_488 dda_3_488 -1e0
 t_3_488 COST 1e0
 t_3_488 absp_3_488 -1e0
 t_3_488 absm_3_488 -1e0
 th_3_489 dth_3_488 1e0
 th_3_489 dth_3_489 -1e0
 th_3_489 absp_3_489 1e0
 th_3_489 absm_3_489 -1e0
 da_3_489 dda_3_488 1e0
 da_3_489 dth_3_489 1.382309853962949e-6
 da_3_489 dda_3_489 -1e0
 t_3_489 COST 1e0
 t_3_489 absp_3_489 -1e0
 t_3_489 absm_3_489 -1e0
 th_3_490 dth_3_489 1e0
 th_3_490 dth_3_490 -1e0
 th_3_490 absp_3_490 1e0
 th_3_490 absm_3_490 -1e0
 da_3_490 dda_3_489 1e0
 da_3_490 dth_3_490 1.382309853962949e-6
 da_3_490 dda_3_490 -1e0
 t_3_490 COST 1e0
 t_3_490 absp_3_490 -1e0
 t_3_490 absm_3_490 -1e0
 th_3_491 dth_3_490 1e0
 th_3_491 dth_3_491 -1e0
 th_3_491 absp_3_491 1e0
 th_3_491 absm_3_491 -1e0
 da_3_491 dda_3_490 1e0
 da_3_491 dth_3_491 1.382309853962949e-6
 da_3_491 dda_3_491 -1e0
 t_3_491 COST 1e0
 t_3_491 absp_3_491 -1e0
 t_3_491 absm_3_491 -1e0
 th_3_492 dth_3_491 1e0
 th_3_492 dth_3_492 -1e0
 th_3_492 absp_3_492 1e0
 th_3_492 absm_3_492 -1e0
 da_3_492 dda_3_491 1e0
 da_3_492 dth_3_492 1.382309853962949e-6
 da_3_492 dda_3_492 -1e0
 t_3_492 COST 1e0
 t_3_492 absp_3_492 -1e0
 t_3_492 absm_3_492 -1e0
 th_3_493 dth_3_492 1e0
 th_3_493 dth_3_493 -1e0
 th_3_493 absp_3_493 1e0
 th_3_493 absm_3_493 -1e0
 da_3_493 dda_3_492 1e0
 da_3_493 dth_3_493 1.382309853962949e-6
 da_3_493 dda_3_493 -1e0
 t_3_493 COST 1e0
 t_3_493 absp_3_493 -1e0
 t_3_493 absm_3_493 -1e0
 th_3_494 dth_3_493 1e0
 th_3_494 dth_3_494 -1e0
 th_3_494 absp_3_494 1e0
 th_3_494 absm_3_494 -1e0
 da_3_494 dda_3_493 1e0
 da_3_494 dth_3_494 1.382309853962949e-6
 da_3_494 dda_3_494 -1e0
 t_3_494 COST 1e0
 t_3_494 absp_3_494 -1e0
 t_3_494 absm_3_494 -1e0
 th_3_495 dth_3_494 1e0
 th_3_495 dth_3_495 -1e0
 th_3_495 absp_3_495 1e0
 th_3_495 absm_3_495 -1e0
 da_3_495 dda_3_494 1e0
 da_3_495 dth_3_495 1.382309853962949e-6
 da_3_495 dda_3_495 -1e0
 t_3_495 COST 1e0
 t_3_495 absp_3_495 -1e0
 t_3_495 absm_3_495 -1e0
 th_3_496 dth_3_495 1e0
 th_3_496 dth_3_496 -1e0
 th_3_496 absp_3_496 1e0
 th_3_496 absm_3_496 -1e0
 da_3_496 dda_3_495 1e0
 da_3_496 dth_3_496 1.382309853962949e-6
 da_3_496 dda_3_496 -1e0
 t_3_496 COST 1e0
 t_3_496 absp_3_496 -1e0
 t_3_496 absm_3_496 -1e0
 th_3_497 dth_3_496 1e0
 th_3_497 dth_3_497 -1e0
 th_3_497 absp_3_497 1e0
 th_3_497 absm_3_497 -1e0
 da_3_497 dda_3_496 1e0
 da_3_497 dth_3_497 1.382309853962949e-6
 da_3_497 dda_3_497 -1e0
 t_3_497 COST 1e0
 t_3_497 absp_3_497 -1e0
 t_3_497 absm_3_497 -1e0
 th_3_498 dth_3_497 1e0
 th_3_498 dth_3_498 -1e0
 th_3_498 absp_3_498 1e0
 th_3_498 absm_3_498 -1e0
 da_3_498 dda_3_497 1e0
 da_3_498 dth_3_498 1.382309853962949e-6
 da_3_498 dda_3_498 -1e0
 t_3_498 COST 1e0
 t_3_498 absp_3_498 -1e0
 t_3_498 absm_3_498 -1e0
 th_3_499 dth_3_498 1e0
 th_3_499 dth_3_499 -1e0
 th_3_499 absp_3_499 1e0
 th_3_499 absm_3_499 -1e0
 da_3_499 dda_3_498 1e0
 da_3_499 dth_3_499 1.382309853962949e-6
 da_3_499 dda_3_499 -1e0
 t_3_499 COST 1e0
 t_3_499 absp_3_499 -1e0
 t_3_499 absm_3_499 -1e0
 th_3_500 dth_3_499 1e0
 th_3_500 dth_3_500 -1e0
 th_3_500 absp_3_500 1e0
 th_3_500 absm_3_500 -1e0
 da_3_500 dda_3_499 1e0
 da_3_500 dth_3_500 1.382309853962949e-6
 da_3_500 dda_3_500 -1e0
 t_3_500 COST 1e0
 t_3_500 absp_3_500 -1e0
 t_3_500 absm_3_500 -1e0
 th_3_501 dth_3_500 1e0
 th_3_501 dth_3_501 -1e0
 th_3_501 absp_3_501 1e0
 th_3_501 absm_3_501 -1e0
 da_3_501 dda_3_500 1e0
 da_3_501 dth_3_501 1.382309853962949e-6
 da_3_501 dda_3_501 -1e0
 t_3_501 COST 1e0
 t_3_501 absp_3_501 -1e0
 t_3_501 absm_3_501 -1e0
 th_3_502 dth_3_501 1e0
 th_3_502 dth_3_502 -1e0
 th_3_502 absp_3_502 1e0
 th_3_502 absm_3_502 -1e0
 da_3_502 dda_3_501 1e0
 da_3_502 dth_3_502 1.382309853962949e-6
 da_3_502 dda_3_502 -1e0
 t_3_502 COST 1e0
 t_3_502 absp_3_502 -1e0
 t_3_502 absm_3_502 -1e0
 th_3_503 dth_3_502 1e0
 th_3_503 dth_3_503 -1e0
 th_3_503 absp_3_503 1e0
 th_3_503 absm_3_503 -1e0
 da_3_503 dda_3_502 1e0
 da_3_503 dth_3_503 1.382309853962949e-6
 da_3_503 dda_3_503 -1e0
 t_3_503 COST 1e0
 t_3_503 absp_3_503 -1e0
 t_3_503 absm_3_503 -1e0
 th_3_504 dth_3_503 1e0
 th_3_504 dth_3_504 -1e0
 th_3_504 absp_3_504 1e0
 th_3_504 absm_3_504 -1e0
 da_3_504 dda_3_503 1e0
 da_3_504 dth_3_504 1.382309853962949e-6
 da_3_504 dda_3_504 -1e0
 t_3_504 COST 1e0
 t_3_504 absp_3_504 -1e0
 t_3_504 absm_3_504 -1e0
 th_3_505 dth_3_504 1e0
 th_3_505 dth_3_505 -1e0
 th_3_505 absp_3_505 1e0
 th_3_505 absm_3_505 -1e0
 da_3_505 dda_3_504 1e0
 da_3_505 dth_3_505 1.382309853962949e-6
 da_3_505 dda_3_505 -1e0
 t_3_505 COST 1e0
 t_3_505 absp_3_505 -1e0
 t_3_505 absm_3_505 -1e0
 th_3_506 dth_3_505 1e0
 th_3_506 dth_3_506 -1e0
 th_3_506 absp_3_506 1e0
 th_3_506 absm_3_506 -1e0
 da_3_506 dda_3_505 1e0
 da_3_506 dth_3_506 1.382309853962949e-6
 da_3_506 dda_3_506 -1e0
 t_3_506 COST 1e0
 t_3_506 absp_3_506 -1e0
 t_3_506 absm_3_506 -1e0
 th_3_507 dth_3_506 1e0
 th_3_507 dth_3_507 -1e0
 th_3_507 absp_3_507 1e0
 th_3_507 absm_3_507 -1e0
 da_3_507 dda_3_506 1e0
 da_3_507 dth_3_507 1.382309853962949e-6
 da_3_507 dda_3_507 -1e0
 t_3_507 COST 1e0
 t_3_507 absp_3_507 -1e0
 t_3_507 absm_3_507 -1e0
 th_3_508 dth_3_507 1e0
 th_3_508 dth_3_508 -1e0
 th_3_508 absp_3_508 1e0
 th_3_508 absm_3_508 -1e0
 da_3_508 dda_3_507 1e0
 da_3_508 dth_3_508 1.382309853962949e-6
 da_3_508 dda_3_508 -1e0
 t_3_508 COST 1e0
 t_3_508 absp_3_508 -1e0
 t_3_508 absm_3_508 -1e0
 th_3_509 dth_3_508 1e0
 th_3_509 dth_3_509 -1e0
 th_3_509 absp_3_509 1e0
 th_3_509 absm_3_509 -1e0
 da_3_509 dda_3_508 1e0
 da_3_509 dth_3_509 1.382309853962949e-6
 da_3_509 dda_3_509 -1e0
 t_3_509 COST 1e0
 t_3_509 absp_3_509 -1e0
 t_3_509 absm_3_509 -1e0
 th_3_510 dth_3_509 1e0
 th_3_510 dth_3_510 -1e0
 th_3_510 absp_3_510 1e0
 th_3_510 absm_3_510 -1e0
 da_3_510 dda_3_509 1e0
 da_3_510 dth_3_510 1.382309853962949e-6
 da_3_510 dda_3_510 -1e0
 t_3_510 COST 1e0
 t_3_510 absp_3_510 -1e0
 t_3_510 absm_3_510 -1e0
 th_3_511 dth_3_510 1e0
 th_3_511 dth_3_511 -1e0
 th_3_511 absp_3_511 1e0
 th_3_511 absm_3_511 -1e0
 da_3_511 dda_3_510 1e0
 da_3_511 dth_3_511 1.382309853962949e-6
 da_3_511 dda_3_511 -1e0
 t_3_511 COST 1e0
 t_3_511 absp_3_511 -1e0
 t_3_511 absm_3_511 -1e0
 th_3_512 dth_3_511 1e0
 th_3_512 dth_3_512 -1e0
 th_3_512 absp_3_512 1e0
 th_3_512 absm_3_512 -1e0
 da_3_512 dda_3_511 1e0
 da_3_512 dth_3_512 1.382309853962949e-6
 da_3_512 dda_3_512 -1e0
 t_3_512 COST 1e0
 t_3_512 absp_3_512 -1e0
 t_3_512 absm_3_512 -1e0
 th_3_513 dth_3_512 1e0
 th_3_513 dth_3_513 -1e0
 th_3_513 absp_3_513 1e0
 th_3_513 absm_3_513 -1e0
 da_3_513 dda_3_512 1e0
 da_3_513 dth_3_513 1.382309853962949e-6
 da_3_513 dda_3_513 -1e0
 t_3_513 COST 1e0
 t_3_513 absp_3_513 -1e0
 t_3_513 absm_3_513 -1e0
 th_3_514 dth_3_513 1e0
 th_3_514 dth_3_514 -1e0
 th_3_514 absp_3_514 1e0
 th_3_514 absm_3_514 -1e0
 da_3_514 dda_3_513 1e0
 da_3_514 dth_3_514 1.382309853962949e-6
 da_3_514 dda_3_514 -1e0
 t_3_514 COST 1e0
 t_3_514 absp_3_514 -1e0
 t_3_514 absm_3_514 -1e0
 th_3_515 dth_3_514 1e0
 th_3_515 dth_3_515 -1e0
 th_3_515 absp_3_515 1e0
 th_3_515 absm_3_515 -1e0
 da_3_515 dda_3_514 1e0
 da_3_515 dth_3_515 1.382309853962949e-6
 da_3_515 dda_3_515 -1e0
 t_3_515 COST 1e0
 t_3_515 absp_3_515 -1e0
 t_3_515 absm_3_515 -1e0
 th_3_516 dth_3_515 1e0
 th_3_516 dth_3_516 -1e0
 th_3_516 absp_3_516 1e0
 th_3_516 absm_3_516 -1e0
 da_3_516 dda_3_515 1e0
 da_3_516 dth_3_516 1.382309853962949e-6
 da_3_516 dda_3_516 -1e0
 t_3_516 COST 1e0
 t_3_516 absp_3_516 -1e0
 t_3_516 absm_3_516 -1e0
 th_3_517 dth_3_516 1e0
 th_3_517 dth_3_517 -1e0
 th_3_517 absp_3_517 1e0
 th_3_517 absm_3_517 -1e0
 da_3_517 dda_3_516 1e0
 da_3_517 dth_3_517 1.382309853962949e-6
 da_3_517 dda_3_517 -1e0
 t_3_517 COST 1e0
 t_3_517 absp_3_517 -1e0
 t_3_517 absm_3_517 -1e0
 th_3_518 dth_3_517 1e0
 th_3_518 dth_3_518 -1e0
 th_3_518 absp_3_518 1e0
 th_3_518 absm_3_518 -1e0
 da_3_518 dda_3_517 1e0
 da_3_518 dth_3_518 1.382309853962949e-6
 da_3_518 dda_3_518 -1e0
 t_3_518 COST 1e0
 t_3_518 absp_3_518 -1e0
 t_3_518 absm_3_518 -1e0
 th_3_519 dth_3_518 1e0
 th_3_519 dth_3_519 -1e0
 th_3_519 absp_3_519 1e0
 th_3_519 absm_3_519 -1e0
 da_3_519 dda_3_518 1e0
 da_3_519 dth_3_519 1.382309853962949e-6
 da_3_519 dda_3_519 -1e0
 t_3_519 COST 1e0
 t_3_519 absp_3_519 -1e0
 t_3_519 absm_3_519 -1e0
 th_3_520 dth_3_519 1e0
 th_3_520 dth_3_520 -1e0
 th_3_520 absp_3_520 1e0
 th_3_520 absm_3_520 -1e0
 da_3_520 dda_3_519 1e0
 da_3_520 dth_3_520 1.382309853962949e-6
 da_3_520 dda_3_520 -1e0
 t_3_520 COST 1e0
 t_3_520 absp_3_520 -1e0
 t_3_520 absm_3_520 -1e0
 th_3_521 dth_3_520 1e0
 th_3_521 dth_3_521 -1e0
 th_3_521 absp_3_521 1e0
 th_3_521 absm_3_521 -1e0
 da_3_521 dda_3_520 1e0
 da_3_521 dth_3_521 1.382309853962949e-6
 da_3_521 dda_3_521 -1e0
 t_3_521 COST 1e0
 t_3_521 absp_3_521 -1e0
 t_3_521 absm_3_521 -1e0
 th_3_522 dth_3_521 1e0
 th_3_522 dth_3_522 -1e0
 th_3_522 absp_3_522 1e0
 th_3_522 absm_3_522 -1e0
 da_3_522 dda_3_521 1e0
 da_3_522 dth_3_522 1.382309853962949e-6
 da_3_522 dda_3_522 -1e0
 t_3_522 COST 1e0
 t_3_522 absp_3_522 -1e0
 t_3_522 absm_3_522 -1e0
 th_3_523 dth_3_522 1e0
 th_3_523 dth_3_523 -1e0
 th_3_523 absp_3_523 1e0
 th_3_523 absm_3_523 -1e0
 da_3_523 dda_3_522 1e0
 da_3_523 dth_3_523 1.382309853962949e-6
 da_3_523 dda_3_523 -1e0
 t_3_523 COST 1e0
 t_3_523 absp_3_523 -1e0
 t_3_523 absm_3_523 -1e0
 th_3_524 dth_3_523 1e0
 th_3_524 dth_3_524 -1e0
 th_3_524 absp_3_524 1e0
 th_3_524 absm_3_524 -1e0
 da_3_524 dda_3_523 1e0
 da_3_524 dth_3_524 1.382309853962949e-6
 da_3_524 dda_3_524 -1e0
 t_3_524 COST 1e0
 t_3_524 absp_3_524 -1e0
 t_3_524 absm_3_524 -1e0
 th_3_525 dth_3_524 1e0
 th_3_525 dth_3_525 -1e0
 th_3_525 absp_3_525 1e0
 th_3_525 absm_3_525 -1e0
 da_3_525 dda_3_524 1e0
 da_3_525 dth_3_525 1.382309853962949e-6
 da_3_525 dda_3_525 -1e0
 t_3_525 COST 1e0
 t_3_525 absp_3_525 -1e0
 t_3_525 absm_3_525 -1e0
 th_3_526 dth_3_525 1e0
 th_3_526 dth_3_526 -1e0
 th_3_526 absp_3_526 1e0
 th_3_526 absm_3_526 -1e0
 da_3_526 dda_3_525 1e0
 da_3_526 dth_3_526 1.382309853962949e-6
 da_3_526 dda_3_526 -1e0
 t_3_526 COST 1e0
 t_3_526 absp_3_526 -1e0
 t_3_526 absm_3_526 -1e0
 th_3_527 dth_3_526 1e0
 th_3_527 dth_3_527 -1e0
 th_3_527 absp_3_527 1e0
 th_3_527 absm_3_527 -1e0
 da_3_527 dda_3_526 1e0
 da_3_527 dth_3_527 1.382309853962949e-6
 da_3_527 dda_3_527 -1e0
 t_3_527 COST 1e0
 t_3_527 absp_3_527 -1e0
 t_3_527 absm_3_527 -1e0
 th_3_528 dth_3_527 1e0
 th_3_528 dth_3_528 -1e0
 th_3_528 absp_3_528 1e0
 th_3_528 absm_3_528 -1e0
 da_3_528 dda_3_527 1e0
 da_3_528 dth_3_528 1.382309853962949e-6
 da_3_528 dda_3_528 -1e0
 t_3_528 COST 1e0
 t_3_528 absp_3_528 -1e0
 t_3_528 absm_3_528 -1e0
 th_3_529 dth_3_528 1e0
 th_3_529 dth_3_529 -1e0
 th_3_529 absp_3_529 1e0
 th_3_529 absm_3_529 -1e0
 da_3_529 dda_3_528 1e0
 da_3_529 dth_3_529 1.382309853962949e-6
 da_3_529 dda_3_529 -1e0
 t_3_529 COST 1e0
 t_3_529 absp_3_529 -1e0
 t_3_529 absm_3_529 -1e0
 th_3_530 dth_3_529 1e0
 th_3_530 dth_3_530 -1e0
 th_3_530 absp_3_530 1e0
 th_3_530 absm_3_530 -1e0
 da_3_530 dda_3_529 1e0
 da_3_530 dth_3_530 1.382309853962949e-6
 da_3_530 dda_3_530 -1e0
 t_3_530 COST 1e0
 t_3_530 absp_3_530 -1e0
 t_3_530 absm_3_530 -1e0
 th_3_531 dth_3_530 1e0
 th_3_531 dth_3_531 -1e0
 th_3_531 absp_3_531 1e0
 th_3_531 absm_3_531 -1e0
 da_3_531 dda_3_530 1e0
 da_3_531 dth_3_531 1.382309853962949e-6
 da_3_531 dda_3_531 -1e0
 t_3_531 COST 1e0
 t_3_531 absp_3_531 -1e0
 t_3_531 absm_3_531 -1e0
 th_3_532 dth_3_531 1e0
 th_3_532 dth_3_532 -1e0
 th_3_532 absp_3_532 1e0
 th_3_532 absm_3_532 -1e0
 da_3_532 dda_3_531 1e0
 da_3_532 dth_3_532 1.382309853962949e-6
 da_3_532 dda_3_532 -1e0
 t_3_532 COST 1e0
 t_3_532 absp_3_532 -1e0
 t_3_532 absm_3_532 -1e0
 th_3_533 dth_3_532 1e0
 th_3_533 dth_3_533 -1e0
 th_3_533 absp_3_533 1e0
 th_3_533 absm_3_533 -1e0
 da_3_533 dda_3_532 1e0
 da_3_533 dth_3_533 1.382309853962949e-6
 da_3_533 dda_3_533 -1e0
 t_3_533 COST 1e0
 t_3_533 absp_3_533 -1e0
 t_3_533 absm_3_533 -1e0
 th_3_534 dth_3_533 1e0
 th_3_534 dth_3_534 -1e0
 th_3_534 absp_3_534 1e0
 th_3_534 absm_3_534 -1e0
 da_3_534 dda_3_533 1e0
 da_3_534 dth_3_534 1.382309853962949e-6
 da_3_534 dda_3_534 -1e0
 t_3_534 COST 1e0
 t_3_534 absp_3_534 -1e0
 t_3_534 absm_3_534 -1e0
 th_3_535 dth_3_534 1e0
 th_3_535 dth_3_535 -1e0
 th_3_535 absp_3_535 1e0
 th_3_535 absm_3_535 -1e0
 da_3_535 dda_3_534 1e0
 da_3_535 dth_3_535 1.382309853962949e-6
 da_3_535 dda_3_535 -1e0
 t_3_535 COST 1e0
 t_3_535 absp_3_535 -1e0
 t_3_535 absm_3_535 -1e0
 th_3_536 dth_3_535 1e0
 th_3_536 dth_3_536 -1e0
 th_3_536 absp_3_536 1e0
 th_3_536 absm_3_536 -1e0
 da_3_536 dda_3_535 1e0
 da_3_536 dth_3_536 1.382309853962949e-6
 da_3_536 dda_3_536 -1e0
 t_3_536 COST 1e0
 t_3_536 absp_3_536 -1e0
 t_3_536 absm_3_536 -1e0
 th_3_537 dth_3_536 1e0
 th_3_537 dth_3_537 -1e0
 th_3_537 absp_3_537 1e0
 th_3_537 absm_3_537 -1e0
 da_3_537 dda_3_536 1e0
 da_3_537 dth_3_537 1.382309853962949e-6
 da_3_537 dda_3_537 -1e0
 t_3_537 COST 1e0
 t_3_537 absp_3_537 -1e0
 t_3_537 absm_3_537 -1e0
 th_3_538 dth_3_537 1e0
 th_3_538 dth_3_538 -1e0
 th_3_538 absp_3_538 1e0
 th_3_538 absm_3_538 -1e0
 da_3_538 dda_3_537 1e0
 da_3_538 dth_3_538 1.382309853962949e-6
 da_3_538 dda_3_538 -1e0
 t_3_538 COST 1e0
 t_3_538 absp_3_538 -1e0
 t_3_538 absm_3_538 -1e0
 th_3_539 dth_3_538 1e0
 th_3_539 dth_3_539 -1e0
 th_3_539 absp_3_539 1e0
 th_3_539 absm_3_539 -1e0
 da_3_539 dda_3_538 1e0
 da_3_539 dth_3_539 1.382309853962949e-6
 da_3_539 dda_3_539 -1e0
 t_3_539 COST 1e0
 t_3_539 absp_3_539 -1e0
 t_3_539 absm_3_539 -1e0
 th_3_540 dth_3_539 1e0
 th_3_540 dth_3_540 -1e0
 th_3_540 absp_3_540 1e0
 th_3_540 absm_3_540 -1e0
 da_3_540 dda_3_539 1e0
 da_3_540 dth_3_540 1.382309853962949e-6
 da_3_540 dda_3_540 -1e0
 t_3_540 COST 1e0
 t_3_540 absp_3_540 -1e0
 t_3_540 absm_3_540 -1e0
 th_3_541 dth_3_540 1e0
 th_3_541 dth_3_541 -1e0
 th_3_541 absp_3_541 1e0
 th_3_541 absm_3_541 -1e0
 da_3_541 dda_3_540 1e0
 da_3_541 dth_3_541 1.382309853962949e-6
 da_3_541 dda_3_541 -1e0
 t_3_541 COST 1e0
 t_3_541 absp_3_541 -1e0
 t_3_541 absm_3_541 -1e0
 th_3_542 dth_3_541 1e0
 th_3_542 dth_3_542 -1e0
 th_3_542 absp_3_542 1e0
 th_3_542 absm_3_542 -1e0
 da_3_542 dda_3_541 1e0
 da_3_542 dth_3_542 1.382309853962949e-6
 da_3_542 dda_3_542 -1e0
 t_3_542 COST 1e0
 t_3_542 absp_3_542 -1e0
 t_3_542 absm_3_542 -1e0
 th_3_543 dth_3_542 1e0
 th_3_543 dth_3_543 -1e0
 th_3_543 absp_3_543 1e0
 th_3_543 absm_3_543 -1e0
 da_3_543 dda_3_542 1e0
 da_3_543 dth_3_543 1.382309853962949e-6
 da_3_543 dda_3_543 -1e0
 t_3_543 COST 1e0
 t_3_543 absp_3_543 -1e0
 t_3_543 absm_3_543 -1e0
 th_3_544 dth_3_543 1e0
 th_3_544 dth_3_544 -1e0
 th_3_544 absp_3_544 1e0
 th_3_544 absm_3_544 -1e0
 da_3_544 dda_3_543 1e0
 da_3_544 dth_3_544 1.382309853962949e-6
 da_3_544 dda_3_544 -1e0
 t_3_544 COST 1e0
 t_3_544 absp_3_544 -1e0
 t_3_544 absm_3_544 -1e0
 th_3_545 dth_3_544 1e0
 th_3_545 dth_3_545 -1e0
 th_3_545 absp_3_545 1e0
 th_3_545 absm_3_545 -1e0
 da_3_545 dda_3_544 1e0
 da_3_545 dth_3_545 1.382309853962949e-6
 da_3_545 dda_3_545 -1e0
 t_3_545 COST 1e0
 t_3_545 absp_3_545 -1e0
 t_3_545 absm_3_545 -1e0
 th_3_546 dth_3_545 1e0
 th_3_546 dth_3_546 -1e0
 th_3_546 absp_3_546 1e0
 th_3_546 absm_3_546 -1e0
 da_3_546 dda_3_545 1e0
 da_3_546 dth_3_546 1.382309853962949e-6
 da_3_546 dda_3_546 -1e0
 t_3_546 COST 1e0
 t_3_546 absp_3_546 -1e0
 t_3_546 absm_3_546 -1e0
 th_3_547 dth_3_546 1e0
 th_3_547 dth_3_547 -1e0
 th_3_547 absp_3_547 1e0
 th_3_547 absm_3_547 -1e0
 da_3_547 dda_3_546 1e0
 da_3_547 dth_3_547 1.382309853962949e-6
 da_3_547 dda_3_547 -1e0
 t_3_547 COST 1e0
 t_3_547 absp_3_547 -1e0
 t_3_547 absm_3_547 -1e0
 th_3_548 dth_3_547 1e0
 th_3_548 dth_3_548 -1e0
 th_3_548 absp_3_548 1e0
 th_3_548 absm_3_548 -1e0
 da_3_548 dda_3_547 1e0
 da_3_548 dth_3_548 1.382309853962949e-6
 da_3_548 dda_3_548 -1e0
 t_3_548 COST 1e0
 t_3_548 absp_3_548 -1e0
 t_3_548 absm_3_548 -1e0
 th_3_549 dth_3_548 1e0
 th_3_549 dth_3_549 -1e0
 th_3_549 absp_3_549 1e0
 th_3_549 absm_3_549 -1e0
 da_3_549 dda_3_548 1e0
 da_3_549 dth_3_549 1.382309853962949e-6
 da_3_549 dda_3_549 -1e0
 t_3_549 COST 1e0
 t_3_549 absp_3_549 -1e0
 t_3_549 absm_3_549 -1e0
 th_3_550 dth_3_549 1e0
 th_3_550 dth_3_550 -1e0
 th_3_550 absp_3_550 1e0
 th_3_550 absm_3_550 -1e0
 da_3_550 dda_3_549 1e0
 da_3_550 dth_3_550 1.382309853962949e-6
 da_3_550 dda_3_550 -1e0
 t_3_550 COST 1e0
 t_3_550 absp_3_550 -1e0
 t_3_550 absm_3_550 -1e0
 th_3_551 dth_3_550 1e0
 th_3_551 dth_3_551 -1e0
 th_3_551 absp_3_551 1e0
 th_3_551 absm_3_551 -1e0
 da_3_551 dda_3_550 1e0
 da_3_551 dth_3_551 1.382309853962949e-6
 da_3_551 dda_3_551 -1e0
 t_3_551 COST 1e0
 t_3_551 absp_3_551 -1e0
 t_3_551 absm_3_551 -1e0
 th_3_552 dth_3_551 1e0
 th_3_552 dth_3_552 -1e0
 th_3_552 absp_3_552 1e0
 th_3_552 absm_3_552 -1e0
 da_3_552 dda_3_551 1e0
 da_3_552 dth_3_552 1.382309853962949e-6
 da_3_552 dda_3_552 -1e0
 t_3_552 COST 1e0
 t_3_552 absp_3_552 -1e0
 t_3_552 absm_3_552 -1e0
 th_3_553 dth_3_552 1e0
 th_3_553 dth_3_553 -1e0
 th_3_553 absp_3_553 1e0
 th_3_553 absm_3_553 -1e0
 da_3_553 dda_3_552 1e0
 da_3_553 dth_3_553 1.382309853962949e-6
 da_3_553 dda_3_553 -1e0
 t_3_553 COST 1e0
 t_3_553 absp_3_553 -1e0
 t_3_553 absm_3_553 -1e0
 th_3_554 dth_3_553 1e0
 th_3_554 dth_3_554 -1e0
 th_3_554 absp_3_554 1e0
 th_3_554 absm_3_554 -1e0
 da_3_554 dda_3_553 1e0
 da_3_554 dth_3_554 1.382309853962949e-6
 da_3_554 dda_3_554 -1e0
 t_3_554 COST 1e0
 t_3_554 absp_3_554 -1e0
 t_3_554 absm_3_554 -1e0
 th_3_555 dth_3_554 1e0
 th_3_555 dth_3_555 -1e0
 th_3_555 absp_3_555 1e0
 th_3_555 absm_3_555 -1e0
 da_3_555 dda_3_554 1e0
 da_3_555 dth_3_555 1.382309853962949e-6
 da_3_555 dda_3_555 -1e0
 t_3_555 COST 1e0
 t_3_555 absp_3_555 -1e0
 t_3_555 absm_3_555 -1e0
 th_3_556 dth_3_555 1e0
 th_3_556 dth_3_556 -1e0
 th_3_556 absp_3_556 1e0
 th_3_556 absm_3_556 -1e0
 da_3_556 dda_3_555 1e0
 da_3_556 dth_3_556 1.382309853962949e-6
 da_3_556 dda_3_556 -1e0
 t_3_556 COST 1e0
 t_3_556 absp_3_556 -1e0
 t_3_556 absm_3_556 -1e0
 th_3_557 dth_3_556 1e0
 th_3_557 dth_3_557 -1e0
 th_3_557 absp_3_557 1e0
 th_3_557 absm_3_557 -1e0
 da_3_557 dda_3_556 1e0
 da_3_557 dth_3_557 1.382309853962949e-6
 da_3_557 dda_3_557 -1e0
 t_3_557 COST 1e0
 t_3_557 absp_3_557 -1e0
 t_3_557 absm_3_557 -1e0
 th_3_558 dth_3_557 1e0
 th_3_558 dth_3_558 -1e0
 th_3_558 absp_3_558 1e0
 th_3_558 absm_3_558 -1e0
 da_3_558 dda_3_557 1e0
 da_3_558 dth_3_558 1.382309853962949e-6
 da_3_558 dda_3_558 -1e0
 t_3_558 COST 1e0
 t_3_558 absp_3_558 -1e0
 t_3_558 absm_3_558 -1e0
 th_3_559 dth_3_558 1e0
 th_3_559 dth_3_559 -1e0
 th_3_559 absp_3_559 1e0
 th_3_559 absm_3_559 -1e0
 da_3_559 dda_3_558 1e0
 da_3_559 dth_3_559 1.382309853962949e-6
 da_3_559 dda_3_559 -1e0
 t_3_559 COST 1e0
 t_3_559 absp_3_559 -1e0
 t_3_559 absm_3_559 -1e0
 th_3_560 dth_3_559 1e0
 th_3_560 dth_3_560 -1e0
 th_3_560 absp_3_560 1e0
 th_3_560 absm_3_560 -1e0
 da_3_560 dda_3_559 1e0
 da_3_560 dth_3_560 1.382309853962949e-6
 da_3_560 dda_3_560 -1e0
 t_3_560 COST 1e0
 t_3_560 absp_3_560 -1e0
 t_3_560 absm_3_560 -1e0
 th_3_561 dth_3_560 1e0
 th_3_561 dth_3_561 -1e0
 th_3_561 absp_3_561 1e0
 th_3_561 absm_3_561 -1e0
 da_3_561 dda_3_560 1e0
 da_3_561 dth_3_561 1.382309853962949e-6
 da_3_561 dda_3_561 -1e0
 t_3_561 COST 1e0
 t_3_561 absp_3_561 -1e0
 t_3_561 absm_3_561 -1e0
 th_3_562 dth_3_561 1e0
 th_3_562 dth_3_562 -1e0
 th_3_562 absp_3_562 1e0
 th_3_562 absm_3_562 -1e0
 da_3_562 dda_3_561 1e0
 da_3_562 dth_3_562 1.382309853962949e-6
 da_3_562 dda_3_562 -1e0
 t_3_562 COST 1e0
 t_3_562 absp_3_562 -1e0
 t_3_562 absm_3_562 -1e0
 th_3_563 dth_3_562 1e0
 th_3_563 dth_3_563 -1e0
 th_3_563 absp_3_563 1e0
 th_3_563 absm_3_563 -1e0
 da_3_563 dda_3_562 1e0
 da_3_563 dth_3_563 1.382309853962949e-6
 da_3_563 dda_3_563 -1e0
 t_3_563 COST 1e0
 t_3_563 absp_3_563 -1e0
 t_3_563 absm_3_563 -1e0
 th_3_564 dth_3_563 1e0
 th_3_564 dth_3_564 -1e0
 th_3_564 absp_3_564 1e0
 th_3_564 absm_3_564 -1e0
 da_3_564 dda_3_563 1e0
 da_3_564 dth_3_564 1.382309853962949e-6
 da_3_564 dda_3_564 -1e0
 t_3_564 COST 1e0
 t_3_564 absp_3_564 -1e0
 t_3_564 absm_3_564 -1e0
 th_3_565 dth_3_564 1e0
 th_3_565 dth_3_565 -1e0
 th_3_565 absp_3_565 1e0
 th_3_565 absm_3_565 -1e0
 da_3_565 dda_3_564 1e0
 da_3_565 dth_3_565 1.382309853962949e-6
 da_3_565 dda_3_565 -1e0
 t_3_565 COST 1e0
 t_3_565 absp_3_565 -1e0
 t_3_565 absm_3_565 -1e0
 th_3_566 dth_3_565 1e0
 th_3_566 dth_3_566 -1e0
 th_3_566 absp_3_566 1e0
 th_3_566 absm_3_566 -1e0
 da_3_566 dda_3_565 1e0
 da_3_566 dth_3_566 1.382309853962949e-6
 da_3_566 dda_3_566 -1e0
 t_3_566 COST 1e0
 t_3_566 absp_3_566 -1e0
 t_3_566 absm_3_566 -1e0
 th_3_567 dth_3_566 1e0
 th_3_567 dth_3_567 -1e0
 th_3_567 absp_3_567 1e0
 th_3_567 absm_3_567 -1e0
 da_3_567 dda_3_566 1e0
 da_3_567 dth_3_567 1.382309853962949e-6
 da_3_567 dda_3_567 -1e0
 t_3_567 COST 1e0
 t_3_567 absp_3_567 -1e0
 t_3_567 absm_3_567 -1e0
 th_3_568 dth_3_567 1e0
 th_3_568 dth_3_568 -1e0
 th_3_568 absp_3_568 1e0
 th_3_568 absm_3_568 -1e0
 da_3_568 dda_3_567 1e0
 da_3_568 dth_3_568 1.382309853962949e-6
 da_3_568 dda_3_568 -1e0
 t_3_568 COST 1e0
 t_3_568 absp_3_568 -1e0
 t_3_568 absm_3_568 -1e0
 th_3_569 dth_3_568 1e0
 th_3_569 dth_3_569 -1e0
 th_3_569 absp_3_569 1e0
 th_3_569 absm_3_569 -1e0
 da_3_569 dda_3_568 1e0
 da_3_569 dth_3_569 1.382309853962949e-6
 da_3_569 dda_3_569 -1e0
 t_3_569 COST 1e0
 t_3_569 absp_3_569 -1e0
 t_3_569 absm_3_569 -1e0
 th_3_570 dth_3_569 1e0
 th_3_570 dth_3_570 -1e0
 th_3_570 absp_3_570 1e0
 th_3_570 absm_3_570 -1e0
 da_3_570 dda_3_569 1e0
 da_3_570 dth_3_570 1.382309853962949e-6
 da_3_570 dda_3_570 -1e0
 t_3_570 COST 1e0
 t_3_570 absp_3_570 -1e0
 t_3_570 absm_3_570 -1e0
 th_3_571 dth_3_570 1e0
 th_3_571 dth_3_571 -1e0
 th_3_571 absp_3_571 1e0
 th_3_571 absm_3_571 -1e0
 da_3_571 dda_3_570 1e0
 da_3_571 dth_3_571 1.382309853962949e-6
 da_3_571 dda_3_571 -1e0
 t_3_571 COST 1e0
 t_3_571 absp_3_571 -1e0
 t_3_571 absm_3_571 -1e0
 th_3_572 dth_3_571 1e0
 th_3_572 dth_3_572 -1e0
 th_3_572 absp_3_572 1e0
 th_3_572 absm_3_572 -1e0
 da_3_572 dda_3_571 1e0
 da_3_572 dth_3_572 1.382309853962949e-6
 da_3_572 dda_3_572 -1e0
 t_3_572 COST 1e0
 t_3_572 absp_3_572 -1e0
 t_3_572 absm_3_572 -1e0
 th_3_573 dth_3_572 1e0
 th_3_573 dth_3_573 -1e0
 th_3_573 absp_3_573 1e0
 th_3_573 absm_3_573 -1e0
 da_3_573 dda_3_572 1e0
 da_3_573 dth_3_573 1.382309853962949e-6
 da_3_573 dda_3_573 -1e0
 t_3_573 COST 1e0
 t_3_573 absp_3_573 -1e0
 t_3_573 absm_3_573 -1e0
 th_3_574 dth_3_573 1e0
 th_3_574 dth_3_574 -1e0
 th_3_574 absp_3_574 1e0
 th_3_574 absm_3_574 -1e0
 da_3_574 dda_3_573 1e0
 da_3_574 dth_3_574 1.382309853962949e-6
 da_3_574 dda_3_574 -1e0
 t_3_574 COST 1e0
 t_3_574 absp_3_574 -1e0
 t_3_574 absm_3_574 -1e0
 th_3_575 dth_3_574 1e0
 th_3_575 dth_3_575 -1e0
 th_3_575 absp_3_575 1e0
 th_3_575 absm_3_575 -1e0
 da_3_575 dda_3_574 1e0
 da_3_575 dth_3_575 1.382309853962949e-6
 da_3_575 dda_3_575 -1e0
 t_3_575 COST 1e0
 t_3_575 absp_3_575 -1e0
 t_3_575 absm_3_575 -1e0
 th_3_576 dth_3_575 1e0
 th_3_576 dth_3_576 -1e0
 th_3_576 absp_3_576 1e0
 th_3_576 absm_3_576 -1e0
 da_3_576 dda_3_575 1e0
 da_3_576 dth_3_576 1.382309853962949e-6
 da_3_576 dda_3_576 -1e0
 t_3_576 COST 1e0
 t_3_576 absp_3_576 -1e0
 t_3_576 absm_3_576 -1e0
 th_3_577 dth_3_576 1e0
 th_3_577 dth_3_577 -1e0
 th_3_577 absp_3_577 1e0
 th_3_577 absm_3_577 -1e0
 da_3_577 dda_3_576 1e0
 da_3_577 dth_3_577 1.382309853962949e-6
 da_3_577 dda_3_577 -1e0
 t_3_577 COST 1e0
 t_3_577 absp_3_577 -1e0
 t_3_577 absm_3_577 -1e0
 th_3_578 dth_3_577 1e0
 th_3_578 dth_3_578 -1e0
 th_3_578 absp_3_578 1e0
 th_3_578 absm_3_578 -1e0
 da_3_578 dda_3_577 1e0
 da_3_578 dth_3_578 1.382309853962949e-6
 da_3_578 dda_3_578 -1e0
 t_3_578 COST 1e0
 t_3_578 absp_3_578 -1e0
 t_3_578 absm_3_578 -1e0
 th_3_579 dth_3_578 1e0
 th_3_579 dth_3_579 -1e0
 th_3_579 absp_3_579 1e0
 th_3_579 absm_3_579 -1e0
 da_3_579 dda_3_578 1e0
 da_3_579 dth_3_579 1.382309853962949e-6
 da_3_579 dda_3_579 -1e0
 t_3_579 COST 1e0
 t_3_579 absp_3_579 -1e0
 t_3_579 absm_3_579 -1e0
 th_3_580 dth_3_579 1e0
 th_3_580 dth_3_580 -1e0
 th_3_580 absp_3_580 1e0
 th_3_580 absm_3_580 -1e0
 da_3_580 dda_3_579 1e0
 da_3_580 dth_3_580 1.382309853962949e-6
 da_3_580 dda_3_580 -1e0
 t_3_580 COST 1e0
 t_3_580 absp_3_580 -1e0
 t_3_580 absm_3_580 -1e0
 th_3_581 dth_3_580 1e0
 th_3_581 dth_3_581 -1e0
 th_3_581 absp_3_581 1e0
 th_3_581 absm_3_581 -1e0
 da_3_581 dda_3_580 1e0
 da_3_581 dth_3_581 1.382309853962949e-6
 da_3_581 dda_3_581 -1e0
 t_3_581 COST 1e0
 t_3_581 absp_3_581 -1e0
 t_3_581 absm_3_581 -1e0
 th_3_582 dth_3_581 1e0
 th_3_582 dth_3_582 -1e0
 th_3_582 absp_3_582 1e0
 th_3_582 absm_3_582 -1e0
 da_3_582 dda_3_581 1e0
 da_3_582 dth_3_582 1.382309853962949e-6
 da_3_582 dda_3_582 -1e0
 t_3_582 COST 1e0
 t_3_582 absp_3_582 -1e0
 t_3_582 absm_3_582 -1e0
 th_3_583 dth_3_582 1e0
 th_3_583 dth_3_583 -1e0
 th_3_583 absp_3_583 1e0
 th_3_583 absm_3_583 -1e0
 da_3_583 dda_3_582 1e0
 da_3_583 dth_3_583 1.382309853962949e-6
 da_3_583 dda_3_583 -1e0
 t_3_583 COST 1e0
 t_3_583 absp_3_583 -1e0
 t_3_583 absm_3_583 -1e0
 th_3_584 dth_3_583 1e0
 th_3_584 dth_3_584 -1e0
 th_3_584 absp_3_584 1e0
 th_3_584 absm_3_584 -1e0
 da_3_584 dda_3_583 1e0
 da_3_584 dth_3_584 1.382309853962949e-6
 da_3_584 dda_3_584 -1e0
 t_3_584 COST 1e0
 t_3_584 absp_3_584 -1e0
 t_3_584 absm_3_584 -1e0
 th_3_585 dth_3_584 1e0
 th_3_585 dth_3_585 -1e0
 th_3_585 absp_3_585 1e0
 th_3_585 absm_3_585 -1e0
 da_3_585 dda_3_584 1e0
 da_3_585 dth_3_585 1.382309853962949e-6
 da_3_585 dda_3_585 -1e0
 t_3_585 COST 1e0
 t_3_585 absp_3_585 -1e0
 t_3_585 absm_3_585 -1e0
 th_3_586 dth_3_585 1e0
 th_3_586 dth_3_586 -1e0
 th_3_586 absp_3_586 1e0
 th_3_586 absm_3_586 -1e0
 da_3_586 dda_3_585 1e0
 da_3_586 dth_3_586 1.382309853962949e-6
 da_3_586 dda_3_586 -1e0
 t_3_586 COST 1e0
 t_3_586 absp_3_586 -1e0
 t_3_586 absm_3_586 -1e0
 th_3_587 dth_3_586 1e0
 th_3_587 dth_3_587 -1e0
 th_3_587 absp_3_587 1e0
 th_3_587 absm_3_587 -1e0
 da_3_587 dda_3_586 1e0
 da_3_587 dth_3_587 1.382309853962949e-6
 da_3_587 dda_3_587 -1e0
 t_3_587 COST 1e0
 t_3_587 absp_3_587 -1e0
 t_3_587 absm_3_587 -1e0
 th_3_588 dth_3_587 1e0
 th_3_588 dth_3_588 -1e0
 th_3_588 absp_3_588 1e0
 th_3_588 absm_3_588 -1e0
 da_3_588 dda_3_587 1e0
 da_3_588 dth_3_588 1.382309853962949e-6
 da_3_588 dda_3_588 -1e0
 t_3_588 COST 1e0
 t_3_588 absp_3_588 -1e0
 t_3_588 absm_3_588 -1e0
 th_3_589 dth_3_588 1e0
 th_3_589 dth_3_589 -1e0
 th_3_589 absp_3_589 1e0
 th_3_589 absm_3_589 -1e0
 da_3_589 dda_3_588 1e0
 da_3_589 dth_3_589 1.382309853962949e-6
 da_3_589 dda_3_589 -1e0
 t_3_589 COST 1e0
 t_3_589 absp_3_589 -1e0
 t_3_589 absm_3_589 -1e0
 th_3_590 dth_3_589 1e0
 th_3_590 dth_3_590 -1e0
 th_3_590 absp_3_590 1e0
 th_3_590 absm_3_590 -1e0
 da_3_590 dda_3_589 1e0
 da_3_590 dth_3_590 1.382309853962949e-6
 da_3_590 dda_3_590 -1e0
 t_3_590 COST 1e0
 t_3_590 absp_3_590 -1e0
 t_3_590 absm_3_590 -1e0
 th_3_591 dth_3_590 1e0
 th_3_591 dth_3_591 -1e0
 th_3_591 absp_3_591 1e0
 th_3_591 absm_3_591 -1e0
 da_3_591 dda_3_590 1e0
 da_3_591 dth_3_591 1.382309853962949e-6
 da_3_591 dda_3_591 -1e0
 t_3_591 COST 1e0
 t_3_591 absp_3_591 -1e0
 t_3_591 absm_3_591 -1e0
 th_3_592 dth_3_591 1e0
 th_3_592 dth_3_592 -1e0
 th_3_592 absp_3_592 1e0
 th_3_592 absm_3_592 -1e0
 da_3_592 dda_3_591 1e0
 da_3_592 dth_3_592 1.382309853962949e-6
 da_3_592 dda_3_592 -1e0
 t_3_592 COST 1e0
 t_3_592 absp_3_592 -1e0
 t_3_592 absm_3_592 -1e0
 th_3_593 dth_3_592 1e0
 th_3_593 dth_3_593 -1e0
 th_3_593 absp_3_593 1e0
 th_3_593 absm_3_593 -1e0
 da_3_593 dda_3_592 1e0
 da_3_593 dth_3_593 1.382309853962949e-6
 da_3_593 dda_3_593 -1e0
 t_3_593 COST 1e0
 t_3_593 absp_3_593 -1e0
 t_3_593 absm_3_593 -1e0
 th_3_594 dth_3_593 1e0
 th_3_594 dth_3_594 -1e0
 th_3_594 absp_3_594 1e0
 th_3_594 absm_3_594 -1e0
 da_3_594 dda_3_593 1e0
 da_3_594 dth_3_594 1.382309853962949e-6
 da_3_594 dda_3_594 -1e0
 t_3_594 COST 1e0
 t_3_594 absp_3_594 -1e0
 t_3_594 absm_3_594 -1e0
 th_3_595 dth_3_594 1e0
 th_3_595 dth_3_595 -1e0
 th_3_595 absp_3_595 1e0
 th_3_595 absm_3_595 -1e0
 da_3_595 dda_3_594 1e0
 da_3_595 dth_3_595 1.382309853962949e-6
 da_3_595 dda_3_595 -1e0
 t_3_595 COST 1e0
 t_3_595 absp_3_595 -1e0
 t_3_595 absm_3_595 -1e0
 th_3_596 dth_3_595 1e0
 th_3_596 dth_3_596 -1e0
 th_3_596 absp_3_596 1e0
 th_3_596 absm_3_596 -1e0
 da_3_596 dda_3_595 1e0
 da_3_596 dth_3_596 1.382309853962949e-6
 da_3_596 dda_3_596 -1e0
 t_3_596 COST 1e0
 t_3_596 absp_3_596 -1e0
 t_3_596 absm_3_596 -1e0
 th_3_597 dth_3_596 1e0
 th_3_597 dth_3_597 -1e0
 th_3_597 absp_3_597 1e0
 th_3_597 absm_3_597 -1e0
 da_3_597 dda_3_596 1e0
 da_3_597 dth_3_597 1.382309853962949e-6
 da_3_597 dda_3_597 -1e0
 t_3_597 COST 1e0
 t_3_597 absp_3_597 -1e0
 t_3_597 absm_3_597 -1e0
 th_3_598 dth_3_597 1e0
 th_3_598 dth_3_598 -1e0
 th_3_598 absp_3_598 1e0
 th_3_598 absm_3_598 -1e0
 da_3_598 dda_3_597 1e0
 da_3_598 dth_3_598 1.382309853962949e-6
 da_3_598 dda_3_598 -1e0
 t_3_598 COST 1e0
 t_3_598 absp_3_598 -1e0
 t_3_598 absm_3_598 -1e0
 th_3_599 dth_3_598 1e0
 th_3_599 dth_3_599 -1e0
 th_3_599 absp_3_599 1e0
 th_3_599 absm_3_599 -1e0
 da_3_599 dda_3_598 1e0
 da_3_599 dth_3_599 1.382309853962949e-6
 da_3_599 dda_3_599 -1e0
 t_3_599 COST 1e0
 t_3_599 absp_3_599 -1e0
 t_3_599 absm_3_599 -1e0
 th_3_600 dth_3_599 1e0
 th_3_600 dth_3_600 -1e0
 th_3_600 absp_3_600 1e0
 th_3_600 absm_3_600 -1e0
 da_3_600 dda_3_599 1e0
 da_3_600 dth_3_600 1.382309853962949e-6
 da_3_600 dda_3_600 -1e0
 t_3_600 COST 1e0
 t_3_600 absp_3_600 -1e0
 t_3_600 absm_3_600 -1e0
 th_3_601 dth_3_600 1e0
 th_3_601 dth_3_601 -1e0
 th_3_601 absp_3_601 1e0
 th_3_601 absm_3_601 -1e0
 da_3_601 dda_3_600 1e0
 da_3_601 dth_3_601 1.382309853962949e-6
 da_3_601 dda_3_601 -1e0
 t_3_601 COST 1e0
 t_3_601 absp_3_601 -1e0
 t_3_601 absm_3_601 -1e0
 th_3_602 dth_3_601 1e0
 th_3_602 dth_3_602 -1e0
 th_3_602 absp_3_602 1e0
 th_3_602 absm_3_602 -1e0
 da_3_602 dda_3_601 1e0
 da_3_602 dth_3_602 1.382309853962949e-6
 da_3_602 dda_3_602 -1e0
 t_3_602 COST 1e0
 t_3_602 absp_3_602 -1e0
 t_3_602 absm_3_602 -1e0
 th_3_603 dth_3_602 1e0
 th_3_603 dth_3_603 -1e0
 th_3_603 absp_3_603 1e0
 th_3_603 absm_3_603 -1e0
 da_3_603 dda_3_602 1e0
 da_3_603 dth_3_603 1.382309853962949e-6
 da_3_603 dda_3_603 -1e0
 t_3_603 COST 1e0
 t_3_603 absp_3_603 -1e0
 t_3_603 absm_3_603 -1e0
 th_3_604 dth_3_603 1e0
 th_3_604 dth_3_604 -1e0
 th_3_604 absp_3_604 1e0
 th_3_604 absm_3_604 -1e0
 da_3_604 dda_3_603 1e0
 da_3_604 dth_3_604 1.382309853962949e-6
 da_3_604 dda_3_604 -1e0
 t_3_604 COST 1e0
 t_3_604 absp_3_604 -1e0
 t_3_604 absm_3_604 -1e0
 th_3_605 dth_3_604 1e0
 th_3_605 dth_3_605 -1e0
 th_3_605 absp_3_605 1e0
 th_3_605 absm_3_605 -1e0
 da_3_605 dda_3_604 1e0
 da_3_605 dth_3_605 1.382309853962949e-6
 da_3_605 dda_3_605 -1e0
 t_3_605 COST 1e0
 t_3_605 absp_3_605 -1e0
 t_3_605 absm_3_605 -1e0
 th_3_606 dth_3_605 1e0
 th_3_606 dth_3_606 -1e0
 th_3_606 absp_3_606 1e0
 th_3_606 absm_3_606 -1e0
 da_3_606 dda_3_605 1e0
 da_3_606 dth_3_606 1.382309853962949e-6
 da_3_606 dda_3_606 -1e0
 t_3_606 COST 1e0
 t_3_606 absp_3_606 -1e0
 t_3_606 absm_3_606 -1e0
 th_3_607 dth_3_606 1e0
 th_3_607 dth_3_607 -1e0
 th_3_607 absp_3_607 1e0
 th_3_607 absm_3_607 -1e0
 da_3_607 dda_3_606 1e0
 da_3_607 dth_3_607 1.382309853962949e-6
 da_3_607 dda_3_607 -1e0
 t_3_607 COST 1e0
 t_3_607 absp_3_607 -1e0
 t_3_607 absm_3_607 -1e0
 th_3_608 dth_3_607 1e0
 th_3_608 dth_3_608 -1e0
 th_3_608 absp_3_608 1e0
 th_3_608 absm_3_608 -1e0
 da_3_608 dda_3_607 1e0
 da_3_608 dth_3_608 1.382309853962949e-6
 da_3_608 dda_3_608 -1e0
 t_3_608 COST 1e0
 t_3_608 absp_3_608 -1e0
 t_3_608 absm_3_608 -1e0
 th_3_609 dth_3_608 1e0
 th_3_609 dth_3_609 -1e0
 th_3_609 absp_3_609 1e0
 th_3_609 absm_3_609 -1e0
 da_3_609 dda_3_608 1e0
 da_3_609 dth_3_609 1.382309853962949e-6
 da_3_609 dda_3_609 -1e0
 t_3_609 COST 1e0
 t_3_609 absp_3_609 -1e0
 t_3_609 absm_3_609 -1e0
 th_3_610 dth_3_609 1e0
 th_3_610 dth_3_610 -1e0
 th_3_610 absp_3_610 1e0
 th_3_610 absm_3_610 -1e0
 da_3_610 dda_3_609 1e0
 da_3_610 dth_3_610 1.382309853962949e-6
 da_3_610 dda_3_610 -1e0
 t_3_610 COST 1e0
 t_3_610 absp_3_610 -1e0
 t_3_610 absm_3_610 -1e0
 th_3_611 dth_3_610 1e0
 th_3_611 dth_3_611 -1e0
 th_3_611 absp_3_611 1e0
 th_3_611 absm_3_611 -1e0
 da_3_611 dda_3_610 1e0
 da_3_611 dth_3_611 1.382309853962949e-6
 da_3_611 dda_3_611 -1e0
 t_3_611 COST 1e0
 t_3_611 absp_3_611 -1e0
 t_3_611 absm_3_611 -1e0
 th_3_612 dth_3_611 1e0
 th_3_612 dth_3_612 -1e0
 th_3_612 absp_3_612 1e0
 th_3_612 absm_3_612 -1e0
 da_3_612 dda_3_611 1e0
 da_3_612 dth_3_612 1.382309853962949e-6
 da_3_612 dda_3_612 -1e0
 t_3_612 COST 1e0
 t_3_612 absp_3_612 -1e0
 t_3_612 absm_3_612 -1e0
 th_3_613 dth_3_612 1e0
 th_3_613 dth_3_613 -1e0
 th_3_613 absp_3_613 1e0
 th_3_613 absm_3_613 -1e0
 da_3_613 dda_3_612 1e0
 da_3_613 dth_3_613 1.382309853962949e-6
 da_3_613 dda_3_613 -1e0
 t_3_613 COST 1e0
 t_3_613 absp_3_613 -1e0
 t_3_613 absm_3_613 -1e0
 th_3_614 dth_3_613 1e0
 th_3_614 dth_3_614 -1e0
 th_3_614 absp_3_614 1e0
 th_3_614 absm_3_614 -1e0
 da_3_614 dda_3_613 1e0
 da_3_614 dth_3_614 1.382309853962949e-6
 da_3_614 dda_3_614 -1e0
 t_3_614 COST 1e0
 t_3_614 absp_3_614 -1e0
 t_3_614 absm_3_614 -1e0
 th_3_615 dth_3_614 1e0
 th_3_615 dth_3_615 -1e0
 th_3_615 absp_3_615 1e0
 th_3_615 absm_3_615 -1e0
 da_3_615 dda_3_614 1e0
 da_3_615 dth_3_615 1.382309853962949e-6
 da_3_615 dda_3_615 -1e0
 t_3_615 COST 1e0
 t_3_615 absp_3_615 -1e0
 t_3_615 absm_3_615 -1e0
 th_3_616 dth_3_615 1e0
 th_3_616 dth_3_616 -1e0
 th_3_616 absp_3_616 1e0
 th_3_616 absm_3_616 -1e0
 da_3_616 dda_3_615 1e0
 da_3_616 dth_3_616 1.382309853962949e-6
 da_3_616 dda_3_616 -1e0
 t_3_616 COST 1e0
 t_3_616 absp_3_616 -1e0
 t_3_616 absm_3_616 -1e0
 th_3_617 dth_3_616 1e0
 th_3_617 dth_3_617 -1e0
 th_3_617 absp_3_617 1e0
 th_3_617 absm_3_617 -1e0
 da_3_617 dda_3_616 1e0
 da_3_617 dth_3_617 1.382309853962949e-6
 da_3_617 dda_3_617 -1e0
 t_3_617 COST 1e0
 t_3_617 absp_3_617 -1e0
 t_3_617 absm_3_617 -1e0
 th_3_618 dth_3_617 1e0
 th_3_618 dth_3_618 -1e0
 th_3_618 absp_3_618 1e0
 th_3_618 absm_3_618 -1e0
 da_3_618 dda_3_617 1e0
 da_3_618 dth_3_618 1.382309853962949e-6
 da_3_618 dda_3_618 -1e0
 t_3_618 COST 1e0
 t_3_618 absp_3_618 -1e0
 t_3_618 absm_3_618 -1e0
 th_3_619 dth_3_618 1e0
 th_3_619 dth_3_619 -1e0
 th_3_619 absp_3_619 1e0
 th_3_619 absm_3_619 -1e0
 da_3_619 dda_3_618 1e0
 da_3_619 dth_3_619 1.382309853962949e-6
 da_3_619 dda_3_619 -1e0
 t_3_619 COST 1e0
 t_3_619 absp_3_619 -1e0
 t_3_619 absm_3_619 -1e0
 th_3_620 dth_3_619 1e0
 th_3_620 dth_3_620 -1e0
 th_3_620 absp_3_620 1e0
 th_3_620 absm_3_620 -1e0
 da_3_620 dda_3_619 1e0
 da_3_620 dth_3_620 1.382309853962949e-6
 da_3_620 dda_3_620 -1e0
 t_3_620 COST 1e0
 t_3_620 absp_3_620 -1e0
 t_3_620 absm_3_620 -1e0
 th_3_621 dth_3_620 1e0
 th_3_621 dth_3_621 -1e0
 th_3_621 absp_3_621 1e0
 th_3_621 absm_3_621 -1e0
 da_3_621 dda_3_620 1e0
 da_3_621 dth_3_621 1.382309853962949e-6
 da_3_621 dda_3_621 -1e0
 t_3_621 COST 1e0
 t_3_621 absp_3_621 -1e0
 t_3_621 absm_3_621 -1e0
 th_3_622 dth_3_621 1e0
 th_3_622 dth_3_622 -1e0
 th_3_622 absp_3_622 1e0
 th_3_622 absm_3_622 -1e0
 da_3_622 dda_3_621 1e0
 da_3_622 dth_3_622 1.382309853962949e-6
 da_3_622 dda_3_622 -1e0
 t_3_622 COST 1e0
 t_3_622 absp_3_622 -1e0
 t_3_622 absm_3_622 -1e0
 th_3_623 dth_3_622 1e0
 th_3_623 dth_3_623 -1e0
 th_3_623 absp_3_623 1e0
 th_3_623 absm_3_623 -1e0
 da_3_623 dda_3_622 1e0
 da_3_623 dth_3_623 1.382309853962949e-6
 da_3_623 dda_3_623 -1e0
 t_3_623 COST 1e0
 t_3_623 absp_3_623 -1e0
 t_3_623 absm_3_623 -1e0
 th_3_624 dth_3_623 1e0
 th_3_624 dth_3_624 -1e0
 th_3_624 absp_3_624 1e0
 th_3_624 absm_3_624 -1e0
 da_3_624 dda_3_623 1e0
 da_3_624 dth_3_624 1.382309853962949e-6
 da_3_624 dda_3_624 -1e0
 t_3_624 COST 1e0
 t_3_624 absp_3_624 -1e0
 t_3_624 absm_3_624 -1e0
 th_3_625 dth_3_624 1e0
 th_3_625 dth_3_625 -1e0
 th_3_625 absp_3_625 1e0
 th_3_625 absm_3_625 -1e0
 da_3_625 dda_3_624 1e0
 da_3_625 dth_3_625 1.382309853962949e-6
 da_3_625 dda_3_625 -1e0
 t_3_625 COST 1e0
 t_3_625 absp_3_625 -1e0
 t_3_625 absm_3_625 -1e0
 th_3_626 dth_3_625 1e0
 th_3_626 dth_3_626 -1e0
 th_3_626 absp_3_626 1e0
 th_3_626 absm_3_626 -1e0
 da_3_626 dda_3_625 1e0
 da_3_626 dth_3_626 1.382309853962949e-6
 da_3_626 dda_3_626 -1e0
 t_3_626 COST 1e0
 t_3_626 absp_3_626 -1e0
 t_3_626 absm_3_626 -1e0
 th_3_627 dth_3_626 1e0
 th_3_627 dth_3_627 -1e0
 th_3_627 absp_3_627 1e0
 th_3_627 absm_3_627 -1e0
 da_3_627 dda_3_626 1e0
 da_3_627 dth_3_627 1.382309853962949e-6
 da_3_627 dda_3_627 -1e0
 t_3_627 COST 1e0
 t_3_627 absp_3_627 -1e0
 t_3_627 absm_3_627 -1e0
 th_3_628 dth_3_627 1e0
 th_3_628 dth_3_628 -1e0
 th_3_628 absp_3_628 1e0
 th_3_628 absm_3_628 -1e0
 da_3_628 dda_3_627 1e0
 da_3_628 dth_3_628 1.382309853962949e-6
 da_3_628 dda_3_628 -1e0
 t_3_628 COST 1e0
 t_3_628 absp_3_628 -1e0
 t_3_628 absm_3_628 -1e0
 th_3_629 dth_3_628 1e0
 th_3_629 dth_3_629 -1e0
 th_3_629 absp_3_629 1e0
 th_3_629 absm_3_629 -1e0
 da_3_629 dda_3_628 1e0
 da_3_629 dth_3_629 1.382309853962949e-6
 da_3_629 dda_3_629 -1e0
 t_3_629 COST 1e0
 t_3_629 absp_3_629 -1e0
 t_3_629 absm_3_629 -1e0
 th_3_630 dth_3_629 1e0
 th_3_630 dth_3_630 -1e0
 th_3_630 absp_3_630 1e0
 th_3_630 absm_3_630 -1e0
 da_3_630 dda_3_629 1e0
 da_3_630 dth_3_630 1.382309853962949e-6
 da_3_630 dda_3_630 -1e0
 t_3_630 COST 1e0
 t_3_630 absp_3_630 -1e0
 t_3_630 absm_3_630 -1e0
 th_3_631 dth_3_630 1e0
 th_3_631 dth_3_631 -1e0
 th_3_631 absp_3_631 1e0
 th_3_631 absm_3_631 -1e0
 da_3_631 dda_3_630 1e0
 da_3_631 dth_3_631 1.382309853962949e-6
 da_3_631 dda_3_631 -1e0
 t_3_631 COST 1e0
 t_3_631 absp_3_631 -1e0
 t_3_631 absm_3_631 -1e0
 th_3_632 dth_3_631 1e0
 th_3_632 dth_3_632 -1e0
 th_3_632 absp_3_632 1e0
 th_3_632 absm_3_632 -1e0
 da_3_632 dda_3_631 1e0
 da_3_632 dth_3_632 1.382309853962949e-6
 da_3_632 dda_3_632 -1e0
 t_3_632 COST 1e0
 t_3_632 absp_3_632 -1e0
 t_3_632 absm_3_632 -1e0
 th_3_633 dth_3_632 1e0
 th_3_633 dth_3_633 -1e0
 th_3_633 absp_3_633 1e0
 th_3_633 absm_3_633 -1e0
 da_3_633 dda_3_632 1e0
 da_3_633 dth_3_633 1.382309853962949e-6
 da_3_633 dda_3_633 -1e0
 t_3_633 COST 1e0
 t_3_633 absp_3_633 -1e0
 t_3_633 absm_3_633 -1e0
 th_3_634 dth_3_633 1e0
 th_3_634 dth_3_634 -1e0
 th_3_634 absp_3_634 1e0
 th_3_634 absm_3_634 -1e0
 da_3_634 dda_3_633 1e0
 da_3_634 dth_3_634 1.382309853962949e-6
 da_3_634 dda_3_634 -1e0
 t_3_634 COST 1e0
 t_3_634 absp_3_634 -1e0
 t_3_634 absm_3_634 -1e0
 th_3_635 dth_3_634 1e0
 th_3_635 dth_3_635 -1e0
 th_3_635 absp_3_635 1e0
 th_3_635 absm_3_635 -1e0
 da_3_635 dda_3_634 1e0
 da_3_635 dth_3_635 1.382309853962949e-6
 da_3_635 dda_3_635 -1e0
 t_3_635 COST 1e0
 t_3_635 absp_3_635 -1e0
 t_3_635 absm_3_635 -1e0
 th_3_636 dth_3_635 1e0
 th_3_636 dth_3_636 -1e0
 th_3_636 absp_3_636 1e0
 th_3_636 absm_3_636 -1e0
 da_3_636 dda_3_635 1e0
 da_3_636 dth_3_636 1.382309853962949e-6
 da_3_636 dda_3_636 -1e0
 t_3_636 COST 1e0
 t_3_636 absp_3_636 -1e0
 t_3_636 absm_3_636 -1e0
 th_3_637 dth_3_636 1e0
 th_3_637 dth_3_637 -1e0
 th_3_637 absp_3_637 1e0
 th_3_637 absm_3_637 -1e0
 da_3_637 dda_3_636 1e0
 da_3_637 dth_3_637 1.382309853962949e-6
 da_3_637 dda_3_637 -1e0
 t_3_637 COST 1e0
 t_3_637 absp_3_637 -1e0
 t_3_637 absm_3_637 -1e0
 th_3_638 dth_3_637 1e0
 th_3_638 dth_3_638 -1e0
 th_3_638 absp_3_638 1e0
 th_3_638 absm_3_638 -1e0
 da_3_638 dda_3_637 1e0
 da_3_638 dth_3_638 1.382309853962949e-6
 da_3_638 dda_3_638 -1e0
 t_3_638 COST 1e0
 t_3_638 absp_3_638 -1e0
 t_3_638 absm_3_638 -1e0
 th_3_639 dth_3_638 1e0
 th_3_639 dth_3_639 -1e0
 th_3_639 absp_3_639 1e0
 th_3_639 absm_3_639 -1e0
 da_3_639 dda_3_638 1e0
 da_3_639 dth_3_639 1.382309853962949e-6
 da_3_639 dda_3_639 -1e0
 t_3_639 COST 1e0
 t_3_639 absp_3_639 -1e0
 t_3_639 absm_3_639 -1e0
 th_3_640 dth_3_639 1e0
 th_3_640 dth_3_640 -1e0
 th_3_640 absp_3_640 1e0
 th_3_640 absm_3_640 -1e0
 da_3_640 dda_3_639 1e0
 da_3_640 dth_3_640 1.382309853962949e-6
 da_3_640 dda_3_640 -1e0
 t_3_640 COST 1e0
 t_3_640 absp_3_640 -1e0
 t_3_640 absm_3_640 -1e0
 th_3_641 dth_3_640 1e0
 th_3_641 dth_3_641 -1e0
 th_3_641 absp_3_641 1e0
 th_3_641 absm_3_641 -1e0
 da_3_641 dda_3_640 1e0
 da_3_641 dth_3_641 1.382309853962949e-6
 da_3_641 dda_3_641 -1e0
 t_3_641 COST 1e0
 t_3_641 absp_3_641 -1e0
 t_3_641 absm_3_641 -1e0
 th_3_642 dth_3_641 1e0
 th_3_642 dth_3_642 -1e0
 th_3_642 absp_3_642 1e0
 th_3_642 absm_3_642 -1e0
 da_3_642 dda_3_641 1e0
 da_3_642 dth_3_642 1.382309853962949e-6
 da_3_642 dda_3_642 -1e0
 t_3_642 COST 1e0
 t_3_642 absp_3_642 -1e0
 t_3_642 absm_3_642 -1e0
 th_3_643 dth_3_642 1e0
 th_3_643 dth_3_643 -1e0
 th_3_643 absp_3_643 1e0
 th_3_643 absm_3_643 -1e0
 da_3_643 dda_3_642 1e0
 da_3_643 dth_3_643 1.382309853962949e-6
 da_3_643 dda_3_643 -1e0
 t_3_643 COST 1e0
 t_3_643 absp_3_643 -1e0
 t_3_643 absm_3_643 -1e0
 th_3_644 dth_3_643 1e0
 th_3_644 dth_3_644 -1e0
 th_3_644 absp_3_644 1e0
 th_3_644 absm_3_644 -1e0
 da_3_644 dda_3_643 1e0
 da_3_644 dth_3_644 1.382309853962949e-6
 da_3_644 dda_3_644 -1e0
 t_3_644 COST 1e0
 t_3_644 absp_3_644 -1e0
 t_3_644 absm_3_644 -1e0
 th_3_645 dth_3_644 1e0
 th_3_645 dth_3_645 -1e0
 th_3_645 absp_3_645 1e0
 th_3_645 absm_3_645 -1e0
 da_3_645 dda_3_644 1e0
 da_3_645 dth_3_645 1.382309853962949e-6
 da_3_645 dda_3_645 -1e0
 t_3_645 COST 1e0
 t_3_645 absp_3_645 -1e0
 t_3_645 absm_3_645 -1e0
 th_3_646 dth_3_645 1e0
 th_3_646 dth_3_646 -1e0
 th_3_646 absp_3_646 1e0
 th_3_646 absm_3_646 -1e0
 da_3_646 dda_3_645 1e0
 da_3_646 dth_3_646 1.382309853962949e-6
 da_3_646 dda_3_646 -1e0
 t_3_646 COST 1e0
 t_3_646 absp_3_646 -1e0
 t_3_646 absm_3_646 -1e0
 th_3_647 dth_3_646 1e0
 th_3_647 dth_3_647 -1e0
 th_3_647 absp_3_647 1e0
 th_3_647 absm_3_647 -1e0
 da_3_647 dda_3_646 1e0
 da_3_647 dth_3_647 1.382309853962949e-6
 da_3_647 dda_3_647 -1e0
 t_3_647 COST 1e0
 t_3_647 absp_3_647 -1e0
 t_3_647 absm_3_647 -1e0
 th_3_648 dth_3_647 1e0
 th_3_648 dth_3_648 -1e0
 th_3_648 absp_3_648 1e0
 th_3_648 absm_3_648 -1e0
 da_3_648 dda_3_647 1e0
 da_3_648 dth_3_648 1.382309853962949e-6
 da_3_648 dda_3_648 -1e0
 t_3_648 COST 1e0
 t_3_648 absp_3_648 -1e0
 t_3_648 absm_3_648 -1e0
 th_3_649 dth_3_648 1e0
 th_3_649 dth_3_649 -1e0
 th_3_649 absp_3_649 1e0
 th_3_649 absm_3_649 -1e0
 da_3_649 dda_3_648 1e0
 da_3_649 dth_3_649 1.382309853962949e-6
 da_3_649 dda_3_649 -1e0
 t_3_649 COST 1e0
 t_3_649 absp_3_649 -1e0
 t_3_649 absm_3_649 -1e0
 th_3_650 dth_3_649 1e0
 th_3_650 dth_3_650 -1e0
 th_3_650 absp_3_650 1e0
 th_3_650 absm_3_650 -1e0
 da_3_650 dda_3_649 1e0
 da_3_650 dth_3_650 1.382309853962949e-6
 da_3_650 dda_3_650 -1e0
 t_3_650 COST 1e0
 t_3_650 absp_3_650 -1e0
 t_3_650 absm_3_650 -1e0
 th_3_651 dth_3_650 1e0
 th_3_651 dth_3_651 -1e0
 th_3_651 absp_3_651 1e0
 th_3_651 absm_3_651 -1e0
 da_3_651 dda_3_650 1e0
 da_3_651 dth_3_651 1.382309853962949e-6
 da_3_651 dda_3_651 -1e0
 t_3_651 COST 1e0
 t_3_651 absp_3_651 -1e0
 t_3_651 absm_3_651 -1e0
 th_3_652 dth_3_651 1e0
 th_3_652 dth_3_652 -1e0
 th_3_652 absp_3_652 1e0
 th_3_652 absm_3_652 -1e0
 da_3_652 dda_3_651 1e0
 da_3_652 dth_3_652 1.382309853962949e-6
 da_3_652 dda_3_652 -1e0
 t_3_652 COST 1e0
 t_3_652 absp_3_652 -1e0
 t_3_652 absm_3_652 -1e0
 th_3_653 dth_3_652 1e0
 th_3_653 dth_3_653 -1e0
 th_3_653 absp_3_653 1e0
 th_3_653 absm_3_653 -1e0
 da_3_653 dda_3_652 1e0
 da_3_653 dth_3_653 1.382309853962949e-6
 da_3_653 dda_3_653 -1e0
 t_3_653 COST 1e0
 t_3_653 absp_3_653 -1e0
 t_3_653 absm_3_653 -1e0
 th_3_654 dth_3_653 1e0
 th_3_654 dth_3_654 -1e0
 th_3_654 absp_3_654 1e0
 th_3_654 absm_3_654 -1e0
 da_3_654 dda_3_653 1e0
 da_3_654 dth_3_654 1.382309853962949e-6
 da_3_654 dda_3_654 -1e0
 t_3_654 COST 1e0
 t_3_654 absp_3_654 -1e0
 t_3_654 absm_3_654 -1e0
 th_3_655 dth_3_654 1e0
 th_3_655 dth_3_655 -1e0
 th_3_655 absp_3_655 1e0
 th_3_655 absm_3_655 -1e0
 da_3_655 dda_3_654 1e0
 da_3_655 dth_3_655 1.382309853962949e-6
 da_3_655 dda_3_655 -1e0
 t_3_655 COST 1e0
 t_3_655 absp_3_655 -1e0
 t_3_655 absm_3_655 -1e0
 th_3_656 dth_3_655 1e0
 th_3_656 dth_3_656 -1e0
 th_3_656 absp_3_656 1e0
 th_3_656 absm_3_656 -1e0
 da_3_656 dda_3_655 1e0
 da_3_656 dth_3_656 1.382309853962949e-6
 da_3_656 dda_3_656 -1e0
 t_3_656 COST 1e0
 t_3_656 absp_3_656 -1e0
 t_3_656 absm_3_656 -1e0
 th_3_657 dth_3_656 1e0
 th_3_657 dth_3_657 -1e0
 th_3_657 absp_3_657 1e0
 th_3_657 absm_3_657 -1e0
 da_3_657 dda_3_656 1e0
 da_3_657 dth_3_657 1.382309853962949e-6
 da_3_657 dda_3_657 -1e0
 t_3_657 COST 1e0
 t_3_657 absp_3_657 -1e0
 t_3_657 absm_3_657 -1e0
 th_3_658 dth_3_657 1e0
 th_3_658 dth_3_658 -1e0
 th_3_658 absp_3_658 1e0
 th_3_658 absm_3_658 -1e0
 da_3_658 dda_3_657 1e0
 da_3_658 dth_3_658 1.382309853962949e-6
 da_3_658 dda_3_658 -1e0
 t_3_658 COST 1e0
 t_3_658 absp_3_658 -1e0
 t_3_658 absm_3_658 -1e0
 th_3_659 dth_3_658 1e0
 th_3_659 dth_3_659 -1e0
 th_3_659 absp_3_659 1e0
 th_3_659 absm_3_659 -1e0
 da_3_659 dda_3_658 1e0
 da_3_659 dth_3_659 1.382309853962949e-6
 da_3_659 dda_3_659 -1e0
 t_3_659 COST 1e0
 t_3_659 absp_3_659 -1e0
 t_3_659 absm_3_659 -1e0
 th_3_660 dth_3_659 1e0
 th_3_660 dth_3_660 -1e0
 th_3_660 absp_3_660 1e0
 th_3_660 absm_3_660 -1e0
 da_3_660 dda_3_659 1e0
 da_3_660 dth_3_660 1.382309853962949e-6
 da_3_660 dda_3_660 -1e0
 t_3_660 COST 1e0
 t_3_660 absp_3_660 -1e0
 t_3_660 absm_3_660 -1e0
 th_3_661 dth_3_660 1e0
 th_3_661 dth_3_661 -1e0
 th_3_661 absp_3_661 1e0
 th_3_661 absm_3_661 -1e0
 da_3_661 dda_3_660 1e0
 da_3_661 dth_3_661 1.382309853962949e-6
 da_3_661 dda_3_661 -1e0
 t_3_661 COST 1e0
 t_3_661 absp_3_661 -1e0
 t_3_661 absm_3_661 -1e0
 th_3_662 dth_3_661 1e0
 th_3_662 dth_3_662 -1e0
 th_3_662 absp_3_662 1e0
 th_3_662 absm_3_662 -1e0
 da_3_662 dda_3_661 1e0
 da_3_662 dth_3_662 1.382309853962949e-6
 da_3_662 dda_3_662 -1e0
 t_3_662 COST 1e0
 t_3_662 absp_3_662 -1e0
 t_3_662 absm_3_662 -1e0
 th_3_663 dth_3_662 1e0
 th_3_663 dth_3_663 -1e0
 th_3_663 absp_3_663 1e0
 th_3_663 absm_3_663 -1e0
 da_3_663 dda_3_662 1e0
 da_3_663 dth_3_663 1.382309853962949e-6
 da_3_663 dda_3_663 -1e0
 t_3_663 COST 1e0
 t_3_663 absp_3_663 -1e0
 t_3_663 absm_3_663 -1e0
 th_3_664 dth_3_663 1e0
 th_3_664 dth_3_664 -1e0
 th_3_664 absp_3_664 1e0
 th_3_664 absm_3_664 -1e0
 da_3_664 dda_3_663 1e0
 da_3_664 dth_3_664 1.382309853962949e-6
 da_3_664 dda_3_664 -1e0
 t_3_664 COST 1e0
 t_3_664 absp_3_664 -1e0
 t_3_664 absm_3_664 -1e0
 th_3_665 dth_3_664 1e0
 th_3_665 dth_3_665 -1e0
 th_3_665 absp_3_665 1e0
 th_3_665 absm_3_665 -1e0
 da_3_665 dda_3_664 1e0
 da_3_665 dth_3_665 1.382309853962949e-6
 da_3_665 dda_3_665 -1e0
 t_3_665 COST 1e0
 t_3_665 absp_3_665 -1e0
 t_3_665 absm_3_665 -1e0
 th_3_666 dth_3_665 1e0
 th_3_666 dth_3_666 -1e0
 th_3_666 absp_3_666 1e0
 th_3_666 absm_3_666 -1e0
 da_3_666 dda_3_665 1e0
 da_3_666 dth_3_666 1.382309853962949e-6
 da_3_666 dda_3_666 -1e0
 t_3_666 COST 1e0
 t_3_666 absp_3_666 -1e0
 t_3_666 absm_3_666 -1e0
 th_3_667 dth_3_666 1e0
 th_3_667 dth_3_667 -1e0
 th_3_667 absp_3_667 1e0
 th_3_667 absm_3_667 -1e0
 da_3_667 dda_3_666 1e0
 da_3_667 dth_3_667 1.382309853962949e-6
 da_3_667 dda_3_667 -1e0
 t_3_667 COST 1e0
 t_3_667 absp_3_667 -1e0
 t_3_667 absm_3_667 -1e0
 th_3_668 dth_3_667 1e0
 th_3_668 dth_3_668 -1e0
 th_3_668 absp_3_668 1e0
 th_3_668 absm_3_668 -1e0
 da_3_668 dda_3_667 1e0
 da_3_668 dth_3_668 1.382309853962949e-6
 da_3_668 dda_3_668 -1e0
 t_3_668 COST 1e0
 t_3_668 absp_3_668 -1e0
 t_3_668 absm_3_668 -1e0
 th_3_669 dth_3_668 1e0
 th_3_669 dth_3_669 -1e0
 th_3_669 absp_3_669 1e0
 th_3_669 absm_3_669 -1e0
 da_3_669 dda_3_668 1e0
 da_3_669 dth_3_669 1.382309853962949e-6
 da_3_669 dda_3_669 -1e0
 t_3_669 COST 1e0
 t_3_669 absp_3_669 -1e0
 t_3_669 absm_3_669 -1e0
 th_3_670 dth_3_669 1e0
 th_3_670 dth_3_670 -1e0
 th_3_670 absp_3_670 1e0
 th_3_670 absm_3_670 -1e0
 da_3_670 dda_3_669 1e0
 da_3_670 dth_3_670 1.382309853962949e-6
 da_3_670 dda_3_670 -1e0
 t_3_670 COST 1e0
 t_3_670 absp_3_670 -1e0
 t_3_670 absm_3_670 -1e0
 th_3_671 dth_3_670 1e0
 th_3_671 dth_3_671 -1e0
 th_3_671 absp_3_671 1e0
 th_3_671 absm_3_671 -1e0
 da_3_671 dda_3_670 1e0
 da_3_671 dth_3_671 1.382309853962949e-6
 da_3_671 dda_3_671 -1e0
 t_3_671 COST 1e0
 t_3_671 absp_3_671 -1e0
 t_3_671 absm_3_671 -1e0
 th_3_672 dth_3_671 1e0
 th_3_672 dth_3_672 -1e0
 th_3_672 absp_3_672 1e0
 th_3_672 absm_3_672 -1e0
 da_3_672 dda_3_671 1e0
 da_3_672 dth_3_672 1.382309853962949e-6
 da_3_672 dda_3_672 -1e0
 t_3_672 COST 1e0
 t_3_672 absp_3_672 -1e0
 t_3_672 absm_3_672 -1e0
 th_3_673 dth_3_672 1e0
 th_3_673 dth_3_673 -1e0
 th_3_673 absp_3_673 1e0
 th_3_673 absm_3_673 -1e0
 da_3_673 dda_3_672 1e0
 da_3_673 dth_3_673 1.382309853962949e-6
 da_3_673 dda_3_673 -1e0
 t_3_673 COST 1e0
 t_3_673 absp_3_673 -1e0
 t_3_673 absm_3_673 -1e0
 th_3_674 dth_3_673 1e0
 th_3_674 dth_3_674 -1e0
 th_3_674 absp_3_674 1e0
 th_3_674 absm_3_674 -1e0
 da_3_674 dda_3_673 1e0
 da_3_674 dth_3_674 1.382309853962949e-6
 da_3_674 dda_3_674 -1e0
 t_3_674 COST 1e0
 t_3_674 absp_3_674 -1e0
 t_3_674 absm_3_674 -1e0
 th_3_675 dth_3_674 1e0
 th_3_675 dth_3_675 -1e0
 th_3_675 absp_3_675 1e0
 th_3_675 absm_3_675 -1e0
 da_3_675 dda_3_674 1e0
 da_3_675 dth_3_675 1.382309853962949e-6
 da_3_675 dda_3_675 -1e0
 t_3_675 COST 1e0
 t_3_675 absp_3_675 -1e0
 t_3_675 absm_3_675 -1e0
 th_3_676 dth_3_675 1e0
 th_3_676 dth_3_676 -1e0
 th_3_676 absp_3_676 1e0
 th_3_676 absm_3_676 -1e0
 da_3_676 dda_3_675 1e0
 da_3_676 dth_3_676 1.382309853962949e-6
 da_3_676 dda_3_676 -1e0
 t_3_676 COST 1e0
 t_3_676 absp_3_676 -1e0
 t_3_676 absm_3_676 -1e0
 th_3_677 dth_3_676 1e0
 th_3_677 dth_3_677 -1e0
 th_3_677 absp_3_677 1e0
 th_3_677 absm_3_677 -1e0
 da_3_677 dda_3_676 1e0
 da_3_677 dth_3_677 1.382309853962949e-6
 da_3_677 dda_3_677 -1e0
 t_3_677 COST 1e0
 t_3_677 absp_3_677 -1e0
 t_3_677 absm_3_677 -1e0
 th_3_678 dth_3_677 1e0
 th_3_678 dth_3_678 -1e0
 th_3_678 absp_3_678 1e0
 th_3_678 absm_3_678 -1e0
 da_3_678 dda_3_677 1e0
 da_3_678 dth_3_678 1.382309853962949e-6
 da_3_678 dda_3_678 -1e0
 t_3_678 COST 1e0
 t_3_678 absp_3_678 -1e0
 t_3_678 absm_3_678 -1e0
 th_3_679 dth_3_678 1e0
 th_3_679 dth_3_679 -1e0
 th_3_679 absp_3_679 1e0
 th_3_679 absm_3_679 -1e0
 da_3_679 dda_3_678 1e0
 da_3_679 dth_3_679 1.382309853962949e-6
 da_3_679 dda_3_679 -1e0
 t_3_679 COST 1e0
 t_3_679 absp_3_679 -1e0
 t_3_679 absm_3_679 -1e0
 th_3_680 dth_3_679 1e0
 th_3_680 dth_3_680 -1e0
 th_3_680 absp_3_680 1e0
 th_3_680 absm_3_680 -1e0
 da_3_680 dda_3_679 1e0
 da_3_680 dth_3_680 1.382309853962949e-6
 da_3_680 dda_3_680 -1e0
 t_3_680 COST 1e0
 t_3_680 absp_3_680 -1e0
 t_3_680 absm_3_680 -1e0
 th_3_681 dth_3_680 1e0
 th_3_681 dth_3_681 -1e0
 th_3_681 absp_3_681 1e0
 th_3_681 absm_3_681 -1e0
 da_3_681 dda_3_680 1e0
 da_3_681 dth_3_681 1.382309853962949e-6
 da_3_681 dda_3_681 -1e0
 t_3_681 COST 1e0
 t_3_681 absp_3_681 -1e0
 t_3_681 absm_3_681 -1e0
 th_3_682 dth_3_681 1e0
 th_3_682 dth_3_682 -1e0
 th_3_682 absp_3_682 1e0
 th_3_682 absm_3_682 -1e0
 da_3_682 dda_3_681 1e0
 da_3_682 dth_3_682 1.382309853962949e-6
 da_3_682 dda_3_682 -1e0
 t_3_682 COST 1e0
 t_3_682 absp_3_682 -1e0
 t_3_682 absm_3_682 -1e0
 th_3_683 dth_3_682 1e0
 th_3_683 dth_3_683 -1e0
 th_3_683 absp_3_683 1e0
 th_3_683 absm_3_683 -1e0
 da_3_683 dda_3_682 1e0
 da_3_683 dth_3_683 1.382309853962949e-6
 da_3_683 dda_3_683 -1e0
 t_3_683 COST 1e0
 t_3_683 absp_3_683 -1e0
 t_3_683 absm_3_683 -1e0
 th_3_684 dth_3_683 1e0
 th_3_684 dth_3_684 -1e0
 th_3_684 absp_3_684 1e0
 th_3_684 absm_3_684 -1e0
 da_3_684 dda_3_683 1e0
 da_3_684 dth_3_684 1.382309853962949e-6
 da_3_684 dda_3_684 -1e0
 t_3_684 COST 1e0
 t_3_684 absp_3_684 -1e0
 t_3_684 absm_3_684 -1e0
 th_3_685 dth_3_684 1e0
 th_3_685 dth_3_685 -1e0
 th_3_685 absp_3_685 1e0
 th_3_685 absm_3_685 -1e0
 da_3_685 dda_3_684 1e0
 da_3_685 dth_3_685 1.382309853962949e-6
 da_3_685 dda_3_685 -1e0
 t_3_685 COST 1e0
 t_3_685 absp_3_685 -1e0
 t_3_685 absm_3_685 -1e0
 th_3_686 dth_3_685 1e0
 th_3_686 dth_3_686 -1e0
 th_3_686 absp_3_686 1e0
 th_3_686 absm_3_686 -1e0
 da_3_686 dda_3_685 1e0
 da_3_686 dth_3_686 1.382309853962949e-6
 da_3_686 dda_3_686 -1e0
 t_3_686 COST 1e0
 t_3_686 absp_3_686 -1e0
 t_3_686 absm_3_686 -1e0
 th_3_687 dth_3_686 1e0
 th_3_687 dth_3_687 -1e0
 th_3_687 absp_3_687 1e0
 th_3_687 absm_3_687 -1e0
 da_3_687 dda_3_686 1e0
 da_3_687 dth_3_687 1.382309853962949e-6
 da_3_687 dda_3_687 -1e0
 t_3_687 COST 1e0
 t_3_687 absp_3_687 -1e0
 t_3_687 absm_3_687 -1e0
 th_3_688 dth_3_687 1e0
 th_3_688 dth_3_688 -1e0
 th_3_688 absp_3_688 1e0
 th_3_688 absm_3_688 -1e0
 da_3_688 dda_3_687 1e0
 da_3_688 dth_3_688 1.382309853962949e-6
 da_3_688 dda_3_688 -1e0
 t_3_688 COST 1e0
 t_3_688 absp_3_688 -1e0
 t_3_688 absm_3_688 -1e0
 th_3_689 dth_3_688 1e0
 th_3_689 dth_3_689 -1e0
 th_3_689 absp_3_689 1e0
 th_3_689 absm_3_689 -1e0
 da_3_689 dda_3_688 1e0
 da_3_689 dth_3_689 1.382309853962949e-6
 da_3_689 dda_3_689 -1e0
 t_3_689 COST 1e0
 t_3_689 absp_3_689 -1e0
 t_3_689 absm_3_689 -1e0
 th_3_690 dth_3_689 1e0
 th_3_690 dth_3_690 -1e0
 th_3_690 absp_3_690 1e0
 th_3_690 absm_3_690 -1e0
 da_3_690 dda_3_689 1e0
 da_3_690 dth_3_690 1.382309853962949e-6
 da_3_690 dda_3_690 -1e0
 t_3_690 COST 1e0
 t_3_690 absp_3_690 -1e0
 t_3_690 absm_3_690 -1e0
 th_3_691 dth_3_690 1e0
 th_3_691 dth_3_691 -1e0
 th_3_691 absp_3_691 1e0
 th_3_691 absm_3_691 -1e0
 da_3_691 dda_3_690 1e0
 da_3_691 dth_3_691 1.382309853962949e-6
 da_3_691 dda_3_691 -1e0
 t_3_691 COST 1e0
 t_3_691 absp_3_691 -1e0
 t_3_691 absm_3_691 -1e0
 th_3_692 dth_3_691 1e0
 th_3_692 dth_3_692 -1e0
 th_3_692 absp_3_692 1e0
 th_3_692 absm_3_692 -1e0
 da_3_692 dda_3_691 1e0
 da_3_692 dth_3_692 1.382309853962949e-6
 da_3_692 dda_3_692 -1e0
 t_3_692 COST 1e0
 t_3_692 absp_3_692 -1e0
 t_3_692 absm_3_692 -1e0
 th_3_693 dth_3_692 1e0
 th_3_693 dth_3_693 -1e0
 th_3_693 absp_3_693 1e0
 th_3_693 absm_3_693 -1e0
 da_3_693 dda_3_692 1e0
 da_3_693 dth_3_693 1.382309853962949e-6
 da_3_693 dda_3_693 -1e0
 t_3_693 COST 1e0
 t_3_693 absp_3_693 -1e0
 t_3_693 absm_3_693 -1e0
 th_3_694 dth_3_693 1e0
 th_3_694 dth_3_694 -1e0
 th_3_694 absp_3_694 1e0
 th_3_694 absm_3_694 -1e0
 da_3_694 dda_3_693 1e0
 da_3_694 dth_3_694 1.382309853962949e-6
 da_3_694 dda_3_694 -1e0
 t_3_694 COST 1e0
 t_3_694 absp_3_694 -1e0
 t_3_694 absm_3_694 -1e0
 th_3_695 dth_3_694 1e0
 th_3_695 dth_3_695 -1e0
 th_3_695 absp_3_695 1e0
 th_3_695 absm_3_695 -1e0
 da_3_695 dda_3_694 1e0
 da_3_695 dth_3_695 1.382309853962949e-6
 da_3_695 dda_3_695 -1e0
 t_3_695 COST 1e0
 t_3_695 absp_3_695 -1e0
 t_3_695 absm_3_695 -1e0
 th_3_696 dth_3_695 1e0
 th_3_696 dth_3_696 -1e0
 th_3_696 absp_3_696 1e0
 th_3_696 absm_3_696 -1e0
 da_3_696 dda_3_695 1e0
 da_3_696 dth_3_696 1.382309853962949e-6
 da_3_696 dda_3_696 -1e0
 t_3_696 COST 1e0
 t_3_696 absp_3_696 -1e0
 t_3_696 absm_3_696 -1e0
 th_3_697 dth_3_696 1e0
 th_3_697 dth_3_697 -1e0
 th_3_697 absp_3_697 1e0
 th_3_697 absm_3_697 -1e0
 da_3_697 dda_3_696 1e0
 da_3_697 dth_3_697 1.382309853962949e-6
 da_3_697 dda_3_697 -1e0
 t_3_697 COST 1e0
 t_3_697 absp_3_697 -1e0
 t_3_697 absm_3_697 -1e0
 th_3_698 dth_3_697 1e0
 th_3_698 dth_3_698 -1e0
 th_3_698 absp_3_698 1e0
 th_3_698 absm_3_698 -1e0
 da_3_698 dda_3_697 1e0
 da_3_698 dth_3_698 1.382309853962949e-6
 da_3_698 dda_3_698 -1e0
 t_3_698 COST 1e0
 t_3_698 absp_3_698 -1e0
 t_3_698 absm_3_698 -1e0
 th_3_699 dth_3_698 1e0
 th_3_699 dth_3_699 -1e0
 th_3_699 absp_3_699 1e0
 th_3_699 absm_3_699 -1e0
 da_3_699 dda_3_698 1e0
 da_3_699 dth_3_699 1.382309853962949e-6
 da_3_699 dda_3_699 -1e0
 t_3_699 COST 1e0
 t_3_699 absp_3_699 -1e0
 t_3_699 absm_3_699 -1e0
 th_3_700 dth_3_699 1e0
 th_3_700 absp_3_700 1e0
 th_3_700 absm_3_700 -1e0
 da_3_700 dda_3_699 1e0
 t_3_700 COST 1e0
 t_3_700 absp_3_700 -1e0
 t_3_700 absm_3_700 -1e0
RHS
 RHS absp_2_2 2.0943951023931953e0
 RHS absm_2_2 -2.0943951023931953e0
 RHS absp_2_3 2.0943951023931953e0
 RHS absm_2_3 -2.0943951023931953e0
 RHS absp_2_4 2.0943951023931953e0
 RHS absm_2_4 -2.0943951023931953e0
 RHS absp_2_5 2.0943951023931953e0
 RHS absm_2_5 -2.0943951023931953e0
 RHS absp_2_6 2.0943951023931953e0
 RHS absm_2_6 -2.0943951023931953e0
 RHS absp_2_7 2.0943951023931953e0
 RHS absm_2_7 -2.0943951023931953e0
 RHS absp_2_8 2.0943951023931953e0
 RHS absm_2_8 -2.0943951023931953e0
 RHS absp_2_9 2.0943951023931953e0
 RHS absm_2_9 -2.0943951023931953e0
 RHS absp_2_10 2.0943951023931953e0
 RHS absm_2_10 -2.0943951023931953e0
 RHS absp_2_11 2.0943951023931953e0
 RHS absm_2_11 -2.0943951023931953e0
 RHS absp_2_12 2.0943951023931953e0
 RHS absm_2_12 -2.0943951023931953e0
 RHS absp_2_13 2.0943951023931953e0
 RHS absm_2_13 -2.0943951023931953e0
 RHS absp_2_14 2.0943951023931953e0
 RHS absm_2_14 -2.0943951023931953e0
 RHS absp_2_15 2.0943951023931953e0
 RHS absm_2_15 -2.0943951023931953e0
 RHS absp_2_16 2.0943951023931953e0
 RHS absm_2_16 -2.0943951023931953e0
 RHS absp_2_17 2.0943951023931953e0
 RHS absm_2_17 -2.0943951023931953e0
 RHS absp_2_18 2.0943951023931953e0
 RHS absm_2_18 -2.0943951023931953e0
 RHS absp_2_19 2.0943951023931953e0
 RHS absm_2_19 -2.0943951023931953e0
 RHS absp_2_20 2.0943951023931953e0
 RHS absm_2_20 -2.0943951023931953e0
 RHS absp_2_21 2.0943951023931953e0
 RHS absm_2_21 -2.0943951023931953e0
 RHS absp_2_22 2.0943951023931953e0
 RHS absm_2_22 -2.0943951023931953e0
 RHS absp_2_23 2.0943951023931953e0
 RHS absm_2_23 -2.0943951023931953e0
 RHS absp_2_24 2.0943951023931953e0
 RHS absm_2_24 -2.0943951023931953e0
 RHS absp_2_25 2.0943951023931953e0
 RHS absm_2_25 -2.0943951023931953e0
 RHS absp_2_26 2.0943951023931953e0
 RHS absm_2_26 -2.0943951023931953e0
 RHS absp_2_27 2.0943951023931953e0
 RHS absm_2_27 -2.0943951023931953e0
 RHS absp_2_28 2.0943951023931953e0
 RHS absm_2_28 -2.0943951023931953e0
 RHS absp_2_29 2.0943951023931953e0
 RHS absm_2_29 -2.0943951023931953e0
 RHS absp_2_30 2.0943951023931953e0
 RHS absm_2_30 -2.0943951023931953e0
 RHS absp_2_31 2.0943951023931953e0
 RHS absm_2_31 -2.0943951023931953e0
 RHS absp_2_32 2.0943951023931953e0
 RHS absm_2_32 -2.0943951023931953e0
 RHS absp_2_33 2.0943951023931953e0
 RHS absm_2_33 -2.0943951023931953e0
 RHS absp_2_34 2.0943951023931953e0
 RHS absm_2_34 -2.0943951023931953e0
 RHS absp_2_35 2.0943951023931953e0
 RHS absm_2_35 -2.0943951023931953e0
 RHS absp_2_36 2.0943951023931953e0
 RHS absm_2_36 -2.0943951023931953e0
 RHS absp_2_37 2.0943951023931953e0
 RHS absm_2_37 -2.0943951023931953e0
 RHS absp_2_38 2.0943951023931953e0
 RHS absm_2_38 -2.0943951023931953e0
 RHS absp_2_39 2.0943951023931953e0
 RHS absm_2_39 -2.0943951023931953e0
 RHS absp_2_40 2.0943951023931953e0
 RHS absm_2_40 -2.0943951023931953e0
 RHS absp_2_41 2.0943951023931953e0
 RHS absm_2_41 -2.0943951023931953e0
 RHS absp_2_42 2.0943951023931953e0
 RHS absm_2_42 -2.0943951023931953e0
 RHS absp_2_43 2.0943951023931953e0
 RHS absm_2_43 -2.0943951023931953e0
 RHS absp_2_44 2.0943951023931953e0
 RHS absm_2_44 -2.0943951023931953e0
 RHS absp_2_45 2.0943951023931953e0
 RHS absm_2_45 -2.0943951023931953e0
 RHS absp_2_46 2.0943951023931953e0
 RHS absm_2_46 -2.0943951023931953e0
 RHS absp_2_47 2.0943951023931953e0
 RHS absm_2_47 -2.0943951023931953e0
 RHS absp_2_48 2.0943951023931953e0
 RHS absm_2_48 -2.0943951023931953e0
 RHS absp_2_49 2.0943951023931953e0
 RHS absm_2_49 -2.0943951023931953e0
 RHS absp_2_50 2.0943951023931953e0
 RHS absm_2_50 -2.0943951023931953e0
 RHS absp_2_51 2.0943951023931953e0
 RHS absm_2_51 -2.0943951023931953e0
 RHS absp_2_52 2.0943951023931953e0
 RHS absm_2_52 -2.0943951023931953e0
 RHS absp_2_53 2.0943951023931953e0
 RHS absm_2_53 -2.0943951023931953e0
 RHS absp_2_54 2.0943951023931953e0
 RHS absm_2_54 -2.0943951023931953e0
 RHS absp_2_55 2.0943951023931953e0
 RHS absm_2_55 -2.0943951023931953e0
 RHS absp_2_56 2.0943951023931953e0
 RHS absm_2_56 -2.0943951023931953e0
 RHS absp_2_57 2.0943951023931953e0
 RHS absm_2_57 -2.0943951023931953e0
 RHS absp_2_58 2.0943951023931953e0
 RHS absm_2_58 -2.0943951023931953e0
 RHS absp_2_59 2.0943951023931953e0
 RHS absm_2_59 -2.0943951023931953e0
 RHS absp_2_60 2.0943951023931953e0
 RHS absm_2_60 -2.0943951023931953e0
 RHS absp_2_61 2.0943951023931953e0
 RHS absm_2_61 -2.0943951023931953e0
 RHS absp_2_62 2.0943951023931953e0
 RHS absm_2_62 -2.0943951023931953e0
 RHS absp_2_63 2.0943951023931953e0
 RHS absm_2_63 -2.0943951023931953e0
 RHS absp_2_64 2.0943951023931953e0
 RHS absm_2_64 -2.0943951023931953e0
 RHS absp_2_65 2.0943951023931953e0
 RHS absm_2_65 -2.0943951023931953e0
 RHS absp_2_66 2.0943951023931953e0
 RHS absm_2_66 -2.0943951023931953e0
 RHS absp_2_67 2.0943951023931953e0
 RHS absm_2_67 -2.0943951023931953e0
 RHS absp_2_68 2.0943951023931953e0
 RHS absm_2_68 -2.0943951023931953e0
 RHS absp_2_69 2.0943951023931953e0
 RHS absm_2_69 -2.0943951023931953e0
 RHS absp_2_70 2.0943951023931953e0
 RHS absm_2_70 -2.0943951023931953e0
 RHS absp_2_71 2.0943951023931953e0
 RHS absm_2_71 -2.0943951023931953e0
 RHS absp_2_72 2.0943951023931953e0
 RHS absm_2_72 -2.0943951023931953e0
 RHS absp_2_73 2.0943951023931953e0
 RHS absm_2_73 -2.0943951023931953e0
 RHS absp_2_74 2.0943951023931953e0
 RHS absm_2_74 -2.0943951023931953e0
 RHS absp_2_75 2.0943951023931953e0
 RHS absm_2_75 -2.0943951023931953e0
 RHS absp_2_76 2.0943951023931953e0
 RHS absm_2_76 -2.0943951023931953e0
 RHS absp_2_77 2.0943951023931953e0
 RHS absm_2_77 -2.0943951023931953e0
 RHS absp_2_78 2.0943951023931953e0
 RHS absm_2_78 -2.0943951023931953e0
 RHS absp_2_79 2.0943951023931953e0
 RHS absm_2_79 -2.0943951023931953e0
 RHS absp_2_80 2.0943951023931953e0
 RHS absm_2_80 -2.0943951023931953e0
 RHS absp_2_81 2.0943951023931953e0
 RHS absm_2_81 -2.0943951023931953e0
 RHS absp_2_82 2.0943951023931953e0
 RHS absm_2_82 -2.0943951023931953e0
 RHS absp_2_83 2.0943951023931953e0
 RHS absm_2_83 -2.0943951023931953e0
 RHS absp_2_84 2.0943951023931953e0
 RHS absm_2_84 -2.0943951023931953e0
 RHS absp_2_85 2.0943951023931953e0
 RHS absm_2_85 -2.0943951023931953e0
 RHS absp_2_86 2.0943951023931953e0
 RHS absm_2_86 -2.0943951023931953e0
 RHS absp_2_87 2.0943951023931953e0
 RHS absm_2_87 -2.0943951023931953e0
 RHS absp_2_88 2.0943951023931953e0
 RHS absm_2_88 -2.0943951023931953e0
 RHS absp_2_89 2.0943951023931953e0
 RHS absm_2_89 -2.0943951023931953e0
 RHS absp_2_90 2.0943951023931953e0
 RHS absm_2_90 -2.0943951023931953e0
 RHS absp_2_91 2.0943951023931953e0
 RHS absm_2_91 -2.0943951023931953e0
 RHS absp_2_92 2.0943951023931953e0
 RHS absm_2_92 -2.0943951023931953e0
 RHS absp_2_93 2.0943951023931953e0
 RHS absm_2_93 -2.0943951023931953e0
 RHS absp_2_94 2.0943951023931953e0
 RHS absm_2_94 -2.0943951023931953e0
 RHS absp_2_95 2.0943951023931953e0
 RHS absm_2_95 -2.0943951023931953e0
 RHS absp_2_96 2.0943951023931953e0
 RHS absm_2_96 -2.0943951023931953e0
 RHS absp_2_97 2.0943951023931953e0
 RHS absm_2_97 -2.0943951023931953e0
 RHS absp_2_98 2.0943951023931953e0
 RHS absm_2_98 -2.0943951023931953e0
 RHS absp_2_99 2.0943951023931953e0
 RHS absm_2_99 -2.0943951023931953e0
 RHS absp_2_100 2.0943951023931953e0
 RHS absm_2_100 -2.0943951023931953e0
 RHS absp_2_101 2.0943951023931953e0
 RHS absm_2_101 -2.0943951023931953e0
 RHS absp_2_102 2.0943951023931953e0
 RHS absm_2_102 -2.0943951023931953e0
 RHS absp_2_103 2.0943951023931953e0
 RHS absm_2_103 -2.0943951023931953e0
 RHS absp_2_104 2.0943951023931953e0
 RHS absm_2_104 -2.0943951023931953e0
 RHS absp_2_105 2.0943951023931953e0
 RHS absm_2_105 -2.0943951023931953e0
 RHS absp_2_106 2.0943951023931953e0
 RHS absm_2_106 -2.0943951023931953e0
 RHS absp_2_107 2.0943951023931953e0
 RHS absm_2_107 -2.0943951023931953e0
 RHS absp_2_108 2.0943951023931953e0
 RHS absm_2_108 -2.0943951023931953e0
 RHS absp_2_109 2.0943951023931953e0
 RHS absm_2_109 -2.0943951023931953e0
 RHS absp_2_110 2.0943951023931953e0
 RHS absm_2_110 -2.0943951023931953e0
 RHS absp_2_111 2.0943951023931953e0
 RHS absm_2_111 -2.0943951023931953e0
 RHS absp_2_112 2.0943951023931953e0
 RHS absm_2_112 -2.0943951023931953e0
 RHS absp_2_113 2.0943951023931953e0
 RHS absm_2_113 -2.0943951023931953e0
 RHS absp_2_114 2.0943951023931953e0
 RHS absm_2_114 -2.0943951023931953e0
 RHS absp_2_115 2.0943951023931953e0
 RHS absm_2_115 -2.0943951023931953e0
 RHS absp_2_116 2.0943951023931953e0
 RHS absm_2_116 -2.0943951023931953e0
 RHS absp_2_117 2.0943951023931953e0
 RHS absm_2_117 -2.0943951023931953e0
 RHS absp_2_118 2.0943951023931953e0
 RHS absm_2_118 -2.0943951023931953e0
 RHS absp_2_119 2.0943951023931953e0
 RHS absm_2_119 -2.0943951023931953e0
 RHS absp_2_120 2.0943951023931953e0
 RHS absm_2_120 -2.0943951023931953e0
 RHS absp_2_121 2.0943951023931953e0
 RHS absm_2_121 -2.0943951023931953e0
 RHS absp_2_122 2.0943951023931953e0
 RHS absm_2_122 -2.0943951023931953e0
 RHS absp_2_123 2.0943951023931953e0
 RHS absm_2_123 -2.0943951023931953e0
 RHS absp_2_124 2.0943951023931953e0
 RHS absm_2_124 -2.0943951023931953e0
 RHS absp_2_125 2.0943951023931953e0
 RHS absm_2_125 -2.0943951023931953e0
 RHS absp_2_126 2.0943951023931953e0
 RHS absm_2_126 -2.0943951023931953e0
 RHS absp_2_127 2.0943951023931953e0
 RHS absm_2_127 -2.0943951023931953e0
 RHS absp_2_128 2.0943951023931953e0
 RHS absm_2_128 -2.0943951023931953e0
 RHS absp_2_129 2.0943951023931953e0
 RHS absm_2_129 -2.0943951023931953e0
 RHS absp_2_130 2.0943951023931953e0
 RHS absm_2_130 -2.0943951023931953e0
 RHS absp_2_131 2.0943951023931953e0
 RHS absm_2_131 -2.0943951023931953e0
 RHS absp_2_132 2.0943951023931953e0
 RHS absm_2_132 -2.0943951023931953e0
 RHS absp_2_133 2.0943951023931953e0
 RHS absm_2_133 -2.0943951023931953e0
 RHS absp_2_134 2.0943951023931953e0
 RHS absm_2_134 -2.0943951023931953e0
 RHS absp_2_135 2.0943951023931953e0
 RHS absm_2_135 -2.0943951023931953e0
 RHS absp_2_136 2.0943951023931953e0
 RHS absm_2_136 -2.0943951023931953e0
 RHS absp_2_137 2.0943951023931953e0
 RHS absm_2_137 -2.0943951023931953e0
 RHS absp_2_138 2.0943951023931953e0
 RHS absm_2_138 -2.0943951023931953e0
 RHS absp_2_139 2.0943951023931953e0
 RHS absm_2_139 -2.0943951023931953e0
 RHS absp_2_140 2.0943951023931953e0
 RHS absm_2_140 -2.0943951023931953e0
 RHS absp_2_141 2.0943951023931953e0
 RHS absm_2_141 -2.0943951023931953e0
 RHS absp_2_142 2.0943951023931953e0
 RHS absm_2_142 -2.0943951023931953e0
 RHS absp_2_143 2.0943951023931953e0
 RHS absm_2_143 -2.0943951023931953e0
 RHS absp_2_144 2.0943951023931953e0
 RHS absm_2_144 -2.0943951023931953e0
 RHS absp_2_145 2.0943951023931953e0
 RHS absm_2_145 -2.0943951023931953e0
 RHS absp_2_146 2.0943951023931953e0
 RHS absm_2_146 -2.0943951023931953e0
 RHS absp_2_147 2.0943951023931953e0
 RHS absm_2_147 -2.0943951023931953e0
 RHS absp_2_148 2.0943951023931953e0
 RHS absm_2_148 -2.0943951023931953e0
 RHS absp_2_149 2.0943951023931953e0
 RHS absm_2_149 -2.0943951023931953e0
 RHS absp_2_150 2.0943951023931953e0
 RHS absm_2_150 -2.0943951023931953e0
 RHS absp_2_151 2.0943951023931953e0
 RHS absm_2_151 -2.0943951023931953e0
 RHS absp_2_152 2.0943951023931953e0
 RHS absm_2_152 -2.0943951023931953e0
 RHS absp_2_153 2.0943951023931953e0
 RHS absm_2_153 -2.0943951023931953e0
 RHS absp_2_154 2.0943951023931953e0
 RHS absm_2_154 -2.0943951023931953e0
 RHS absp_2_155 2.0943951023931953e0
 RHS absm_2_155 -2.0943951023931953e0
 RHS absp_2_156 2.0943951023931953e0
 RHS absm_2_156 -2.0943951023931953e0
 RHS absp_2_157 2.0943951023931953e0
 RHS absm_2_157 -2.0943951023931953e0
 RHS absp_2_158 2.0943951023931953e0
 RHS absm_2_158 -2.0943951023931953e0
 RHS absp_2_159 2.0943951023931953e0
 RHS absm_2_159 -2.0943951023931953e0
 RHS absp_2_160 2.0943951023931953e0
 RHS absm_2_160 -2.0943951023931953e0
 RHS absp_2_161 2.0943951023931953e0
 RHS absm_2_161 -2.0943951023931953e0
 RHS absp_2_162 2.0943951023931953e0
 RHS absm_2_162 -2.0943951023931953e0
 RHS absp_2_163 2.0943951023931953e0
 RHS absm_2_163 -2.0943951023931953e0
 RHS absp_2_164 2.0943951023931953e0
 RHS absm_2_164 -2.0943951023931953e0
 RHS absp_2_165 2.0943951023931953e0
 RHS absm_2_165 -2.0943951023931953e0
 RHS absp_2_166 2.0943951023931953e0
 RHS absm_2_166 -2.0943951023931953e0
 RHS absp_2_167 2.0943951023931953e0
 RHS absm_2_167 -2.0943951023931953e0
 RHS absp_2_168 2.0943951023931953e0
 RHS absm_2_168 -2.0943951023931953e0
 RHS absp_2_169 2.0943951023931953e0
 RHS absm_2_169 -2.0943951023931953e0
 RHS absp_2_170 2.0943951023931953e0
 RHS absm_2_170 -2.0943951023931953e0
 RHS absp_2_171 2.0943951023931953e0
 RHS absm_2_171 -2.0943951023931953e0
 RHS absp_2_172 2.0943951023931953e0
 RHS absm_2_172 -2.0943951023931953e0
 RHS absp_2_173 2.0943951023931953e0
 RHS absm_2_173 -2.0943951023931953e0
 RHS absp_2_174 2.0943951023931953e0
 RHS absm_2_174 -2.0943951023931953e0
 RHS absp_2_175 2.0943951023931953e0
 RHS absm_2_175 -2.0943951023931953e0
 RHS absp_2_176 2.0943951023931953e0
 RHS absm_2_176 -2.0943951023931953e0
 RHS absp_2_177 2.0943951023931953e0
 RHS absm_2_177 -2.0943951023931953e0
 RHS absp_2_178 2.0943951023931953e0
 RHS absm_2_178 -2.0943951023931953e0
 RHS absp_2_179 2.0943951023931953e0
 RHS absm_2_179 -2.0943951023931953e0
 RHS absp_2_180 2.0943951023931953e0
 RHS absm_2_180 -2.0943951023931953e0
 RHS absp_2_181 2.0943951023931953e0
 RHS absm_2_181 -2.0943951023931953e0
 RHS absp_2_182 2.0943951023931953e0
 RHS absm_2_182 -2.0943951023931953e0
 RHS absp_2_183 2.0943951023931953e0
 RHS absm_2_183 -2.0943951023931953e0
 RHS absp_2_184 2.0943951023931953e0
 RHS absm_2_184 -2.0943951023931953e0
 RHS absp_2_185 2.0943951023931953e0
 RHS absm_2_185 -2.0943951023931953e0
 RHS absp_2_186 2.0943951023931953e0
 RHS absm_2_186 -2.0943951023931953e0
 RHS absp_2_187 2.0943951023931953e0
 RHS absm_2_187 -2.0943951023931953e0
 RHS absp_2_188 2.0943951023931953e0
 RHS absm_2_188 -2.0943951023931953e0
 RHS absp_2_189 2.0943951023931953e0
 RHS absm_2_189 -2.0943951023931953e0
 RHS absp_2_190 2.0943951023931953e0
 RHS absm_2_190 -2.0943951023931953e0
 RHS absp_2_191 2.0943951023931953e0
 RHS absm_2_191 -2.0943951023931953e0
 RHS absp_2_192 2.0943951023931953e0
 RHS absm_2_192 -2.0943951023931953e0
 RHS absp_2_193 2.0943951023931953e0
 RHS absm_2_193 -2.0943951023931953e0
 RHS absp_2_194 2.0943951023931953e0
 RHS absm_2_194 -2.0943951023931953e0
 RHS absp_2_195 2.0943951023931953e0
 RHS absm_2_195 -2.0943951023931953e0
 RHS absp_2_196 2.0943951023931953e0
 RHS absm_2_196 -2.0943951023931953e0
 RHS absp_2_197 2.0943951023931953e0
 RHS absm_2_197 -2.0943951023931953e0
 RHS absp_2_198 2.0943951023931953e0
 RHS absm_2_198 -2.0943951023931953e0
 RHS absp_2_199 2.0943951023931953e0
 RHS absm_2_199 -2.0943951023931953e0
 RHS absp_2_200 2.0943951023931953e0
 RHS absm_2_200 -2.0943951023931953e0
 RHS absp_2_201 2.0943951023931953e0
 RHS absm_2_201 -2.0943951023931953e0
 RHS absp_2_202 2.0943951023931953e0
 RHS absm_2_202 -2.0943951023931953e0
 RHS absp_2_203 2.0943951023931953e0
 RHS absm_2_203 -2.0943951023931953e0
 RHS absp_2_204 2.0943951023931953e0
 RHS absm_2_204 -2.0943951023931953e0
 RHS absp_2_205 2.0943951023931953e0
 RHS absm_2_205 -2.0943951023931953e0
 RHS absp_2_206 2.0943951023931953e0
 RHS absm_2_206 -2.0943951023931953e0
 RHS absp_2_207 2.0943951023931953e0
 RHS absm_2_207 -2.0943951023931953e0
 RHS absp_2_208 2.0943951023931953e0
 RHS absm_2_208 -2.0943951023931953e0
 RHS absp_2_209 2.0943951023931953e0
 RHS absm_2_209 -2.0943951023931953e0
 RHS absp_2_210 2.0943951023931953e0
 RHS absm_2_210 -2.0943951023931953e0
 RHS absp_2_211 2.0943951023931953e0
 RHS absm_2_211 -2.0943951023931953e0
 RHS absp_2_212 2.0943951023931953e0
 RHS absm_2_212 -2.0943951023931953e0
 RHS absp_2_213 2.0943951023931953e0
 RHS absm_2_213 -2.0943951023931953e0
 RHS absp_2_214 2.0943951023931953e0
 RHS absm_2_214 -2.0943951023931953e0
 RHS absp_2_215 2.0943951023931953e0
 RHS absm_2_215 -2.0943951023931953e0
 RHS absp_2_216 2.0943951023931953e0
 RHS absm_2_216 -2.0943951023931953e0
 RHS absp_2_217 2.0943951023931953e0
 RHS absm_2_217 -2.0943951023931953e0
 RHS absp_2_218 2.0943951023931953e0
 RHS absm_2_218 -2.0943951023931953e0
 RHS absp_2_219 2.0943951023931953e0
 RHS absm_2_219 -2.0943951023931953e0
 RHS absp_2_220 2.0943951023931953e0
 RHS absm_2_220 -2.0943951023931953e0
 RHS absp_2_221 2.0943951023931953e0
 RHS absm_2_221 -2.0943951023931953e0
 RHS absp_2_222 2.0943951023931953e0
 RHS absm_2_222 -2.0943951023931953e0
 RHS absp_2_223 2.0943951023931953e0
 RHS absm_2_223 -2.0943951023931953e0
 RHS absp_2_224 2.0943951023931953e0
 RHS absm_2_224 -2.0943951023931953e0
 RHS absp_2_225 2.0943951023931953e0
 RHS absm_2_225 -2.0943951023931953e0
 RHS absp_2_226 2.0943951023931953e0
 RHS absm_2_226 -2.0943951023931953e0
 RHS absp_2_227 2.0943951023931953e0
 RHS absm_2_227 -2.0943951023931953e0
 RHS absp_2_228 2.0943951023931953e0
 RHS absm_2_228 -2.0943951023931953e0
 RHS absp_2_229 2.0943951023931953e0
 RHS absm_2_229 -2.0943951023931953e0
 RHS absp_2_230 2.0943951023931953e0
 RHS absm_2_230 -2.0943951023931953e0
 RHS absp_2_231 2.0943951023931953e0
 RHS absm_2_231 -2.0943951023931953e0
 RHS absp_2_232 2.0943951023931953e0
 RHS absm_2_232 -2.0943951023931953e0
 RHS absp_2_233 2.0943951023931953e0
 RHS absm_2_233 -2.0943951023931953e0
 RHS absp_2_234 2.0943951023931953e0
 RHS absm_2_234 -2.0943951023931953e0
 RHS absp_2_235 2.0943951023931953e0
 RHS absm_2_235 -2.0943951023931953e0
 RHS absp_2_236 2.0943951023931953e0
 RHS absm_2_236 -2.0943951023931953e0
 RHS absp_2_237 2.0943951023931953e0
 RHS absm_2_237 -2.0943951023931953e0
 RHS absp_2_238 2.0943951023931953e0
 RHS absm_2_238 -2.0943951023931953e0
 RHS absp_2_239 2.0943951023931953e0
 RHS absm_2_239 -2.0943951023931953e0
 RHS absp_2_240 2.0943951023931953e0
 RHS absm_2_240 -2.0943951023931953e0
 RHS absp_2_241 2.0943951023931953e0
 RHS absm_2_241 -2.0943951023931953e0
 RHS absp_2_242 2.0943951023931953e0
 RHS absm_2_242 -2.0943951023931953e0
 RHS absp_2_243 2.0943951023931953e0
 RHS absm_2_243 -2.0943951023931953e0
 RHS absp_2_244 2.0943951023931953e0
 RHS absm_2_244 -2.0943951023931953e0
 RHS absp_2_245 2.0943951023931953e0
 RHS absm_2_245 -2.0943951023931953e0
 RHS absp_2_246 2.0943951023931953e0
 RHS absm_2_246 -2.0943951023931953e0
 RHS absp_2_247 2.0943951023931953e0
 RHS absm_2_247 -2.0943951023931953e0
 RHS absp_2_248 2.0943951023931953e0
 RHS absm_2_248 -2.0943951023931953e0
 RHS absp_2_249 2.0943951023931953e0
 RHS absm_2_249 -2.0943951023931953e0
 RHS absp_2_250 2.0943951023931953e0
 RHS absm_2_250 -2.0943951023931953e0
 RHS absp_2_251 2.0943951023931953e0
 RHS absm_2_251 -2.0943951023931953e0
 RHS absp_2_252 2.0943951023931953e0
 RHS absm_2_252 -2.0943951023931953e0
 RHS absp_2_253 2.0943951023931953e0
 RHS absm_2_253 -2.0943951023931953e0
 RHS absp_2_254 2.0943951023931953e0
 RHS absm_2_254 -2.0943951023931953e0
 RHS absp_2_255 2.0943951023931953e0
 RHS absm_2_255 -2.0943951023931953e0
 RHS absp_2_256 2.0943951023931953e0
 RHS absm_2_256 -2.0943951023931953e0
 RHS absp_2_257 2.0943951023931953e0
 RHS absm_2_257 -2.0943951023931953e0
 RHS absp_2_258 2.0943951023931953e0
 RHS absm_2_258 -2.0943951023931953e0
 RHS absp_2_259 2.0943951023931953e0
 RHS absm_2_259 -2.0943951023931953e0
 RHS absp_2_260 2.0943951023931953e0
 RHS absm_2_260 -2.0943951023931953e0
 RHS absp_2_261 2.0943951023931953e0
 RHS absm_2_261 -2.0943951023931953e0
 RHS absp_2_262 2.0943951023931953e0
 RHS absm_2_262 -2.0943951023931953e0
 RHS absp_2_263 2.0943951023931953e0
 RHS absm_2_263 -2.0943951023931953e0
 RHS absp_2_264 2.0943951023931953e0
 RHS absm_2_264 -2.0943951023931953e0
 RHS absp_2_265 2.0943951023931953e0
 RHS absm_2_265 -2.0943951023931953e0
 RHS absp_2_266 2.0943951023931953e0
 RHS absm_2_266 -2.0943951023931953e0
 RHS absp_2_267 2.0943951023931953e0
 RHS absm_2_267 -2.0943951023931953e0
 RHS absp_2_268 2.0943951023931953e0
 RHS absm_2_268 -2.0943951023931953e0
 RHS absp_2_269 2.0943951023931953e0
 RHS absm_2_269 -2.0943951023931953e0
 RHS absp_2_270 2.0943951023931953e0
 RHS absm_2_270 -2.0943951023931953e0
 RHS absp_2_271 2.0943951023931953e0
 RHS absm_2_271 -2.0943951023931953e0
 RHS absp_2_272 2.0943951023931953e0
 RHS absm_2_272 -2.0943951023931953e0
 RHS absp_2_273 2.0943951023931953e0
 RHS absm_2_273 -2.0943951023931953e0
 RHS absp_2_274 2.0943951023931953e0
 RHS absm_2_274 -2.0943951023931953e0
 RHS absp_2_275 2.0943951023931953e0
 RHS absm_2_275 -2.0943951023931953e0
 RHS absp_2_276 2.0943951023931953e0
 RHS absm_2_276 -2.0943951023931953e0
 RHS absp_2_277 2.0943951023931953e0
 RHS absm_2_277 -2.0943951023931953e0
 RHS absp_2_278 2.0943951023931953e0
 RHS absm_2_278 -2.0943951023931953e0
 RHS absp_2_279 2.0943951023931953e0
 RHS absm_2_279 -2.0943951023931953e0
 RHS absp_2_280 2.0943951023931953e0
 RHS absm_2_280 -2.0943951023931953e0
 RHS absp_2_281 2.0943951023931953e0
 RHS absm_2_281 -2.0943951023931953e0
 RHS absp_2_282 2.0943951023931953e0
 RHS absm_2_282 -2.0943951023931953e0
 RHS absp_2_283 2.0943951023931953e0
 RHS absm_2_283 -2.0943951023931953e0
 RHS absp_2_284 2.0943951023931953e0
 RHS absm_2_284 -2.0943951023931953e0
 RHS absp_2_285 2.0943951023931953e0
 RHS absm_2_285 -2.0943951023931953e0
 RHS absp_2_286 2.0943951023931953e0
 RHS absm_2_286 -2.0943951023931953e0
 RHS absp_2_287 2.0943951023931953e0
 RHS absm_2_287 -2.0943951023931953e0
 RHS absp_2_288 2.0943951023931953e0
 RHS absm_2_288 -2.0943951023931953e0
 RHS absp_2_289 2.0943951023931953e0
 RHS absm_2_289 -2.0943951023931953e0
 RHS absp_2_290 2.0943951023931953e0
 RHS absm_2_290 -2.0943951023931953e0
 RHS absp_2_291 2.0943951023931953e0
 RHS absm_2_291 -2.0943951023931953e0
 RHS absp_2_292 2.0943951023931953e0
 RHS absm_2_292 -2.0943951023931953e0
 RHS absp_2_293 2.0943951023931953e0
 RHS absm_2_293 -2.0943951023931953e0
 RHS absp_2_294 2.0943951023931953e0
 RHS absm_2_294 -2.0943951023931953e0
 RHS absp_2_295 2.0943951023931953e0
 RHS absm_2_295 -2.0943951023931953e0
 RHS absp_2_296 2.0943951023931953e0
 RHS absm_2_296 -2.0943951023931953e0
 RHS absp_2_297 2.0943951023931953e0
 RHS absm_2_297 -2.0943951023931953e0
 RHS absp_2_298 2.0943951023931953e0
 RHS absm_2_298 -2.0943951023931953e0
 RHS absp_2_299 2.0943951023931953e0
 RHS absm_2_299 -2.0943951023931953e0
 RHS absp_2_300 2.0943951023931953e0
 RHS absm_2_300 -2.0943951023931953e0
 RHS absp_2_301 2.0943951023931953e0
 RHS absm_2_301 -2.0943951023931953e0
 RHS absp_2_302 2.0943951023931953e0
 RHS absm_2_302 -2.0943951023931953e0
 RHS absp_2_303 2.0943951023931953e0
 RHS absm_2_303 -2.0943951023931953e0
 RHS absp_2_304 2.0943951023931953e0
 RHS absm_2_304 -2.0943951023931953e0
 RHS absp_2_305 2.0943951023931953e0
 RHS absm_2_305 -2.0943951023931953e0
 RHS absp_2_306 2.0943951023931953e0
 RHS absm_2_306 -2.0943951023931953e0
 RHS absp_2_307 2.0943951023931953e0
 RHS absm_2_307 -2.0943951023931953e0
 RHS absp_2_308 2.0943951023931953e0
 RHS absm_2_308 -2.0943951023931953e0
 RHS absp_2_309 2.0943951023931953e0
 RHS absm_2_309 -2.0943951023931953e0
 RHS absp_2_310 2.0943951023931953e0
 RHS absm_2_310 -2.0943951023931953e0
 RHS absp_2_311 2.0943951023931953e0
 RHS absm_2_311 -2.0943951023931953e0
 RHS absp_2_312 2.0943951023931953e0
 RHS absm_2_312 -2.0943951023931953e0
 RHS absp_2_313 2.0943951023931953e0
 RHS absm_2_313 -2.0943951023931953e0
 RHS absp_2_314 2.0943951023931953e0
 RHS absm_2_314 -2.0943951023931953e0
 RHS absp_2_315 2.0943951023931953e0
 RHS absm_2_315 -2.0943951023931953e0
 RHS absp_2_316 2.0943951023931953e0
 RHS absm_2_316 -2.0943951023931953e0
 RHS absp_2_317 2.0943951023931953e0
 RHS absm_2_317 -2.0943951023931953e0
 RHS absp_2_318 2.0943951023931953e0
 RHS absm_2_318 -2.0943951023931953e0
 RHS absp_2_319 2.0943951023931953e0
 RHS absm_2_319 -2.0943951023931953e0
 RHS absp_2_320 2.0943951023931953e0
 RHS absm_2_320 -2.0943951023931953e0
 RHS absp_2_321 2.0943951023931953e0
 RHS absm_2_321 -2.0943951023931953e0
 RHS absp_2_322 2.0943951023931953e0
 RHS absm_2_322 -2.0943951023931953e0
 RHS absp_2_323 2.0943951023931953e0
 RHS absm_2_323 -2.0943951023931953e0
 RHS absp_2_324 2.0943951023931953e0
 RHS absm_2_324 -2.0943951023931953e0
 RHS absp_2_325 2.0943951023931953e0
 RHS absm_2_325 -2.0943951023931953e0
 RHS absp_2_326 2.0943951023931953e0
 RHS absm_2_326 -2.0943951023931953e0
 RHS absp_2_327 2.0943951023931953e0
 RHS absm_2_327 -2.0943951023931953e0
 RHS absp_2_328 2.0943951023931953e0
 RHS absm_2_328 -2.0943951023931953e0
 RHS absp_2_329 2.0943951023931953e0
 RHS absm_2_329 -2.0943951023931953e0
 RHS absp_2_330 2.0943951023931953e0
 RHS absm_2_330 -2.0943951023931953e0
 RHS absp_2_331 2.0943951023931953e0
 RHS absm_2_331 -2.0943951023931953e0
 RHS absp_2_332 2.0943951023931953e0
 RHS absm_2_332 -2.0943951023931953e0
 RHS absp_2_333 2.0943951023931953e0
 RHS absm_2_333 -2.0943951023931953e0
 RHS absp_2_334 2.0943951023931953e0
 RHS absm_2_334 -2.0943951023931953e0
 RHS absp_2_335 2.0943951023931953e0
 RHS absm_2_335 -2.0943951023931953e0
 RHS absp_2_336 2.0943951023931953e0
 RHS absm_2_336 -2.0943951023931953e0
 RHS absp_2_337 2.0943951023931953e0
 RHS absm_2_337 -2.0943951023931953e0
 RHS absp_2_338 2.0943951023931953e0
 RHS absm_2_338 -2.0943951023931953e0
 RHS absp_2_339 2.0943951023931953e0
 RHS absm_2_339 -2.0943951023931953e0
 RHS absp_2_340 2.0943951023931953e0
 RHS absm_2_340 -2.0943951023931953e0
 RHS absp_2_341 2.0943951023931953e0
 RHS absm_2_341 -2.0943951023931953e0
 RHS absp_2_342 2.0943951023931953e0
 RHS absm_2_342 -2.0943951023931953e0
 RHS absp_2_343 2.0943951023931953e0
 RHS absm_2_343 -2.0943951023931953e0
 RHS absp_2_344 2.0943951023931953e0
 RHS absm_2_344 -2.0943951023931953e0
 RHS absp_2_345 2.0943951023931953e0
 RHS absm_2_345 -2.0943951023931953e0
 RHS absp_2_346 2.0943951023931953e0
 RHS absm_2_346 -2.0943951023931953e0
 RHS absp_2_347 2.0943951023931953e0
 RHS absm_2_347 -2.0943951023931953e0
 RHS absp_2_348 2.0943951023931953e0
 RHS absm_2_348 -2.0943951023931953e0
 RHS absp_2_349 2.0943951023931953e0
 RHS absm_2_349 -2.0943951023931953e0
 RHS absp_2_350 2.0943951023931953e0
 RHS absm_2_350 -2.0943951023931953e0
 RHS absp_2_351 2.0943951023931953e0
 RHS absm_2_351 -2.0943951023931953e0
 RHS absp_2_352 2.0943951023931953e0
 RHS absm_2_352 -2.0943951023931953e0
 RHS absp_2_353 2.0943951023931953e0
 RHS absm_2_353 -2.0943951023931953e0
 RHS absp_2_354 2.0943951023931953e0
 RHS absm_2_354 -2.0943951023931953e0
 RHS absp_2_355 2.0943951023931953e0
 RHS absm_2_355 -2.0943951023931953e0
 RHS absp_2_356 2.0943951023931953e0
 RHS absm_2_356 -2.0943951023931953e0
 RHS absp_2_357 2.0943951023931953e0
 RHS absm_2_357 -2.0943951023931953e0
 RHS absp_2_358 2.0943951023931953e0
 RHS absm_2_358 -2.0943951023931953e0
 RHS absp_2_359 2.0943951023931953e0
 RHS absm_2_359 -2.0943951023931953e0
 RHS absp_2_360 2.0943951023931953e0
 RHS absm_2_360 -2.0943951023931953e0
 RHS absp_2_361 2.0943951023931953e0
 RHS absm_2_361 -2.0943951023931953e0
 RHS absp_2_362 2.0943951023931953e0
 RHS absm_2_362 -2.0943951023931953e0
 RHS absp_2_363 2.0943951023931953e0
 RHS absm_2_363 -2.0943951023931953e0
 RHS absp_2_364 2.0943951023931953e0
 RHS absm_2_364 -2.0943951023931953e0
 RHS absp_2_365 2.0943951023931953e0
 RHS absm_2_365 -2.0943951023931953e0
 RHS absp_2_366 2.0943951023931953e0
 RHS absm_2_366 -2.0943951023931953e0
 RHS absp_2_367 2.0943951023931953e0
 RHS absm_2_367 -2.0943951023931953e0
 RHS absp_2_368 2.0943951023931953e0
 RHS absm_2_368 -2.0943951023931953e0
 RHS absp_2_369 2.0943951023931953e0
 RHS absm_2_369 -2.0943951023931953e0
 RHS absp_2_370 2.0943951023931953e0
 RHS absm_2_370 -2.0943951023931953e0
 RHS absp_2_371 2.0943951023931953e0
 RHS absm_2_371 -2.0943951023931953e0
 RHS absp_2_372 2.0943951023931953e0
 RHS absm_2_372 -2.0943951023931953e0
 RHS absp_2_373 2.0943951023931953e0
 RHS absm_2_373 -2.0943951023931953e0
 RHS absp_2_374 2.0943951023931953e0
 RHS absm_2_374 -2.0943951023931953e0
 RHS absp_2_375 2.0943951023931953e0
 RHS absm_2_375 -2.0943951023931953e0
 RHS absp_2_376 2.0943951023931953e0
 RHS absm_2_376 -2.0943951023931953e0
 RHS absp_2_377 2.0943951023931953e0
 RHS absm_2_377 -2.0943951023931953e0
 RHS absp_2_378 2.0943951023931953e0
 RHS absm_2_378 -2.0943951023931953e0
 RHS absp_2_379 2.0943951023931953e0
 RHS absm_2_379 -2.0943951023931953e0
 RHS absp_2_380 2.0943951023931953e0
 RHS absm_2_380 -2.0943951023931953e0
 RHS absp_2_381 2.0943951023931953e0
 RHS absm_2_381 -2.0943951023931953e0
 RHS absp_2_382 2.0943951023931953e0
 RHS absm_2_382 -2.0943951023931953e0
 RHS absp_2_383 2.0943951023931953e0
 RHS absm_2_383 -2.0943951023931953e0
 RHS absp_2_384 2.0943951023931953e0
 RHS absm_2_384 -2.0943951023931953e0
 RHS absp_2_385 2.0943951023931953e0
 RHS absm_2_385 -2.0943951023931953e0
 RHS absp_2_386 2.0943951023931953e0
 RHS absm_2_386 -2.0943951023931953e0
 RHS absp_2_387 2.0943951023931953e0
 RHS absm_2_387 -2.0943951023931953e0
 RHS absp_2_388 2.0943951023931953e0
 RHS absm_2_388 -2.0943951023931953e0
 RHS absp_2_389 2.0943951023931953e0
 RHS absm_2_389 -2.0943951023931953e0
 RHS absp_2_390 2.0943951023931953e0
 RHS absm_2_390 -2.0943951023931953e0
 RHS absp_2_391 2.0943951023931953e0
 RHS absm_2_391 -2.0943951023931953e0
 RHS absp_2_392 2.0943951023931953e0
 RHS absm_2_392 -2.0943951023931953e0
 RHS absp_2_393 2.0943951023931953e0
 RHS absm_2_393 -2.0943951023931953e0
 RHS absp_2_394 2.0943951023931953e0
 RHS absm_2_394 -2.0943951023931953e0
 RHS absp_2_395 2.0943951023931953e0
 RHS absm_2_395 -2.0943951023931953e0
 RHS absp_2_396 2.0943951023931953e0
 RHS absm_2_396 -2.0943951023931953e0
 RHS absp_2_397 2.0943951023931953e0
 RHS absm_2_397 -2.0943951023931953e0
 RHS absp_2_398 2.0943951023931953e0
 RHS absm_2_398 -2.0943951023931953e0
 RHS absp_2_399 2.0943951023931953e0
 RHS absm_2_399 -2.0943951023931953e0
 RHS absp_2_400 2.0943951023931953e0
 RHS absm_2_400 -2.0943951023931953e0
 RHS absp_2_401 2.0943951023931953e0
 RHS absm_2_401 -2.0943951023931953e0
 RHS absp_2_402 2.0943951023931953e0
 RHS absm_2_402 -2.0943951023931953e0
 RHS absp_2_403 2.0943951023931953e0
 RHS absm_2_403 -2.0943951023931953e0
 RHS absp_2_404 2.0943951023931953e0
 RHS absm_2_404 -2.0943951023931953e0
 RHS absp_2_405 2.0943951023931953e0
 RHS absm_2_405 -2.0943951023931953e0
 RHS absp_2_406 2.0943951023931953e0
 RHS absm_2_406 -2.0943951023931953e0
 RHS absp_2_407 2.0943951023931953e0
 RHS absm_2_407 -2.0943951023931953e0
 RHS absp_2_408 2.0943951023931953e0
 RHS absm_2_408 -2.0943951023931953e0
 RHS absp_2_409 2.0943951023931953e0
 RHS absm_2_409 -2.0943951023931953e0
 RHS absp_2_410 2.0943951023931953e0
 RHS absm_2_410 -2.0943951023931953e0
 RHS absp_2_411 2.0943951023931953e0
 RHS absm_2_411 -2.0943951023931953e0
 RHS absp_2_412 2.0943951023931953e0
 RHS absm_2_412 -2.0943951023931953e0
 RHS absp_2_413 2.0943951023931953e0
 RHS absm_2_413 -2.0943951023931953e0
 RHS absp_2_414 2.0943951023931953e0
 RHS absm_2_414 -2.0943951023931953e0
 RHS absp_2_415 2.0943951023931953e0
 RHS absm_2_415 -2.0943951023931953e0
 RHS absp_2_416 2.0943951023931953e0
 RHS absm_2_416 -2.0943951023931953e0
 RHS absp_2_417 2.0943951023931953e0
 RHS absm_2_417 -2.0943951023931953e0
 RHS absp_2_418 2.0943951023931953e0
 RHS absm_2_418 -2.0943951023931953e0
 RHS absp_2_419 2.0943951023931953e0
 RHS absm_2_419 -2.0943951023931953e0
 RHS absp_2_420 2.0943951023931953e0
 RHS absm_2_420 -2.0943951023931953e0
 RHS absp_2_421 2.0943951023931953e0
 RHS absm_2_421 -2.0943951023931953e0
 RHS absp_2_422 2.0943951023931953e0
 RHS absm_2_422 -2.0943951023931953e0
 RHS absp_2_423 2.0943951023931953e0
 RHS absm_2_423 -2.0943951023931953e0
 RHS absp_2_424 2.0943951023931953e0
 RHS absm_2_424 -2.0943951023931953e0
 RHS absp_2_425 2.0943951023931953e0
 RHS absm_2_425 -2.0943951023931953e0
 RHS absp_2_426 2.0943951023931953e0
 RHS absm_2_426 -2.0943951023931953e0
 RHS absp_2_427 2.0943951023931953e0
 RHS absm_2_427 -2.0943951023931953e0
 RHS absp_2_428 2.0943951023931953e0
 RHS absm_2_428 -2.0943951023931953e0
 RHS absp_2_429 2.0943951023931953e0
 RHS absm_2_429 -2.0943951023931953e0
 RHS absp_2_430 2.0943951023931953e0
 RHS absm_2_430 -2.0943951023931953e0
 RHS absp_2_431 2.0943951023931953e0
 RHS absm_2_431 -2.0943951023931953e0
 RHS absp_2_432 2.0943951023931953e0
 RHS absm_2_432 -2.0943951023931953e0
 RHS absp_2_433 2.0943951023931953e0
 RHS absm_2_433 -2.0943951023931953e0
 RHS absp_2_434 2.0943951023931953e0
 RHS absm_2_434 -2.0943951023931953e0
 RHS absp_2_435 2.0943951023931953e0
 RHS absm_2_435 -2.0943951023931953e0
 RHS absp_2_436 2.0943951023931953e0
 RHS absm_2_436 -2.0943951023931953e0
 RHS absp_2_437 2.0943951023931953e0
 RHS absm_2_437 -2.0943951023931953e0
 RHS absp_2_438 2.0943951023931953e0
 RHS absm_2_438 -2.0943951023931953e0
 RHS absp_2_439 2.0943951023931953e0
 RHS absm_2_439 -2.0943951023931953e0
 RHS absp_2_440 2.0943951023931953e0
 RHS absm_2_440 -2.0943951023931953e0
 RHS absp_2_441 2.0943951023931953e0
 RHS absm_2_441 -2.0943951023931953e0
 RHS absp_2_442 2.0943951023931953e0
 RHS absm_2_442 -2.0943951023931953e0
 RHS absp_2_443 2.0943951023931953e0
 RHS absm_2_443 -2.0943951023931953e0
 RHS absp_2_444 2.0943951023931953e0
 RHS absm_2_444 -2.0943951023931953e0
 RHS absp_2_445 2.0943951023931953e0
 RHS absm_2_445 -2.0943951023931953e0
 RHS absp_2_446 2.0943951023931953e0
 RHS absm_2_446 -2.0943951023931953e0
 RHS absp_2_447 2.0943951023931953e0
 RHS absm_2_447 -2.0943951023931953e0
 RHS absp_2_448 2.0943951023931953e0
 RHS absm_2_448 -2.0943951023931953e0
 RHS absp_2_449 2.0943951023931953e0
 RHS absm_2_449 -2.0943951023931953e0
 RHS absp_2_450 2.0943951023931953e0
 RHS absm_2_450 -2.0943951023931953e0
 RHS absp_2_451 2.0943951023931953e0
 RHS absm_2_451 -2.0943951023931953e0
 RHS absp_2_452 2.0943951023931953e0
 RHS absm_2_452 -2.0943951023931953e0
 RHS absp_2_453 2.0943951023931953e0
 RHS absm_2_453 -2.0943951023931953e0
 RHS absp_2_454 2.0943951023931953e0
 RHS absm_2_454 -2.0943951023931953e0
 RHS absp_2_455 2.0943951023931953e0
 RHS absm_2_455 -2.0943951023931953e0
 RHS absp_2_456 2.0943951023931953e0
 RHS absm_2_456 -2.0943951023931953e0
 RHS absp_2_457 2.0943951023931953e0
 RHS absm_2_457 -2.0943951023931953e0
 RHS absp_2_458 2.0943951023931953e0
 RHS absm_2_458 -2.0943951023931953e0
 RHS absp_2_459 2.0943951023931953e0
 RHS absm_2_459 -2.0943951023931953e0
 RHS absp_2_460 2.0943951023931953e0
 RHS absm_2_460 -2.0943951023931953e0
 RHS absp_2_461 2.0943951023931953e0
 RHS absm_2_461 -2.0943951023931953e0
 RHS absp_2_462 2.0943951023931953e0
 RHS absm_2_462 -2.0943951023931953e0
 RHS absp_2_463 2.0943951023931953e0
 RHS absm_2_463 -2.0943951023931953e0
 RHS absp_2_464 2.0943951023931953e0
 RHS absm_2_464 -2.0943951023931953e0
 RHS absp_2_465 2.0943951023931953e0
 RHS absm_2_465 -2.0943951023931953e0
 RHS absp_2_466 2.0943951023931953e0
 RHS absm_2_466 -2.0943951023931953e0
 RHS absp_2_467 2.0943951023931953e0
 RHS absm_2_467 -2.0943951023931953e0
 RHS absp_2_468 2.0943951023931953e0
 RHS absm_2_468 -2.0943951023931953e0
 RHS absp_2_469 2.0943951023931953e0
 RHS absm_2_469 -2.0943951023931953e0
 RHS absp_2_470 2.0943951023931953e0
 RHS absm_2_470 -2.0943951023931953e0
 RHS absp_2_471 2.0943951023931953e0
 RHS absm_2_471 -2.0943951023931953e0
 RHS absp_2_472 2.0943951023931953e0
 RHS absm_2_472 -2.0943951023931953e0
 RHS absp_2_473 2.0943951023931953e0
 RHS absm_2_473 -2.0943951023931953e0
 RHS absp_2_474 2.0943951023931953e0
 RHS absm_2_474 -2.0943951023931953e0
 RHS absp_2_475 2.0943951023931953e0
 RHS absm_2_475 -2.0943951023931953e0
 RHS absp_2_476 2.0943951023931953e0
 RHS absm_2_476 -2.0943951023931953e0
 RHS absp_2_477 2.0943951023931953e0
 RHS absm_2_477 -2.0943951023931953e0
 RHS absp_2_478 2.0943951023931953e0
 RHS absm_2_478 -2.0943951023931953e0
 RHS absp_2_479 2.0943951023931953e0
 RHS absm_2_479 -2.0943951023931953e0
 RHS absp_2_480 2.0943951023931953e0
 RHS absm_2_480 -2.0943951023931953e0
 RHS absp_2_481 2.0943951023931953e0
 RHS absm_2_481 -2.0943951023931953e0
 RHS absp_2_482 2.0943951023931953e0
 RHS absm_2_482 -2.0943951023931953e0
 RHS absp_2_483 2.0943951023931953e0
 RHS absm_2_483 -2.0943951023931953e0
 RHS absp_2_484 2.0943951023931953e0
 RHS absm_2_484 -2.0943951023931953e0
 RHS absp_2_485 2.0943951023931953e0
 RHS absm_2_485 -2.0943951023931953e0
 RHS absp_2_486 2.0943951023931953e0
 RHS absm_2_486 -2.0943951023931953e0
 RHS absp_2_487 2.0943951023931953e0
 RHS absm_2_487 -2.0943951023931953e0
 RHS absp_2_488 2.0943951023931953e0
 RHS absm_2_488 -2.0943951023931953e0
 RHS absp_2_489 2.0943951023931953e0
 RHS absm_2_489 -2.0943951023931953e0
 RHS absp_2_490 2.0943951023931953e0
 RHS absm_2_490 -2.0943951023931953e0
 RHS absp_2_491 2.0943951023931953e0
 RHS absm_2_491 -2.0943951023931953e0
 RHS absp_2_492 2.0943951023931953e0
 RHS absm_2_492 -2.0943951023931953e0
 RHS absp_2_493 2.0943951023931953e0
 RHS absm_2_493 -2.0943951023931953e0
 RHS absp_2_494 2.0943951023931953e0
 RHS absm_2_494 -2.0943951023931953e0
 RHS absp_2_495 2.0943951023931953e0
 RHS absm_2_495 -2.0943951023931953e0
 RHS absp_2_496 2.0943951023931953e0
 RHS absm_2_496 -2.0943951023931953e0
 RHS absp_2_497 2.0943951023931953e0
 RHS absm_2_497 -2.0943951023931953e0
 RHS absp_2_498 2.0943951023931953e0
 RHS absm_2_498 -2.0943951023931953e0
 RHS absp_2_499 2.0943951023931953e0
 RHS absm_2_499 -2.0943951023931953e0
 RHS absp_2_500 2.0943951023931953e0
 RHS absm_2_500 -2.0943951023931953e0
 RHS absp_2_501 2.0943951023931953e0
 RHS absm_2_501 -2.0943951023931953e0
 RHS absp_2_502 2.0943951023931953e0
 RHS absm_2_502 -2.0943951023931953e0
 RHS absp_2_503 2.0943951023931953e0
 RHS absm_2_503 -2.0943951023931953e0
 RHS absp_2_504 2.0943951023931953e0
 RHS absm_2_504 -2.0943951023931953e0
 RHS absp_2_505 2.0943951023931953e0
 RHS absm_2_505 -2.0943951023931953e0
 RHS absp_2_506 2.0943951023931953e0
 RHS absm_2_506 -2.0943951023931953e0
 RHS absp_2_507 2.0943951023931953e0
 RHS absm_2_507 -2.0943951023931953e0
 RHS absp_2_508 2.0943951023931953e0
 RHS absm_2_508 -2.0943951023931953e0
 RHS absp_2_509 2.0943951023931953e0
 RHS absm_2_509 -2.0943951023931953e0
 RHS absp_2_510 2.0943951023931953e0
 RHS absm_2_510 -2.0943951023931953e0
 RHS absp_2_511 2.0943951023931953e0
 RHS absm_2_511 -2.0943951023931953e0
 RHS absp_2_512 2.0943951023931953e0
 RHS absm_2_512 -2.0943951023931953e0
 RHS absp_2_513 2.0943951023931953e0
 RHS absm_2_513 -2.0943951023931953e0
 RHS absp_2_514 2.0943951023931953e0
 RHS absm_2_514 -2.0943951023931953e0
 RHS absp_2_515 2.0943951023931953e0
 RHS absm_2_515 -2.0943951023931953e0
 RHS absp_2_516 2.0943951023931953e0
 RHS absm_2_516 -2.0943951023931953e0
 RHS absp_2_517 2.0943951023931953e0
 RHS absm_2_517 -2.0943951023931953e0
 RHS absp_2_518 2.0943951023931953e0
 RHS absm_2_518 -2.0943951023931953e0
 RHS absp_2_519 2.0943951023931953e0
 RHS absm_2_519 -2.0943951023931953e0
 RHS absp_2_520 2.0943951023931953e0
 RHS absm_2_520 -2.0943951023931953e0
 RHS absp_2_521 2.0943951023931953e0
 RHS absm_2_521 -2.0943951023931953e0
 RHS absp_2_522 2.0943951023931953e0
 RHS absm_2_522 -2.0943951023931953e0
 RHS absp_2_523 2.0943951023931953e0
 RHS absm_2_523 -2.0943951023931953e0
 RHS absp_2_524 2.0943951023931953e0
 RHS absm_2_524 -2.0943951023931953e0
 RHS absp_2_525 2.0943951023931953e0
 RHS absm_2_525 -2.0943951023931953e0
 RHS absp_2_526 2.0943951023931953e0
 RHS absm_2_526 -2.0943951023931953e0
 RHS absp_2_527 2.0943951023931953e0
 RHS absm_2_527 -2.0943951023931953e0
 RHS absp_2_528 2.0943951023931953e0
 RHS absm_2_528 -2.0943951023931953e0
 RHS absp_2_529 2.0943951023931953e0
 RHS absm_2_529 -2.0943951023931953e0
 RHS absp_2_530 2.0943951023931953e0
 RHS absm_2_530 -2.0943951023931953e0
 RHS absp_2_531 2.0943951023931953e0
 RHS absm_2_531 -2.0943951023931953e0
 RHS absp_2_532 2.0943951023931953e0
 RHS absm_2_532 -2.0943951023931953e0
 RHS absp_2_533 2.0943951023931953e0
 RHS absm_2_533 -2.0943951023931953e0
 RHS absp_2_534 2.0943951023931953e0
 RHS absm_2_534 -2.0943951023931953e0
 RHS absp_2_535 2.0943951023931953e0
 RHS absm_2_535 -2.0943951023931953e0
 RHS absp_2_536 2.0943951023931953e0
 RHS absm_2_536 -2.0943951023931953e0
 RHS absp_2_537 2.0943951023931953e0
 RHS absm_2_537 -2.0943951023931953e0
 RHS absp_2_538 2.0943951023931953e0
 RHS absm_2_538 -2.0943951023931953e0
 RHS absp_2_539 2.0943951023931953e0
 RHS absm_2_539 -2.0943951023931953e0
 RHS absp_2_540 2.0943951023931953e0
 RHS absm_2_540 -2.0943951023931953e0
 RHS absp_2_541 2.0943951023931953e0
 RHS absm_2_541 -2.0943951023931953e0
 RHS absp_2_542 2.0943951023931953e0
 RHS absm_2_542 -2.0943951023931953e0
 RHS absp_2_543 2.0943951023931953e0
 RHS absm_2_543 -2.0943951023931953e0
 RHS absp_2_544 2.0943951023931953e0
 RHS absm_2_544 -2.0943951023931953e0
 RHS absp_2_545 2.0943951023931953e0
 RHS absm_2_545 -2.0943951023931953e0
 RHS absp_2_546 2.0943951023931953e0
 RHS absm_2_546 -2.0943951023931953e0
 RHS absp_2_547 2.0943951023931953e0
 RHS absm_2_547 -2.0943951023931953e0
 RHS absp_2_548 2.0943951023931953e0
 RHS absm_2_548 -2.0943951023931953e0
 RHS absp_2_549 2.0943951023931953e0
 RHS absm_2_549 -2.0943951023931953e0
 RHS absp_2_550 2.0943951023931953e0
 RHS absm_2_550 -2.0943951023931953e0
 RHS absp_2_551 2.0943951023931953e0
 RHS absm_2_551 -2.0943951023931953e0
 RHS absp_2_552 2.0943951023931953e0
 RHS absm_2_552 -2.0943951023931953e0
 RHS absp_2_553 2.0943951023931953e0
 RHS absm_2_553 -2.0943951023931953e0
 RHS absp_2_554 2.0943951023931953e0
 RHS absm_2_554 -2.0943951023931953e0
 RHS absp_2_555 2.0943951023931953e0
 RHS absm_2_555 -2.0943951023931953e0
 RHS absp_2_556 2.0943951023931953e0
 RHS absm_2_556 -2.0943951023931953e0
 RHS absp_2_557 2.0943951023931953e0
 RHS absm_2_557 -2.0943951023931953e0
 RHS absp_2_558 2.0943951023931953e0
 RHS absm_2_558 -2.0943951023931953e0
 RHS absp_2_559 2.0943951023931953e0
 RHS absm_2_559 -2.0943951023931953e0
 RHS absp_2_560 2.0943951023931953e0
 RHS absm_2_560 -2.0943951023931953e0
 RHS absp_2_561 2.0943951023931953e0
 RHS absm_2_561 -2.0943951023931953e0
 RHS absp_2_562 2.0943951023931953e0
 RHS absm_2_562 -2.0943951023931953e0
 RHS absp_2_563 2.0943951023931953e0
 RHS absm_2_563 -2.0943951023931953e0
 RHS absp_2_564 2.0943951023931953e0
 RHS absm_2_564 -2.0943951023931953e0
 RHS absp_2_565 2.0943951023931953e0
 RHS absm_2_565 -2.0943951023931953e0
 RHS absp_2_566 2.0943951023931953e0
 RHS absm_2_566 -2.0943951023931953e0
 RHS absp_2_567 2.0943951023931953e0
 RHS absm_2_567 -2.0943951023931953e0
 RHS absp_2_568 2.0943951023931953e0
 RHS absm_2_568 -2.0943951023931953e0
 RHS absp_2_569 2.0943951023931953e0
 RHS absm_2_569 -2.0943951023931953e0
 RHS absp_2_570 2.0943951023931953e0
 RHS absm_2_570 -2.0943951023931953e0
 RHS absp_2_571 2.0943951023931953e0
 RHS absm_2_571 -2.0943951023931953e0
 RHS absp_2_572 2.0943951023931953e0
 RHS absm_2_572 -2.0943951023931953e0
 RHS absp_2_573 2.0943951023931953e0
 RHS absm_2_573 -2.0943951023931953e0
 RHS absp_2_574 2.0943951023931953e0
 RHS absm_2_574 -2.0943951023931953e0
 RHS absp_2_575 2.0943951023931953e0
 RHS absm_2_575 -2.0943951023931953e0
 RHS absp_2_576 2.0943951023931953e0
 RHS absm_2_576 -2.0943951023931953e0
 RHS absp_2_577 2.0943951023931953e0
 RHS absm_2_577 -2.0943951023931953e0
 RHS absp_2_578 2.0943951023931953e0
 RHS absm_2_578 -2.0943951023931953e0
 RHS absp_2_579 2.0943951023931953e0
 RHS absm_2_579 -2.0943951023931953e0
 RHS absp_2_580 2.0943951023931953e0
 RHS absm_2_580 -2.0943951023931953e0
 RHS absp_2_581 2.0943951023931953e0
 RHS absm_2_581 -2.0943951023931953e0
 RHS absp_2_582 2.0943951023931953e0
 RHS absm_2_582 -2.0943951023931953e0
 RHS absp_2_583 2.0943951023931953e0
 RHS absm_2_583 -2.0943951023931953e0
 RHS absp_2_584 2.0943951023931953e0
 RHS absm_2_584 -2.0943951023931953e0
 RHS absp_2_585 2.0943951023931953e0
 RHS absm_2_585 -2.0943951023931953e0
 RHS absp_2_586 2.0943951023931953e0
 RHS absm_2_586 -2.0943951023931953e0
 RHS absp_2_587 2.0943951023931953e0
 RHS absm_2_587 -2.0943951023931953e0
 RHS absp_2_588 2.0943951023931953e0
 RHS absm_2_588 -2.0943951023931953e0
 RHS absp_2_589 2.0943951023931953e0
 RHS absm_2_589 -2.0943951023931953e0
 RHS absp_2_590 2.0943951023931953e0
 RHS absm_2_590 -2.0943951023931953e0
 RHS absp_2_591 2.0943951023931953e0
 RHS absm_2_591 -2.0943951023931953e0
 RHS absp_2_592 2.0943951023931953e0
 RHS absm_2_592 -2.0943951023931953e0
 RHS absp_2_593 2.0943951023931953e0
 RHS absm_2_593 -2.0943951023931953e0
 RHS absp_2_594 2.0943951023931953e0
 RHS absm_2_594 -2.0943951023931953e0
 RHS absp_2_595 2.0943951023931953e0
 RHS absm_2_595 -2.0943951023931953e0
 RHS absp_2_596 2.0943951023931953e0
 RHS absm_2_596 -2.0943951023931953e0
 RHS absp_2_597 2.0943951023931953e0
 RHS absm_2_597 -2.0943951023931953e0
 RHS absp_2_598 2.0943951023931953e0
 RHS absm_2_598 -2.0943951023931953e0
 RHS absp_2_599 2.0943951023931953e0
 RHS absm_2_599 -2.0943951023931953e0
 RHS absp_2_600 2.0943951023931953e0
 RHS absm_2_600 -2.0943951023931953e0
 RHS absp_2_601 2.0943951023931953e0
 RHS absm_2_601 -2.0943951023931953e0
 RHS absp_2_602 2.0943951023931953e0
 RHS absm_2_602 -2.0943951023931953e0
 RHS absp_2_603 2.0943951023931953e0
 RHS absm_2_603 -2.0943951023931953e0
 RHS absp_2_604 2.0943951023931953e0
 RHS absm_2_604 -2.0943951023931953e0
 RHS absp_2_605 2.0943951023931953e0
 RHS absm_2_605 -2.0943951023931953e0
 RHS absp_2_606 2.0943951023931953e0
 RHS absm_2_606 -2.0943951023931953e0
 RHS absp_2_607 2.0943951023931953e0
 RHS absm_2_607 -2.0943951023931953e0
 RHS absp_2_608 2.0943951023931953e0
 RHS absm_2_608 -2.0943951023931953e0
 RHS absp_2_609 2.0943951023931953e0
 RHS absm_2_609 -2.0943951023931953e0
 RHS absp_2_610 2.0943951023931953e0
 RHS absm_2_610 -2.0943951023931953e0
 RHS absp_2_611 2.0943951023931953e0
 RHS absm_2_611 -2.0943951023931953e0
 RHS absp_2_612 2.0943951023931953e0
 RHS absm_2_612 -2.0943951023931953e0
 RHS absp_2_613 2.0943951023931953e0
 RHS absm_2_613 -2.0943951023931953e0
 RHS absp_2_614 2.0943951023931953e0
 RHS absm_2_614 -2.0943951023931953e0
 RHS absp_2_615 2.0943951023931953e0
 RHS absm_2_615 -2.0943951023931953e0
 RHS absp_2_616 2.0943951023931953e0
 RHS absm_2_616 -2.0943951023931953e0
 RHS absp_2_617 2.0943951023931953e0
 RHS absm_2_617 -2.0943951023931953e0
 RHS absp_2_618 2.0943951023931953e0
 RHS absm_2_618 -2.0943951023931953e0
 RHS absp_2_619 2.0943951023931953e0
 RHS absm_2_619 -2.0943951023931953e0
 RHS absp_2_620 2.0943951023931953e0
 RHS absm_2_620 -2.0943951023931953e0
 RHS absp_2_621 2.0943951023931953e0
 RHS absm_2_621 -2.0943951023931953e0
 RHS absp_2_622 2.0943951023931953e0
 RHS absm_2_622 -2.0943951023931953e0
 RHS absp_2_623 2.0943951023931953e0
 RHS absm_2_623 -2.0943951023931953e0
 RHS absp_2_624 2.0943951023931953e0
 RHS absm_2_624 -2.0943951023931953e0
 RHS absp_2_625 2.0943951023931953e0
 RHS absm_2_625 -2.0943951023931953e0
 RHS absp_2_626 2.0943951023931953e0
 RHS absm_2_626 -2.0943951023931953e0
 RHS absp_2_627 2.0943951023931953e0
 RHS absm_2_627 -2.0943951023931953e0
 RHS absp_2_628 2.0943951023931953e0
 RHS absm_2_628 -2.0943951023931953e0
 RHS absp_2_629 2.0943951023931953e0
 RHS absm_2_629 -2.0943951023931953e0
 RHS absp_2_630 2.0943951023931953e0
 RHS absm_2_630 -2.0943951023931953e0
 RHS absp_2_631 2.0943951023931953e0
 RHS absm_2_631 -2.0943951023931953e0
 RHS absp_2_632 2.0943951023931953e0
 RHS absm_2_632 -2.0943951023931953e0
 RHS absp_2_633 2.0943951023931953e0
 RHS absm_2_633 -2.0943951023931953e0
 RHS absp_2_634 2.0943951023931953e0
 RHS absm_2_634 -2.0943951023931953e0
 RHS absp_2_635 2.0943951023931953e0
 RHS absm_2_635 -2.0943951023931953e0
 RHS absp_2_636 2.0943951023931953e0
 RHS absm_2_636 -2.0943951023931953e0
 RHS absp_2_637 2.0943951023931953e0
 RHS absm_2_637 -2.0943951023931953e0
 RHS absp_2_638 2.0943951023931953e0
 RHS absm_2_638 -2.0943951023931953e0
 RHS absp_2_639 2.0943951023931953e0
 RHS absm_2_639 -2.0943951023931953e0
 RHS absp_2_640 2.0943951023931953e0
 RHS absm_2_640 -2.0943951023931953e0
 RHS absp_2_641 2.0943951023931953e0
 RHS absm_2_641 -2.0943951023931953e0
 RHS absp_2_642 2.0943951023931953e0
 RHS absm_2_642 -2.0943951023931953e0
 RHS absp_2_643 2.0943951023931953e0
 RHS absm_2_643 -2.0943951023931953e0
 RHS absp_2_644 2.0943951023931953e0
 RHS absm_2_644 -2.0943951023931953e0
 RHS absp_2_645 2.0943951023931953e0
 RHS absm_2_645 -2.0943951023931953e0
 RHS absp_2_646 2.0943951023931953e0
 RHS absm_2_646 -2.0943951023931953e0
 RHS absp_2_647 2.0943951023931953e0
 RHS absm_2_647 -2.0943951023931953e0
 RHS absp_2_648 2.0943951023931953e0
 RHS absm_2_648 -2.0943951023931953e0
 RHS absp_2_649 2.0943951023931953e0
 RHS absm_2_649 -2.0943951023931953e0
 RHS absp_2_650 2.0943951023931953e0
 RHS absm_2_650 -2.0943951023931953e0
 RHS absp_2_651 2.0943951023931953e0
 RHS absm_2_651 -2.0943951023931953e0
 RHS absp_2_652 2.0943951023931953e0
 RHS absm_2_652 -2.0943951023931953e0
 RHS absp_2_653 2.0943951023931953e0
 RHS absm_2_653 -2.0943951023931953e0
 RHS absp_2_654 2.0943951023931953e0
 RHS absm_2_654 -2.0943951023931953e0
 RHS absp_2_655 2.0943951023931953e0
 RHS absm_2_655 -2.0943951023931953e0
 RHS absp_2_656 2.0943951023931953e0
 RHS absm_2_656 -2.0943951023931953e0
 RHS absp_2_657 2.0943951023931953e0
 RHS absm_2_657 -2.0943951023931953e0
 RHS absp_2_658 2.0943951023931953e0
 RHS absm_2_658 -2.0943951023931953e0
 RHS absp_2_659 2.0943951023931953e0
 RHS absm_2_659 -2.0943951023931953e0
 RHS absp_2_660 2.0943951023931953e0
 RHS absm_2_660 -2.0943951023931953e0
 RHS absp_2_661 2.0943951023931953e0
 RHS absm_2_661 -2.0943951023931953e0
 RHS absp_2_662 2.0943951023931953e0
 RHS absm_2_662 -2.0943951023931953e0
 RHS absp_2_663 2.0943951023931953e0
 RHS absm_2_663 -2.0943951023931953e0
 RHS absp_2_664 2.0943951023931953e0
 RHS absm_2_664 -2.0943951023931953e0
 RHS absp_2_665 2.0943951023931953e0
 RHS absm_2_665 -2.0943951023931953e0
 RHS absp_2_666 2.0943951023931953e0
 RHS absm_2_666 -2.0943951023931953e0
 RHS absp_2_667 2.0943951023931953e0
 RHS absm_2_667 -2.0943951023931953e0
 RHS absp_2_668 2.0943951023931953e0
 RHS absm_2_668 -2.0943951023931953e0
 RHS absp_2_669 2.0943951023931953e0
 RHS absm_2_669 -2.0943951023931953e0
 RHS absp_2_670 2.0943951023931953e0
 RHS absm_2_670 -2.0943951023931953e0
 RHS absp_2_671 2.0943951023931953e0
 RHS absm_2_671 -2.0943951023931953e0
 RHS absp_2_672 2.0943951023931953e0
 RHS absm_2_672 -2.0943951023931953e0
 RHS absp_2_673 2.0943951023931953e0
 RHS absm_2_673 -2.0943951023931953e0
 RHS absp_2_674 2.0943951023931953e0
 RHS absm_2_674 -2.0943951023931953e0
 RHS absp_2_675 2.0943951023931953e0
 RHS absm_2_675 -2.0943951023931953e0
 RHS absp_2_676 2.0943951023931953e0
 RHS absm_2_676 -2.0943951023931953e0
 RHS absp_2_677 2.0943951023931953e0
 RHS absm_2_677 -2.0943951023931953e0
 RHS absp_2_678 2.0943951023931953e0
 RHS absm_2_678 -2.0943951023931953e0
 RHS absp_2_679 2.0943951023931953e0
 RHS absm_2_679 -2.0943951023931953e0
 RHS absp_2_680 2.0943951023931953e0
 RHS absm_2_680 -2.0943951023931953e0
 RHS absp_2_681 2.0943951023931953e0
 RHS absm_2_681 -2.0943951023931953e0
 RHS absp_2_682 2.0943951023931953e0
 RHS absm_2_682 -2.0943951023931953e0
 RHS absp_2_683 2.0943951023931953e0
 RHS absm_2_683 -2.0943951023931953e0
 RHS absp_2_684 2.0943951023931953e0
 RHS absm_2_684 -2.0943951023931953e0
 RHS absp_2_685 2.0943951023931953e0
 RHS absm_2_685 -2.0943951023931953e0
 RHS absp_2_686 2.0943951023931953e0
 RHS absm_2_686 -2.0943951023931953e0
 RHS absp_2_687 2.0943951023931953e0
 RHS absm_2_687 -2.0943951023931953e0
 RHS absp_2_688 2.0943951023931953e0
 RHS absm_2_688 -2.0943951023931953e0
 RHS absp_2_689 2.0943951023931953e0
 RHS absm_2_689 -2.0943951023931953e0
 RHS absp_2_690 2.0943951023931953e0
 RHS absm_2_690 -2.0943951023931953e0
 RHS absp_2_691 2.0943951023931953e0
 RHS absm_2_691 -2.0943951023931953e0
 RHS absp_2_692 2.0943951023931953e0
 RHS absm_2_692 -2.0943951023931953e0
 RHS absp_2_693 2.0943951023931953e0
 RHS absm_2_693 -2.0943951023931953e0
 RHS absp_2_694 2.0943951023931953e0
 RHS absm_2_694 -2.0943951023931953e0
 RHS absp_2_695 2.0943951023931953e0
 RHS absm_2_695 -2.0943951023931953e0
 RHS absp_2_696 2.0943951023931953e0
 RHS absm_2_696 -2.0943951023931953e0
 RHS absp_2_697 2.0943951023931953e0
 RHS absm_2_697 -2.0943951023931953e0
 RHS absp_2_698 2.0943951023931953e0
 RHS absm_2_698 -2.0943951023931953e0
 RHS absp_2_699 2.0943951023931953e0
 RHS absm_2_699 -2.0943951023931953e0
 RHS absp_2_700 2.0943951023931953e0
 RHS absm_2_700 -2.0943951023931953e0
 RHS absp_3_2 -2.6179938779914944e0
 RHS absm_3_2 2.6179938779914944e0
 RHS absp_3_3 -2.6179938779914944e0
 RHS absm_3_3 2.6179938779914944e0
 RHS absp_3_4 -2.6179938779914944e0
 RHS absm_3_4 2.6179938779914944e0
 RHS absp_3_5 -2.6179938779914944e0
 RHS absm_3_5 2.6179938779914944e0
 RHS absp_3_6 -2.6179938779914944e0
 RHS absm_3_6 2.6179938779914944e0
 RHS absp_3_7 -2.6179938779914944e0
 RHS absm_3_7 2.6179938779914944e0
 RHS absp_3_8 -2.6179938779914944e0
 RHS absm_3_8 2.6179938779914944e0
 RHS absp_3_9 -2.6179938779914944e0
 RHS absm_3_9 2.6179938779914944e0
 RHS absp_3_10 -2.6179938779914944e0
 RHS absm_3_10 2.6179938779914944e0
 RHS absp_3_11 -2.6179938779914944e0
 RHS absm_3_11 2.6179938779914944e0
 RHS absp_3_12 -2.6179938779914944e0
 RHS absm_3_12 2.6179938779914944e0
 RHS absp_3_13 -2.6179938779914944e0
 RHS absm_3_13 2.6179938779914944e0
 RHS absp_3_14 -2.6179938779914944e0
 RHS absm_3_14 2.6179938779914944e0
 RHS absp_3_15 -2.6179938779914944e0
 RHS absm_3_15 2.6179938779914944e0
 RHS absp_3_16 -2.6179938779914944e0
 RHS absm_3_16 2.6179938779914944e0
 RHS absp_3_17 -2.6179938779914944e0
 RHS absm_3_17 2.6179938779914944e0
 RHS absp_3_18 -2.6179938779914944e0
 RHS absm_3_18 2.6179938779914944e0
 RHS absp_3_19 -2.6179938779914944e0
 RHS absm_3_19 2.6179938779914944e0
 RHS absp_3_20 -2.6179938779914944e0
 RHS absm_3_20 2.6179938779914944e0
 RHS absp_3_21 -2.6179938779914944e0
 RHS absm_3_21 2.6179938779914944e0
 RHS absp_3_22 -2.6179938779914944e0
 RHS absm_3_22 2.6179938779914944e0
 RHS absp_3_23 -2.6179938779914944e0
 RHS absm_3_23 2.6179938779914944e0
 RHS absp_3_24 -2.6179938779914944e0
 RHS absm_3_24 2.6179938779914944e0
 RHS absp_3_25 -2.6179938779914944e0
 RHS absm_3_25 2.6179938779914944e0
 RHS absp_3_26 -2.6179938779914944e0
 RHS absm_3_26 2.6179938779914944e0
 RHS absp_3_27 -2.6179938779914944e0
 RHS absm_3_27 2.6179938779914944e0
 RHS absp_3_28 -2.6179938779914944e0
 RHS absm_3_28 2.6179938779914944e0
 RHS absp_3_29 -2.6179938779914944e0
 RHS absm_3_29 2.6179938779914944e0
 RHS absp_3_30 -2.6179938779914944e0
 RHS absm_3_30 2.6179938779914944e0
 RHS absp_3_31 -2.6179938779914944e0
 RHS absm_3_31 2.6179938779914944e0
 RHS absp_3_32 -2.6179938779914944e0
 RHS absm_3_32 2.6179938779914944e0
 RHS absp_3_33 -2.6179938779914944e0
 RHS absm_3_33 2.6179938779914944e0
 RHS absp_3_34 -2.6179938779914944e0
 RHS absm_3_34 2.6179938779914944e0
 RHS absp_3_35 -2.6179938779914944e0
 RHS absm_3_35 2.6179938779914944e0
 RHS absp_3_36 -2.6179938779914944e0
 RHS absm_3_36 2.6179938779914944e0
 RHS absp_3_37 -2.6179938779914944e0
 RHS absm_3_37 2.6179938779914944e0
 RHS absp_3_38 -2.6179938779914944e0
 RHS absm_3_38 2.6179938779914944e0
 RHS absp_3_39 -2.6179938779914944e0
 RHS absm_3_39 2.6179938779914944e0
 RHS absp_3_40 -2.6179938779914944e0
 RHS absm_3_40 2.6179938779914944e0
 RHS absp_3_41 -2.6179938779914944e0
 RHS absm_3_41 2.6179938779914944e0
 RHS absp_3_42 -2.6179938779914944e0
 RHS absm_3_42 2.6179938779914944e0
 RHS absp_3_43 -2.6179938779914944e0
 RHS absm_3_43 2.6179938779914944e0
 RHS absp_3_44 -2.6179938779914944e0
 RHS absm_3_44 2.6179938779914944e0
 RHS absp_3_45 -2.6179938779914944e0
 RHS absm_3_45 2.6179938779914944e0
 RHS absp_3_46 -2.6179938779914944e0
 RHS absm_3_46 2.6179938779914944e0
 RHS absp_3_47 -2.6179938779914944e0
 RHS absm_3_47 2.6179938779914944e0
 RHS absp_3_48 -2.6179938779914944e0
 RHS absm_3_48 2.6179938779914944e0
 RHS absp_3_49 -2.6179938779914944e0
 RHS absm_3_49 2.6179938779914944e0
 RHS absp_3_50 -2.6179938779914944e0
 RHS absm_3_50 2.6179938779914944e0
 RHS absp_3_51 -2.6179938779914944e0
 RHS absm_3_51 2.6179938779914944e0
 RHS absp_3_52 -2.6179938779914944e0
 RHS absm_3_52 2.6179938779914944e0
 RHS absp_3_53 -2.6179938779914944e0
 RHS absm_3_53 2.6179938779914944e0
 RHS absp_3_54 -2.6179938779914944e0
 RHS absm_3_54 2.6179938779914944e0
 RHS absp_3_55 -2.6179938779914944e0
 RHS absm_3_55 2.6179938779914944e0
 RHS absp_3_56 -2.6179938779914944e0
 RHS absm_3_56 2.6179938779914944e0
 RHS absp_3_57 -2.6179938779914944e0
 RHS absm_3_57 2.6179938779914944e0
 RHS absp_3_58 -2.6179938779914944e0
 RHS absm_3_58 2.6179938779914944e0
 RHS absp_3_59 -2.6179938779914944e0
 RHS absm_3_59 2.6179938779914944e0
 RHS absp_3_60 -2.6179938779914944e0
 RHS absm_3_60 2.6179938779914944e0
 RHS absp_3_61 -2.6179938779914944e0
 RHS absm_3_61 2.6179938779914944e0
 RHS absp_3_62 -2.6179938779914944e0
 RHS absm_3_62 2.6179938779914944e0
 RHS absp_3_63 -2.6179938779914944e0
 RHS absm_3_63 2.6179938779914944e0
 RHS absp_3_64 -2.6179938779914944e0
 RHS absm_3_64 2.6179938779914944e0
 RHS absp_3_65 -2.6179938779914944e0
 RHS absm_3_65 2.6179938779914944e0
 RHS absp_3_66 -2.6179938779914944e0
 RHS absm_3_66 2.6179938779914944e0
 RHS absp_3_67 -2.6179938779914944e0
 RHS absm_3_67 2.6179938779914944e0
 RHS absp_3_68 -2.6179938779914944e0
 RHS absm_3_68 2.6179938779914944e0
 RHS absp_3_69 -2.6179938779914944e0
 RHS absm_3_69 2.6179938779914944e0
 RHS absp_3_70 -2.6179938779914944e0
 RHS absm_3_70 2.6179938779914944e0
 RHS absp_3_71 -2.6179938779914944e0
 RHS absm_3_71 2.6179938779914944e0
 RHS absp_3_72 -2.6179938779914944e0
 RHS absm_3_72 2.6179938779914944e0
 RHS absp_3_73 -2.6179938779914944e0
 RHS absm_3_73 2.6179938779914944e0
 RHS absp_3_74 -2.6179938779914944e0
 RHS absm_3_74 2.6179938779914944e0
 RHS absp_3_75 -2.6179938779914944e0
 RHS absm_3_75 2.6179938779914944e0
 RHS absp_3_76 -2.6179938779914944e0
 RHS absm_3_76 2.6179938779914944e0
 RHS absp_3_77 -2.6179938779914944e0
 RHS absm_3_77 2.6179938779914944e0
 RHS absp_3_78 -2.6179938779914944e0
 RHS absm_3_78 2.6179938779914944e0
 RHS absp_3_79 -2.6179938779914944e0
 RHS absm_3_79 2.6179938779914944e0
 RHS absp_3_80 -2.6179938779914944e0
 RHS absm_3_80 2.6179938779914944e0
 RHS absp_3_81 -2.6179938779914944e0
 RHS absm_3_81 2.6179938779914944e0
 RHS absp_3_82 -2.6179938779914944e0
 RHS absm_3_82 2.6179938779914944e0
 RHS absp_3_83 -2.6179938779914944e0
 RHS absm_3_83 2.6179938779914944e0
 RHS absp_3_84 -2.6179938779914944e0
 RHS absm_3_84 2.6179938779914944e0
 RHS absp_3_85 -2.6179938779914944e0
 RHS absm_3_85 2.6179938779914944e0
 RHS absp_3_86 -2.6179938779914944e0
 RHS absm_3_86 2.6179938779914944e0
 RHS absp_3_87 -2.6179938779914944e0
 RHS absm_3_87 2.6179938779914944e0
 RHS absp_3_88 -2.6179938779914944e0
 RHS absm_3_88 2.6179938779914944e0
 RHS absp_3_89 -2.6179938779914944e0
 RHS absm_3_89 2.6179938779914944e0
 RHS absp_3_90 -2.6179938779914944e0
 RHS absm_3_90 2.6179938779914944e0
 RHS absp_3_91 -2.6179938779914944e0
 RHS absm_3_91 2.6179938779914944e0
 RHS absp_3_92 -2.6179938779914944e0
 RHS absm_3_92 2.6179938779914944e0
 RHS absp_3_93 -2.6179938779914944e0
 RHS absm_3_93 2.6179938779914944e0
 RHS absp_3_94 -2.6179938779914944e0
 RHS absm_3_94 2.6179938779914944e0
 RHS absp_3_95 -2.6179938779914944e0
 RHS absm_3_95 2.6179938779914944e0
 RHS absp_3_96 -2.6179938779914944e0
 RHS absm_3_96 2.6179938779914944e0
 RHS absp_3_97 -2.6179938779914944e0
 RHS absm_3_97 2.6179938779914944e0
 RHS absp_3_98 -2.6179938779914944e0
 RHS absm_3_98 2.6179938779914944e0
 RHS absp_3_99 -2.6179938779914944e0
 RHS absm_3_99 2.6179938779914944e0
 RHS absp_3_100 -2.6179938779914944e0
 RHS absm_3_100 2.6179938779914944e0
 RHS absp_3_101 -2.6179938779914944e0
 RHS absm_3_101 2.6179938779914944e0
 RHS absp_3_102 -2.6179938779914944e0
 RHS absm_3_102 2.6179938779914944e0
 RHS absp_3_103 -2.6179938779914944e0
 RHS absm_3_103 2.6179938779914944e0
 RHS absp_3_104 -2.6179938779914944e0
 RHS absm_3_104 2.6179938779914944e0
 RHS absp_3_105 -2.6179938779914944e0
 RHS absm_3_105 2.6179938779914944e0
 RHS absp_3_106 -2.6179938779914944e0
 RHS absm_3_106 2.6179938779914944e0
 RHS absp_3_107 -2.6179938779914944e0
 RHS absm_3_107 2.6179938779914944e0
 RHS absp_3_108 -2.6179938779914944e0
 RHS absm_3_108 2.6179938779914944e0
 RHS absp_3_109 -2.6179938779914944e0
 RHS absm_3_109 2.6179938779914944e0
 RHS absp_3_110 -2.6179938779914944e0
 RHS absm_3_110 2.6179938779914944e0
 RHS absp_3_111 -2.6179938779914944e0
 RHS absm_3_111 2.6179938779914944e0
 RHS absp_3_112 -2.6179938779914944e0
 RHS absm_3_112 2.6179938779914944e0
 RHS absp_3_113 -2.6179938779914944e0
 RHS absm_3_113 2.6179938779914944e0
 RHS absp_3_114 -2.6179938779914944e0
 RHS absm_3_114 2.6179938779914944e0
 RHS absp_3_115 -2.6179938779914944e0
 RHS absm_3_115 2.6179938779914944e0
 RHS absp_3_116 -2.6179938779914944e0
 RHS absm_3_116 2.6179938779914944e0
 RHS absp_3_117 -2.6179938779914944e0
 RHS absm_3_117 2.6179938779914944e0
 RHS absp_3_118 -2.6179938779914944e0
 RHS absm_3_118 2.6179938779914944e0
 RHS absp_3_119 -2.6179938779914944e0
 RHS absm_3_119 2.6179938779914944e0
 RHS absp_3_120 -2.6179938779914944e0
 RHS absm_3_120 2.6179938779914944e0
 RHS absp_3_121 -2.6179938779914944e0
 RHS absm_3_121 2.6179938779914944e0
 RHS absp_3_122 -2.6179938779914944e0
 RHS absm_3_122 2.6179938779914944e0
 RHS absp_3_123 -2.6179938779914944e0
 RHS absm_3_123 2.6179938779914944e0
 RHS absp_3_124 -2.6179938779914944e0
 RHS absm_3_124 2.6179938779914944e0
 RHS absp_3_125 -2.6179938779914944e0
 RHS absm_3_125 2.6179938779914944e0
 RHS absp_3_126 -2.6179938779914944e0
 RHS absm_3_126 2.6179938779914944e0
 RHS absp_3_127 -2.6179938779914944e0
 RHS absm_3_127 2.6179938779914944e0
 RHS absp_3_128 -2.6179938779914944e0
 RHS absm_3_128 2.6179938779914944e0
 RHS absp_3_129 -2.6179938779914944e0
 RHS absm_3_129 2.6179938779914944e0
 RHS absp_3_130 -2.6179938779914944e0
 RHS absm_3_130 2.6179938779914944e0
 RHS absp_3_131 -2.6179938779914944e0
 RHS absm_3_131 2.6179938779914944e0
 RHS absp_3_132 -2.6179938779914944e0
 RHS absm_3_132 2.6179938779914944e0
 RHS absp_3_133 -2.6179938779914944e0
 RHS absm_3_133 2.6179938779914944e0
 RHS absp_3_134 -2.6179938779914944e0
 RHS absm_3_134 2.6179938779914944e0
 RHS absp_3_135 -2.6179938779914944e0
 RHS absm_3_135 2.6179938779914944e0
 RHS absp_3_136 -2.6179938779914944e0
 RHS absm_3_136 2.6179938779914944e0
 RHS absp_3_137 -2.6179938779914944e0
 RHS absm_3_137 2.6179938779914944e0
 RHS absp_3_138 -2.6179938779914944e0
 RHS absm_3_138 2.6179938779914944e0
 RHS absp_3_139 -2.6179938779914944e0
 RHS absm_3_139 2.6179938779914944e0
 RHS absp_3_140 -2.6179938779914944e0
 RHS absm_3_140 2.6179938779914944e0
 RHS absp_3_141 -2.6179938779914944e0
 RHS absm_3_141 2.6179938779914944e0
 RHS absp_3_142 -2.6179938779914944e0
 RHS absm_3_142 2.6179938779914944e0
 RHS absp_3_143 -2.6179938779914944e0
 RHS absm_3_143 2.6179938779914944e0
 RHS absp_3_144 -2.6179938779914944e0
 RHS absm_3_144 2.6179938779914944e0
 RHS absp_3_145 -2.6179938779914944e0
 RHS absm_3_145 2.6179938779914944e0
 RHS absp_3_146 -2.6179938779914944e0
 RHS absm_3_146 2.6179938779914944e0
 RHS absp_3_147 -2.6179938779914944e0
 RHS absm_3_147 2.6179938779914944e0
 RHS absp_3_148 -2.6179938779914944e0
 RHS absm_3_148 2.6179938779914944e0
 RHS absp_3_149 -2.6179938779914944e0
 RHS absm_3_149 2.6179938779914944e0
 RHS absp_3_150 -2.6179938779914944e0
 RHS absm_3_150 2.6179938779914944e0
 RHS absp_3_151 -2.6179938779914944e0
 RHS absm_3_151 2.6179938779914944e0
 RHS absp_3_152 -2.6179938779914944e0
 RHS absm_3_152 2.6179938779914944e0
 RHS absp_3_153 -2.6179938779914944e0
 RHS absm_3_153 2.6179938779914944e0
 RHS absp_3_154 -2.6179938779914944e0
 RHS absm_3_154 2.6179938779914944e0
 RHS absp_3_155 -2.6179938779914944e0
 RHS absm_3_155 2.6179938779914944e0
 RHS absp_3_156 -2.6179938779914944e0
 RHS absm_3_156 2.6179938779914944e0
 RHS absp_3_157 -2.6179938779914944e0
 RHS absm_3_157 2.6179938779914944e0
 RHS absp_3_158 -2.6179938779914944e0
 RHS absm_3_158 2.6179938779914944e0
 RHS absp_3_159 -2.6179938779914944e0
 RHS absm_3_159 2.6179938779914944e0
 RHS absp_3_160 -2.6179938779914944e0
 RHS absm_3_160 2.6179938779914944e0
 RHS absp_3_161 -2.6179938779914944e0
 RHS absm_3_161 2.6179938779914944e0
 RHS absp_3_162 -2.6179938779914944e0
 RHS absm_3_162 2.6179938779914944e0
 RHS absp_3_163 -2.6179938779914944e0
 RHS absm_3_163 2.6179938779914944e0
 RHS absp_3_164 -2.6179938779914944e0
 RHS absm_3_164 2.6179938779914944e0
 RHS absp_3_165 -2.6179938779914944e0
 RHS absm_3_165 2.6179938779914944e0
 RHS absp_3_166 -2.6179938779914944e0
 RHS absm_3_166 2.6179938779914944e0
 RHS absp_3_167 -2.6179938779914944e0
 RHS absm_3_167 2.6179938779914944e0
 RHS absp_3_168 -2.6179938779914944e0
 RHS absm_3_168 2.6179938779914944e0
 RHS absp_3_169 -2.6179938779914944e0
 RHS absm_3_169 2.6179938779914944e0
 RHS absp_3_170 -2.6179938779914944e0
 RHS absm_3_170 2.6179938779914944e0
 RHS absp_3_171 -2.6179938779914944e0
 RHS absm_3_171 2.6179938779914944e0
 RHS absp_3_172 -2.6179938779914944e0
 RHS absm_3_172 2.6179938779914944e0
 RHS absp_3_173 -2.6179938779914944e0
 RHS absm_3_173 2.6179938779914944e0
 RHS absp_3_174 -2.6179938779914944e0
 RHS absm_3_174 2.6179938779914944e0
 RHS absp_3_175 -2.6179938779914944e0
 RHS absm_3_175 2.6179938779914944e0
 RHS absp_3_176 -2.6179938779914944e0
 RHS absm_3_176 2.6179938779914944e0
 RHS absp_3_177 -2.6179938779914944e0
 RHS absm_3_177 2.6179938779914944e0
 RHS absp_3_178 -2.6179938779914944e0
 RHS absm_3_178 2.6179938779914944e0
 RHS absp_3_179 -2.6179938779914944e0
 RHS absm_3_179 2.6179938779914944e0
 RHS absp_3_180 -2.6179938779914944e0
 RHS absm_3_180 2.6179938779914944e0
 RHS absp_3_181 -2.6179938779914944e0
 RHS absm_3_181 2.6179938779914944e0
 RHS absp_3_182 -2.6179938779914944e0
 RHS absm_3_182 2.6179938779914944e0
 RHS absp_3_183 -2.6179938779914944e0
 RHS absm_3_183 2.6179938779914944e0
 RHS absp_3_184 -2.6179938779914944e0
 RHS absm_3_184 2.6179938779914944e0
 RHS absp_3_185 -2.6179938779914944e0
 RHS absm_3_185 2.6179938779914944e0
 RHS absp_3_186 -2.6179938779914944e0
 RHS absm_3_186 2.6179938779914944e0
 RHS absp_3_187 -2.6179938779914944e0
 RHS absm_3_187 2.6179938779914944e0
 RHS absp_3_188 -2.6179938779914944e0
 RHS absm_3_188 2.6179938779914944e0
 RHS absp_3_189 -2.6179938779914944e0
 RHS absm_3_189 2.6179938779914944e0
 RHS absp_3_190 -2.6179938779914944e0
 RHS absm_3_190 2.6179938779914944e0
 RHS absp_3_191 -2.6179938779914944e0
 RHS absm_3_191 2.6179938779914944e0
 RHS absp_3_192 -2.6179938779914944e0
 RHS absm_3_192 2.6179938779914944e0
 RHS absp_3_193 -2.6179938779914944e0
 RHS absm_3_193 2.6179938779914944e0
 RHS absp_3_194 -2.6179938779914944e0
 RHS absm_3_194 2.6179938779914944e0
 RHS absp_3_195 -2.6179938779914944e0
 RHS absm_3_195 2.6179938779914944e0
 RHS absp_3_196 -2.6179938779914944e0
 RHS absm_3_196 2.6179938779914944e0
 RHS absp_3_197 -2.6179938779914944e0
 RHS absm_3_197 2.6179938779914944e0
 RHS absp_3_198 -2.6179938779914944e0
 RHS absm_3_198 2.6179938779914944e0
 RHS absp_3_199 -2.6179938779914944e0
 RHS absm_3_199 2.6179938779914944e0
 RHS absp_3_200 -2.6179938779914944e0
 RHS absm_3_200 2.6179938779914944e0
 RHS absp_3_201 -2.6179938779914944e0
 RHS absm_3_201 2.6179938779914944e0
 RHS absp_3_202 -2.6179938779914944e0
 RHS absm_3_202 2.6179938779914944e0
 RHS absp_3_203 -2.6179938779914944e0
 RHS absm_3_203 2.6179938779914944e0
 RHS absp_3_204 -2.6179938779914944e0
 RHS absm_3_204 2.6179938779914944e0
 RHS absp_3_205 -2.6179938779914944e0
 RHS absm_3_205 2.6179938779914944e0
 RHS absp_3_206 -2.6179938779914944e0
 RHS absm_3_206 2.6179938779914944e0
 RHS absp_3_207 -2.6179938779914944e0
 RHS absm_3_207 2.6179938779914944e0
 RHS absp_3_208 -2.6179938779914944e0
 RHS absm_3_208 2.6179938779914944e0
 RHS absp_3_209 -2.6179938779914944e0
 RHS absm_3_209 2.6179938779914944e0
 RHS absp_3_210 -2.6179938779914944e0
 RHS absm_3_210 2.6179938779914944e0
 RHS absp_3_211 -2.6179938779914944e0
 RHS absm_3_211 2.6179938779914944e0
 RHS absp_3_212 -2.6179938779914944e0
 RHS absm_3_212 2.6179938779914944e0
 RHS absp_3_213 -2.6179938779914944e0
 RHS absm_3_213 2.6179938779914944e0
 RHS absp_3_214 -2.6179938779914944e0
 RHS absm_3_214 2.6179938779914944e0
 RHS absp_3_215 -2.6179938779914944e0
 RHS absm_3_215 2.6179938779914944e0
 RHS absp_3_216 -2.6179938779914944e0
 RHS absm_3_216 2.6179938779914944e0
 RHS absp_3_217 -2.6179938779914944e0
 RHS absm_3_217 2.6179938779914944e0
 RHS absp_3_218 -2.6179938779914944e0
 RHS absm_3_218 2.6179938779914944e0
 RHS absp_3_219 -2.6179938779914944e0
 RHS absm_3_219 2.6179938779914944e0
 RHS absp_3_220 -2.6179938779914944e0
 RHS absm_3_220 2.6179938779914944e0
 RHS absp_3_221 -2.6179938779914944e0
 RHS absm_3_221 2.6179938779914944e0
 RHS absp_3_222 -2.6179938779914944e0
 RHS absm_3_222 2.6179938779914944e0
 RHS absp_3_223 -2.6179938779914944e0
 RHS absm_3_223 2.6179938779914944e0
 RHS absp_3_224 -2.6179938779914944e0
 RHS absm_3_224 2.6179938779914944e0
 RHS absp_3_225 -2.6179938779914944e0
 RHS absm_3_225 2.6179938779914944e0
 RHS absp_3_226 -2.6179938779914944e0
 RHS absm_3_226 2.6179938779914944e0
 RHS absp_3_227 -2.6179938779914944e0
 RHS absm_3_227 2.6179938779914944e0
 RHS absp_3_228 -2.6179938779914944e0
 RHS absm_3_228 2.6179938779914944e0
 RHS absp_3_229 -2.6179938779914944e0
 RHS absm_3_229 2.6179938779914944e0
 RHS absp_3_230 -2.6179938779914944e0
 RHS absm_3_230 2.6179938779914944e0
 RHS absp_3_231 -2.6179938779914944e0
 RHS absm_3_231 2.6179938779914944e0
 RHS absp_3_232 -2.6179938779914944e0
 RHS absm_3_232 2.6179938779914944e0
 RHS absp_3_233 -2.6179938779914944e0
 RHS absm_3_233 2.6179938779914944e0
 RHS absp_3_234 -2.6179938779914944e0
 RHS absm_3_234 2.6179938779914944e0
 RHS absp_3_235 -2.6179938779914944e0
 RHS absm_3_235 2.6179938779914944e0
 RHS absp_3_236 -2.6179938779914944e0
 RHS absm_3_236 2.6179938779914944e0
 RHS absp_3_237 -2.6179938779914944e0
 RHS absm_3_237 2.6179938779914944e0
 RHS absp_3_238 -2.6179938779914944e0
 RHS absm_3_238 2.6179938779914944e0
 RHS absp_3_239 -2.6179938779914944e0
 RHS absm_3_239 2.6179938779914944e0
 RHS absp_3_240 -2.6179938779914944e0
 RHS absm_3_240 2.6179938779914944e0
 RHS absp_3_241 -2.6179938779914944e0
 RHS absm_3_241 2.6179938779914944e0
 RHS absp_3_242 -2.6179938779914944e0
 RHS absm_3_242 2.6179938779914944e0
 RHS absp_3_243 -2.6179938779914944e0
 RHS absm_3_243 2.6179938779914944e0
 RHS absp_3_244 -2.6179938779914944e0
 RHS absm_3_244 2.6179938779914944e0
 RHS absp_3_245 -2.6179938779914944e0
 RHS absm_3_245 2.6179938779914944e0
 RHS absp_3_246 -2.6179938779914944e0
 RHS absm_3_246 2.6179938779914944e0
 RHS absp_3_247 -2.6179938779914944e0
 RHS absm_3_247 2.6179938779914944e0
 RHS absp_3_248 -2.6179938779914944e0
 RHS absm_3_248 2.6179938779914944e0
 RHS absp_3_249 -2.6179938779914944e0
 RHS absm_3_249 2.6179938779914944e0
 RHS absp_3_250 -2.6179938779914944e0
 RHS absm_3_250 2.6179938779914944e0
 RHS absp_3_251 -2.6179938779914944e0
 RHS absm_3_251 2.6179938779914944e0
 RHS absp_3_252 -2.6179938779914944e0
 RHS absm_3_252 2.6179938779914944e0
 RHS absp_3_253 -2.6179938779914944e0
 RHS absm_3_253 2.6179938779914944e0
 RHS absp_3_254 -2.6179938779914944e0
 RHS absm_3_254 2.6179938779914944e0
 RHS absp_3_255 -2.6179938779914944e0
 RHS absm_3_255 2.6179938779914944e0
 RHS absp_3_256 -2.6179938779914944e0
 RHS absm_3_256 2.6179938779914944e0
 RHS absp_3_257 -2.6179938779914944e0
 RHS absm_3_257 2.6179938779914944e0
 RHS absp_3_258 -2.6179938779914944e0
 RHS absm_3_258 2.6179938779914944e0
 RHS absp_3_259 -2.6179938779914944e0
 RHS absm_3_259 2.6179938779914944e0
 RHS absp_3_260 -2.6179938779914944e0
 RHS absm_3_260 2.6179938779914944e0
 RHS absp_3_261 -2.6179938779914944e0
 RHS absm_3_261 2.6179938779914944e0
 RHS absp_3_262 -2.6179938779914944e0
 RHS absm_3_262 2.6179938779914944e0
 RHS absp_3_263 -2.6179938779914944e0
 RHS absm_3_263 2.6179938779914944e0
 RHS absp_3_264 -2.6179938779914944e0
 RHS absm_3_264 2.6179938779914944e0
 RHS absp_3_265 -2.6179938779914944e0
 RHS absm_3_265 2.6179938779914944e0
 RHS absp_3_266 -2.6179938779914944e0
 RHS absm_3_266 2.6179938779914944e0
 RHS absp_3_267 -2.6179938779914944e0
 RHS absm_3_267 2.6179938779914944e0
 RHS absp_3_268 -2.6179938779914944e0
 RHS absm_3_268 2.6179938779914944e0
 RHS absp_3_269 -2.6179938779914944e0
 RHS absm_3_269 2.6179938779914944e0
 RHS absp_3_270 -2.6179938779914944e0
 RHS absm_3_270 2.6179938779914944e0
 RHS absp_3_271 -2.6179938779914944e0
 RHS absm_3_271 2.6179938779914944e0
 RHS absp_3_272 -2.6179938779914944e0
 RHS absm_3_272 2.6179938779914944e0
 RHS absp_3_273 -2.6179938779914944e0
 RHS absm_3_273 2.6179938779914944e0
 RHS absp_3_274 -2.6179938779914944e0
 RHS absm_3_274 2.6179938779914944e0
 RHS absp_3_275 -2.6179938779914944e0
 RHS absm_3_275 2.6179938779914944e0
 RHS absp_3_276 -2.6179938779914944e0
 RHS absm_3_276 2.6179938779914944e0
 RHS absp_3_277 -2.6179938779914944e0
 RHS absm_3_277 2.6179938779914944e0
 RHS absp_3_278 -2.6179938779914944e0
 RHS absm_3_278 2.6179938779914944e0
 RHS absp_3_279 -2.6179938779914944e0
 RHS absm_3_279 2.6179938779914944e0
 RHS absp_3_280 -2.6179938779914944e0
 RHS absm_3_280 2.6179938779914944e0
 RHS absp_3_281 -2.6179938779914944e0
 RHS absm_3_281 2.6179938779914944e0
 RHS absp_3_282 -2.6179938779914944e0
 RHS absm_3_282 2.6179938779914944e0
 RHS absp_3_283 -2.6179938779914944e0
 RHS absm_3_283 2.6179938779914944e0
 RHS absp_3_284 -2.6179938779914944e0
 RHS absm_3_284 2.6179938779914944e0
 RHS absp_3_285 -2.6179938779914944e0
 RHS absm_3_285 2.6179938779914944e0
 RHS absp_3_286 -2.6179938779914944e0
 RHS absm_3_286 2.6179938779914944e0
 RHS absp_3_287 -2.6179938779914944e0
 RHS absm_3_287 2.6179938779914944e0
 RHS absp_3_288 -2.6179938779914944e0
 RHS absm_3_288 2.6179938779914944e0
 RHS absp_3_289 -2.6179938779914944e0
 RHS absm_3_289 2.6179938779914944e0
 RHS absp_3_290 -2.6179938779914944e0
 RHS absm_3_290 2.6179938779914944e0
 RHS absp_3_291 -2.6179938779914944e0
 RHS absm_3_291 2.6179938779914944e0
 RHS absp_3_292 -2.6179938779914944e0
 RHS absm_3_292 2.6179938779914944e0
 RHS absp_3_293 -2.6179938779914944e0
 RHS absm_3_293 2.6179938779914944e0
 RHS absp_3_294 -2.6179938779914944e0
 RHS absm_3_294 2.6179938779914944e0
 RHS absp_3_295 -2.6179938779914944e0
 RHS absm_3_295 2.6179938779914944e0
 RHS absp_3_296 -2.6179938779914944e0
 RHS absm_3_296 2.6179938779914944e0
 RHS absp_3_297 -2.6179938779914944e0
 RHS absm_3_297 2.6179938779914944e0
 RHS absp_3_298 -2.6179938779914944e0
 RHS absm_3_298 2.6179938779914944e0
 RHS absp_3_299 -2.6179938779914944e0
 RHS absm_3_299 2.6179938779914944e0
 RHS absp_3_300 -2.6179938779914944e0
 RHS absm_3_300 2.6179938779914944e0
 RHS absp_3_301 -2.6179938779914944e0
 RHS absm_3_301 2.6179938779914944e0
 RHS absp_3_302 -2.6179938779914944e0
 RHS absm_3_302 2.6179938779914944e0
 RHS absp_3_303 -2.6179938779914944e0
 RHS absm_3_303 2.6179938779914944e0
 RHS absp_3_304 -2.6179938779914944e0
 RHS absm_3_304 2.6179938779914944e0
 RHS absp_3_305 -2.6179938779914944e0
 RHS absm_3_305 2.6179938779914944e0
 RHS absp_3_306 -2.6179938779914944e0
 RHS absm_3_306 2.6179938779914944e0
 RHS absp_3_307 -2.6179938779914944e0
 RHS absm_3_307 2.6179938779914944e0
 RHS absp_3_308 -2.6179938779914944e0
 RHS absm_3_308 2.6179938779914944e0
 RHS absp_3_309 -2.6179938779914944e0
 RHS absm_3_309 2.6179938779914944e0
 RHS absp_3_310 -2.6179938779914944e0
 RHS absm_3_310 2.6179938779914944e0
 RHS absp_3_311 -2.6179938779914944e0
 RHS absm_3_311 2.6179938779914944e0
 RHS absp_3_312 -2.6179938779914944e0
 RHS absm_3_312 2.6179938779914944e0
 RHS absp_3_313 -2.6179938779914944e0
 RHS absm_3_313 2.6179938779914944e0
 RHS absp_3_314 -2.6179938779914944e0
 RHS absm_3_314 2.6179938779914944e0
 RHS absp_3_315 -2.6179938779914944e0
 RHS absm_3_315 2.6179938779914944e0
 RHS absp_3_316 -2.6179938779914944e0
 RHS absm_3_316 2.6179938779914944e0
 RHS absp_3_317 -2.6179938779914944e0
 RHS absm_3_317 2.6179938779914944e0
 RHS absp_3_318 -2.6179938779914944e0
 RHS absm_3_318 2.6179938779914944e0
 RHS absp_3_319 -2.6179938779914944e0
 RHS absm_3_319 2.6179938779914944e0
 RHS absp_3_320 -2.6179938779914944e0
 RHS absm_3_320 2.6179938779914944e0
 RHS absp_3_321 -2.6179938779914944e0
 RHS absm_3_321 2.6179938779914944e0
 RHS absp_3_322 -2.6179938779914944e0
 RHS absm_3_322 2.6179938779914944e0
 RHS absp_3_323 -2.6179938779914944e0
 RHS absm_3_323 2.6179938779914944e0
 RHS absp_3_324 -2.6179938779914944e0
 RHS absm_3_324 2.6179938779914944e0
 RHS absp_3_325 -2.6179938779914944e0
 RHS absm_3_325 2.6179938779914944e0
 RHS absp_3_326 -2.6179938779914944e0
 RHS absm_3_326 2.6179938779914944e0
 RHS absp_3_327 -2.6179938779914944e0
 RHS absm_3_327 2.6179938779914944e0
 RHS absp_3_328 -2.6179938779914944e0
 RHS absm_3_328 2.6179938779914944e0
 RHS absp_3_329 -2.6179938779914944e0
 RHS absm_3_329 2.6179938779914944e0
 RHS absp_3_330 -2.6179938779914944e0
 RHS absm_3_330 2.6179938779914944e0
 RHS absp_3_331 -2.6179938779914944e0
 RHS absm_3_331 2.6179938779914944e0
 RHS absp_3_332 -2.6179938779914944e0
 RHS absm_3_332 2.6179938779914944e0
 RHS absp_3_333 -2.6179938779914944e0
 RHS absm_3_333 2.6179938779914944e0
 RHS absp_3_334 -2.6179938779914944e0
 RHS absm_3_334 2.6179938779914944e0
 RHS absp_3_335 -2.6179938779914944e0
 RHS absm_3_335 2.6179938779914944e0
 RHS absp_3_336 -2.6179938779914944e0
 RHS absm_3_336 2.6179938779914944e0
 RHS absp_3_337 -2.6179938779914944e0
 RHS absm_3_337 2.6179938779914944e0
 RHS absp_3_338 -2.6179938779914944e0
 RHS absm_3_338 2.6179938779914944e0
 RHS absp_3_339 -2.6179938779914944e0
 RHS absm_3_339 2.6179938779914944e0
 RHS absp_3_340 -2.6179938779914944e0
 RHS absm_3_340 2.6179938779914944e0
 RHS absp_3_341 -2.6179938779914944e0
 RHS absm_3_341 2.6179938779914944e0
 RHS absp_3_342 -2.6179938779914944e0
 RHS absm_3_342 2.6179938779914944e0
 RHS absp_3_343 -2.6179938779914944e0
 RHS absm_3_343 2.6179938779914944e0
 RHS absp_3_344 -2.6179938779914944e0
 RHS absm_3_344 2.6179938779914944e0
 RHS absp_3_345 -2.6179938779914944e0
 RHS absm_3_345 2.6179938779914944e0
 RHS absp_3_346 -2.6179938779914944e0
 RHS absm_3_346 2.6179938779914944e0
 RHS absp_3_347 -2.6179938779914944e0
 RHS absm_3_347 2.6179938779914944e0
 RHS absp_3_348 -2.6179938779914944e0
 RHS absm_3_348 2.6179938779914944e0
 RHS absp_3_349 -2.6179938779914944e0
 RHS absm_3_349 2.6179938779914944e0
 RHS absp_3_350 -2.6179938779914944e0
 RHS absm_3_350 2.6179938779914944e0
 RHS absp_3_351 -2.6179938779914944e0
 RHS absm_3_351 2.6179938779914944e0
 RHS absp_3_352 -2.6179938779914944e0
 RHS absm_3_352 2.6179938779914944e0
 RHS absp_3_353 -2.6179938779914944e0
 RHS absm_3_353 2.6179938779914944e0
 RHS absp_3_354 -2.6179938779914944e0
 RHS absm_3_354 2.6179938779914944e0
 RHS absp_3_355 -2.6179938779914944e0
 RHS absm_3_355 2.6179938779914944e0
 RHS absp_3_356 -2.6179938779914944e0
 RHS absm_3_356 2.6179938779914944e0
 RHS absp_3_357 -2.6179938779914944e0
 RHS absm_3_357 2.6179938779914944e0
 RHS absp_3_358 -2.6179938779914944e0
 RHS absm_3_358 2.6179938779914944e0
 RHS absp_3_359 -2.6179938779914944e0
 RHS absm_3_359 2.6179938779914944e0
 RHS absp_3_360 -2.6179938779914944e0
 RHS absm_3_360 2.6179938779914944e0
 RHS absp_3_361 -2.6179938779914944e0
 RHS absm_3_361 2.6179938779914944e0
 RHS absp_3_362 -2.6179938779914944e0
 RHS absm_3_362 2.6179938779914944e0
 RHS absp_3_363 -2.6179938779914944e0
 RHS absm_3_363 2.6179938779914944e0
 RHS absp_3_364 -2.6179938779914944e0
 RHS absm_3_364 2.6179938779914944e0
 RHS absp_3_365 -2.6179938779914944e0
 RHS absm_3_365 2.6179938779914944e0
 RHS absp_3_366 -2.6179938779914944e0
 RHS absm_3_366 2.6179938779914944e0
 RHS absp_3_367 -2.6179938779914944e0
 RHS absm_3_367 2.6179938779914944e0
 RHS absp_3_368 -2.6179938779914944e0
 RHS absm_3_368 2.6179938779914944e0
 RHS absp_3_369 -2.6179938779914944e0
 RHS absm_3_369 2.6179938779914944e0
 RHS absp_3_370 -2.6179938779914944e0
 RHS absm_3_370 2.6179938779914944e0
 RHS absp_3_371 -2.6179938779914944e0
 RHS absm_3_371 2.6179938779914944e0
 RHS absp_3_372 -2.6179938779914944e0
 RHS absm_3_372 2.6179938779914944e0
 RHS absp_3_373 -2.6179938779914944e0
 RHS absm_3_373 2.6179938779914944e0
 RHS absp_3_374 -2.6179938779914944e0
 RHS absm_3_374 2.6179938779914944e0
 RHS absp_3_375 -2.6179938779914944e0
 RHS absm_3_375 2.6179938779914944e0
 RHS absp_3_376 -2.6179938779914944e0
 RHS absm_3_376 2.6179938779914944e0
 RHS absp_3_377 -2.6179938779914944e0
 RHS absm_3_377 2.6179938779914944e0
 RHS absp_3_378 -2.6179938779914944e0
 RHS absm_3_378 2.6179938779914944e0
 RHS absp_3_379 -2.6179938779914944e0
 RHS absm_3_379 2.6179938779914944e0
 RHS absp_3_380 -2.6179938779914944e0
 RHS absm_3_380 2.6179938779914944e0
 RHS absp_3_381 -2.6179938779914944e0
 RHS absm_3_381 2.6179938779914944e0
 RHS absp_3_382 -2.6179938779914944e0
 RHS absm_3_382 2.6179938779914944e0
 RHS absp_3_383 -2.6179938779914944e0
 RHS absm_3_383 2.6179938779914944e0
 RHS absp_3_384 -2.6179938779914944e0
 RHS absm_3_384 2.6179938779914944e0
 RHS absp_3_385 -2.6179938779914944e0
 RHS absm_3_385 2.6179938779914944e0
 RHS absp_3_386 -2.6179938779914944e0
 RHS absm_3_386 2.6179938779914944e0
 RHS absp_3_387 -2.6179938779914944e0
 RHS absm_3_387 2.6179938779914944e0
 RHS absp_3_388 -2.6179938779914944e0
 RHS absm_3_388 2.6179938779914944e0
 RHS absp_3_389 -2.6179938779914944e0
 RHS absm_3_389 2.6179938779914944e0
 RHS absp_3_390 -2.6179938779914944e0
 RHS absm_3_390 2.6179938779914944e0
 RHS absp_3_391 -2.6179938779914944e0
 RHS absm_3_391 2.6179938779914944e0
 RHS absp_3_392 -2.6179938779914944e0
 RHS absm_3_392 2.6179938779914944e0
 RHS absp_3_393 -2.6179938779914944e0
 RHS absm_3_393 2.6179938779914944e0
 RHS absp_3_394 -2.6179938779914944e0
 RHS absm_3_394 2.6179938779914944e0
 RHS absp_3_395 -2.6179938779914944e0
 RHS absm_3_395 2.6179938779914944e0
 RHS absp_3_396 -2.6179938779914944e0
 RHS absm_3_396 2.6179938779914944e0
 RHS absp_3_397 -2.6179938779914944e0
 RHS absm_3_397 2.6179938779914944e0
 RHS absp_3_398 -2.6179938779914944e0
 RHS absm_3_398 2.6179938779914944e0
 RHS absp_3_399 -2.6179938779914944e0
 RHS absm_3_399 2.6179938779914944e0
 RHS absp_3_400 -2.6179938779914944e0
 RHS absm_3_400 2.6179938779914944e0
 RHS absp_3_401 -2.6179938779914944e0
 RHS absm_3_401 2.6179938779914944e0
 RHS absp_3_402 -2.6179938779914944e0
 RHS absm_3_402 2.6179938779914944e0
 RHS absp_3_403 -2.6179938779914944e0
 RHS absm_3_403 2.6179938779914944e0
 RHS absp_3_404 -2.6179938779914944e0
 RHS absm_3_404 2.6179938779914944e0
 RHS absp_3_405 -2.6179938779914944e0
 RHS absm_3_405 2.6179938779914944e0
 RHS absp_3_406 -2.6179938779914944e0
 RHS absm_3_406 2.6179938779914944e0
 RHS absp_3_407 -2.6179938779914944e0
 RHS absm_3_407 2.6179938779914944e0
 RHS absp_3_408 -2.6179938779914944e0
 RHS absm_3_408 2.6179938779914944e0
 RHS absp_3_409 -2.6179938779914944e0
 RHS absm_3_409 2.6179938779914944e0
 RHS absp_3_410 -2.6179938779914944e0
 RHS absm_3_410 2.6179938779914944e0
 RHS absp_3_411 -2.6179938779914944e0
 RHS absm_3_411 2.6179938779914944e0
 RHS absp_3_412 -2.6179938779914944e0
 RHS absm_3_412 2.6179938779914944e0
 RHS absp_3_413 -2.6179938779914944e0
 RHS absm_3_413 2.6179938779914944e0
 RHS absp_3_414 -2.6179938779914944e0
 RHS absm_3_414 2.6179938779914944e0
 RHS absp_3_415 -2.6179938779914944e0
 RHS absm_3_415 2.6179938779914944e0
 RHS absp_3_416 -2.6179938779914944e0
 RHS absm_3_416 2.6179938779914944e0
 RHS absp_3_417 -2.6179938779914944e0
 RHS absm_3_417 2.6179938779914944e0
 RHS absp_3_418 -2.6179938779914944e0
 RHS absm_3_418 2.6179938779914944e0
 RHS absp_3_419 -2.6179938779914944e0
 RHS absm_3_419 2.6179938779914944e0
 RHS absp_3_420 -2.6179938779914944e0
 RHS absm_3_420 2.6179938779914944e0
 RHS absp_3_421 -2.6179938779914944e0
 RHS absm_3_421 2.6179938779914944e0
 RHS absp_3_422 -2.6179938779914944e0
 RHS absm_3_422 2.6179938779914944e0
 RHS absp_3_423 -2.6179938779914944e0
 RHS absm_3_423 2.6179938779914944e0
 RHS absp_3_424 -2.6179938779914944e0
 RHS absm_3_424 2.6179938779914944e0
 RHS absp_3_425 -2.6179938779914944e0
 RHS absm_3_425 2.6179938779914944e0
 RHS absp_3_426 -2.6179938779914944e0
 RHS absm_3_426 2.6179938779914944e0
 RHS absp_3_427 -2.6179938779914944e0
 RHS absm_3_427 2.6179938779914944e0
 RHS absp_3_428 -2.6179938779914944e0
 RHS absm_3_428 2.6179938779914944e0
 RHS absp_3_429 -2.6179938779914944e0
 RHS absm_3_429 2.6179938779914944e0
 RHS absp_3_430 -2.6179938779914944e0
 RHS absm_3_430 2.6179938779914944e0
 RHS absp_3_431 -2.6179938779914944e0
 RHS absm_3_431 2.6179938779914944e0
 RHS absp_3_432 -2.6179938779914944e0
 RHS absm_3_432 2.6179938779914944e0
 RHS absp_3_433 -2.6179938779914944e0
 RHS absm_3_433 2.6179938779914944e0
 RHS absp_3_434 -2.6179938779914944e0
 RHS absm_3_434 2.6179938779914944e0
 RHS absp_3_435 -2.6179938779914944e0
 RHS absm_3_435 2.6179938779914944e0
 RHS absp_3_436 -2.6179938779914944e0
 RHS absm_3_436 2.6179938779914944e0
 RHS absp_3_437 -2.6179938779914944e0
 RHS absm_3_437 2.6179938779914944e0
 RHS absp_3_438 -2.6179938779914944e0
 RHS absm_3_438 2.6179938779914944e0
 RHS absp_3_439 -2.6179938779914944e0
 RHS absm_3_439 2.6179938779914944e0
 RHS absp_3_440 -2.6179938779914944e0
 RHS absm_3_440 2.6179938779914944e0
 RHS absp_3_441 -2.6179938779914944e0
 RHS absm_3_441 2.6179938779914944e0
 RHS absp_3_442 -2.6179938779914944e0
 RHS absm_3_442 2.6179938779914944e0
 RHS absp_3_443 -2.6179938779914944e0
 RHS absm_3_443 2.6179938779914944e0
 RHS absp_3_444 -2.6179938779914944e0
 RHS absm_3_444 2.6179938779914944e0
 RHS absp_3_445 -2.6179938779914944e0
 RHS absm_3_445 2.6179938779914944e0
 RHS absp_3_446 -2.6179938779914944e0
 RHS absm_3_446 2.6179938779914944e0
 RHS absp_3_447 -2.6179938779914944e0
 RHS absm_3_447 2.6179938779914944e0
 RHS absp_3_448 -2.6179938779914944e0
 RHS absm_3_448 2.6179938779914944e0
 RHS absp_3_449 -2.6179938779914944e0
 RHS absm_3_449 2.6179938779914944e0
 RHS absp_3_450 -2.6179938779914944e0
 RHS absm_3_450 2.6179938779914944e0
 RHS absp_3_451 -2.6179938779914944e0
 RHS absm_3_451 2.6179938779914944e0
 RHS absp_3_452 -2.6179938779914944e0
 RHS absm_3_452 2.6179938779914944e0
 RHS absp_3_453 -2.6179938779914944e0
 RHS absm_3_453 2.6179938779914944e0
 RHS absp_3_454 -2.6179938779914944e0
 RHS absm_3_454 2.6179938779914944e0
 RHS absp_3_455 -2.6179938779914944e0
 RHS absm_3_455 2.6179938779914944e0
 RHS absp_3_456 -2.6179938779914944e0
 RHS absm_3_456 2.6179938779914944e0
 RHS absp_3_457 -2.6179938779914944e0
 RHS absm_3_457 2.6179938779914944e0
 RHS absp_3_458 -2.6179938779914944e0
 RHS absm_3_458 2.6179938779914944e0
 RHS absp_3_459 -2.6179938779914944e0
 RHS absm_3_459 2.6179938779914944e0
 RHS absp_3_460 -2.6179938779914944e0
 RHS absm_3_460 2.6179938779914944e0
 RHS absp_3_461 -2.6179938779914944e0
 RHS absm_3_461 2.6179938779914944e0
 RHS absp_3_462 -2.6179938779914944e0
 RHS absm_3_462 2.6179938779914944e0
 RHS absp_3_463 -2.6179938779914944e0
 RHS absm_3_463 2.6179938779914944e0
 RHS absp_3_464 -2.6179938779914944e0
 RHS absm_3_464 2.6179938779914944e0
 RHS absp_3_465 -2.6179938779914944e0
 RHS absm_3_465 2.6179938779914944e0
 RHS absp_3_466 -2.6179938779914944e0
 RHS absm_3_466 2.6179938779914944e0
 RHS absp_3_467 -2.6179938779914944e0
 RHS absm_3_467 2.6179938779914944e0
 RHS absp_3_468 -2.6179938779914944e0
 RHS absm_3_468 2.6179938779914944e0
 RHS absp_3_469 -2.6179938779914944e0
 RHS absm_3_469 2.6179938779914944e0
 RHS absp_3_470 -2.6179938779914944e0
 RHS absm_3_470 2.6179938779914944e0
 RHS absp_3_471 -2.6179938779914944e0
 RHS absm_3_471 2.6179938779914944e0
 RHS absp_3_472 -2.6179938779914944e0
 RHS absm_3_472 2.6179938779914944e0
 RHS absp_3_473 -2.6179938779914944e0
 RHS absm_3_473 2.6179938779914944e0
 RHS absp_3_474 -2.6179938779914944e0
 RHS absm_3_474 2.6179938779914944e0
 RHS absp_3_475 -2.6179938779914944e0
 RHS absm_3_475 2.6179938779914944e0
 RHS absp_3_476 -2.6179938779914944e0
 RHS absm_3_476 2.6179938779914944e0
 RHS absp_3_477 -2.6179938779914944e0
 RHS absm_3_477 2.6179938779914944e0
 RHS absp_3_478 -2.6179938779914944e0
 RHS absm_3_478 2.6179938779914944e0
 RHS absp_3_479 -2.6179938779914944e0
 RHS absm_3_479 2.6179938779914944e0
 RHS absp_3_480 -2.6179938779914944e0
 RHS absm_3_480 2.6179938779914944e0
 RHS absp_3_481 -2.6179938779914944e0
 RHS absm_3_481 2.6179938779914944e0
 RHS absp_3_482 -2.6179938779914944e0
 RHS absm_3_482 2.6179938779914944e0
 RHS absp_3_483 -2.6179938779914944e0
 RHS absm_3_483 2.6179938779914944e0
 RHS absp_3_484 -2.6179938779914944e0
 RHS absm_3_484 2.6179938779914944e0
 RHS absp_3_485 -2.6179938779914944e0
 RHS absm_3_485 2.6179938779914944e0
 RHS absp_3_486 -2.6179938779914944e0
 RHS absm_3_486 2.6179938779914944e0
 RHS absp_3_487 -2.6179938779914944e0
 RHS absm_3_487 2.6179938779914944e0
 RHS absp_3_488 -2.6179938779914944e0
 RHS absm_3_488 2.6179938779914944e0
 RHS absp_3_489 -2.6179938779914944e0
 RHS absm_3_489 2.6179938779914944e0
 RHS absp_3_490 -2.6179938779914944e0
 RHS absm_3_490 2.6179938779914944e0
 RHS absp_3_491 -2.6179938779914944e0
 RHS absm_3_491 2.6179938779914944e0
 RHS absp_3_492 -2.6179938779914944e0
 RHS absm_3_492 2.6179938779914944e0
 RHS absp_3_493 -2.6179938779914944e0
 RHS absm_3_493 2.6179938779914944e0
 RHS absp_3_494 -2.6179938779914944e0
 RHS absm_3_494 2.6179938779914944e0
 RHS absp_3_495 -2.6179938779914944e0
 RHS absm_3_495 2.6179938779914944e0
 RHS absp_3_496 -2.6179938779914944e0
 RHS absm_3_496 2.6179938779914944e0
 RHS absp_3_497 -2.6179938779914944e0
 RHS absm_3_497 2.6179938779914944e0
 RHS absp_3_498 -2.6179938779914944e0
 RHS absm_3_498 2.6179938779914944e0
 RHS absp_3_499 -2.6179938779914944e0
 RHS absm_3_499 2.6179938779914944e0
 RHS absp_3_500 -2.6179938779914944e0
 RHS absm_3_500 2.6179938779914944e0
 RHS absp_3_501 -2.6179938779914944e0
 RHS absm_3_501 2.6179938779914944e0
 RHS absp_3_502 -2.6179938779914944e0
 RHS absm_3_502 2.6179938779914944e0
 RHS absp_3_503 -2.6179938779914944e0
 RHS absm_3_503 2.6179938779914944e0
 RHS absp_3_504 -2.6179938779914944e0
 RHS absm_3_504 2.6179938779914944e0
 RHS absp_3_505 -2.6179938779914944e0
 RHS absm_3_505 2.6179938779914944e0
 RHS absp_3_506 -2.6179938779914944e0
 RHS absm_3_506 2.6179938779914944e0
 RHS absp_3_507 -2.6179938779914944e0
 RHS absm_3_507 2.6179938779914944e0
 RHS absp_3_508 -2.6179938779914944e0
 RHS absm_3_508 2.6179938779914944e0
 RHS absp_3_509 -2.6179938779914944e0
 RHS absm_3_509 2.6179938779914944e0
 RHS absp_3_510 -2.6179938779914944e0
 RHS absm_3_510 2.6179938779914944e0
 RHS absp_3_511 -2.6179938779914944e0
 RHS absm_3_511 2.6179938779914944e0
 RHS absp_3_512 -2.6179938779914944e0
 RHS absm_3_512 2.6179938779914944e0
 RHS absp_3_513 -2.6179938779914944e0
 RHS absm_3_513 2.6179938779914944e0
 RHS absp_3_514 -2.6179938779914944e0
 RHS absm_3_514 2.6179938779914944e0
 RHS absp_3_515 -2.6179938779914944e0
 RHS absm_3_515 2.6179938779914944e0
 RHS absp_3_516 -2.6179938779914944e0
 RHS absm_3_516 2.6179938779914944e0
 RHS absp_3_517 -2.6179938779914944e0
 RHS absm_3_517 2.6179938779914944e0
 RHS absp_3_518 -2.6179938779914944e0
 RHS absm_3_518 2.6179938779914944e0
 RHS absp_3_519 -2.6179938779914944e0
 RHS absm_3_519 2.6179938779914944e0
 RHS absp_3_520 -2.6179938779914944e0
 RHS absm_3_520 2.6179938779914944e0
 RHS absp_3_521 -2.6179938779914944e0
 RHS absm_3_521 2.6179938779914944e0
 RHS absp_3_522 -2.6179938779914944e0
 RHS absm_3_522 2.6179938779914944e0
 RHS absp_3_523 -2.6179938779914944e0
 RHS absm_3_523 2.6179938779914944e0
 RHS absp_3_524 -2.6179938779914944e0
 RHS absm_3_524 2.6179938779914944e0
 RHS absp_3_525 -2.6179938779914944e0
 RHS absm_3_525 2.6179938779914944e0
 RHS absp_3_526 -2.6179938779914944e0
 RHS absm_3_526 2.6179938779914944e0
 RHS absp_3_527 -2.6179938779914944e0
 RHS absm_3_527 2.6179938779914944e0
 RHS absp_3_528 -2.6179938779914944e0
 RHS absm_3_528 2.6179938779914944e0
 RHS absp_3_529 -2.6179938779914944e0
 RHS absm_3_529 2.6179938779914944e0
 RHS absp_3_530 -2.6179938779914944e0
 RHS absm_3_530 2.6179938779914944e0
 RHS absp_3_531 -2.6179938779914944e0
 RHS absm_3_531 2.6179938779914944e0
 RHS absp_3_532 -2.6179938779914944e0
 RHS absm_3_532 2.6179938779914944e0
 RHS absp_3_533 -2.6179938779914944e0
 RHS absm_3_533 2.6179938779914944e0
 RHS absp_3_534 -2.6179938779914944e0
 RHS absm_3_534 2.6179938779914944e0
 RHS absp_3_535 -2.6179938779914944e0
 RHS absm_3_535 2.6179938779914944e0
 RHS absp_3_536 -2.6179938779914944e0
 RHS absm_3_536 2.6179938779914944e0
 RHS absp_3_537 -2.6179938779914944e0
 RHS absm_3_537 2.6179938779914944e0
 RHS absp_3_538 -2.6179938779914944e0
 RHS absm_3_538 2.6179938779914944e0
 RHS absp_3_539 -2.6179938779914944e0
 RHS absm_3_539 2.6179938779914944e0
 RHS absp_3_540 -2.6179938779914944e0
 RHS absm_3_540 2.6179938779914944e0
 RHS absp_3_541 -2.6179938779914944e0
 RHS absm_3_541 2.6179938779914944e0
 RHS absp_3_542 -2.6179938779914944e0
 RHS absm_3_542 2.6179938779914944e0
 RHS absp_3_543 -2.6179938779914944e0
 RHS absm_3_543 2.6179938779914944e0
 RHS absp_3_544 -2.6179938779914944e0
 RHS absm_3_544 2.6179938779914944e0
 RHS absp_3_545 -2.6179938779914944e0
 RHS absm_3_545 2.6179938779914944e0
 RHS absp_3_546 -2.6179938779914944e0
 RHS absm_3_546 2.6179938779914944e0
 RHS absp_3_547 -2.6179938779914944e0
 RHS absm_3_547 2.6179938779914944e0
 RHS absp_3_548 -2.6179938779914944e0
 RHS absm_3_548 2.6179938779914944e0
 RHS absp_3_549 -2.6179938779914944e0
 RHS absm_3_549 2.6179938779914944e0
 RHS absp_3_550 -2.6179938779914944e0
 RHS absm_3_550 2.6179938779914944e0
 RHS absp_3_551 -2.6179938779914944e0
 RHS absm_3_551 2.6179938779914944e0
 RHS absp_3_552 -2.6179938779914944e0
 RHS absm_3_552 2.6179938779914944e0
 RHS absp_3_553 -2.6179938779914944e0
 RHS absm_3_553 2.6179938779914944e0
 RHS absp_3_554 -2.6179938779914944e0
 RHS absm_3_554 2.6179938779914944e0
 RHS absp_3_555 -2.6179938779914944e0
 RHS absm_3_555 2.6179938779914944e0
 RHS absp_3_556 -2.6179938779914944e0
 RHS absm_3_556 2.6179938779914944e0
 RHS absp_3_557 -2.6179938779914944e0
 RHS absm_3_557 2.6179938779914944e0
 RHS absp_3_558 -2.6179938779914944e0
 RHS absm_3_558 2.6179938779914944e0
 RHS absp_3_559 -2.6179938779914944e0
 RHS absm_3_559 2.6179938779914944e0
 RHS absp_3_560 -2.6179938779914944e0
 RHS absm_3_560 2.6179938779914944e0
 RHS absp_3_561 -2.6179938779914944e0
 RHS absm_3_561 2.6179938779914944e0
 RHS absp_3_562 -2.6179938779914944e0
 RHS absm_3_562 2.6179938779914944e0
 RHS absp_3_563 -2.6179938779914944e0
 RHS absm_3_563 2.6179938779914944e0
 RHS absp_3_564 -2.6179938779914944e0
 RHS absm_3_564 2.6179938779914944e0
 RHS absp_3_565 -2.6179938779914944e0
 RHS absm_3_565 2.6179938779914944e0
 RHS absp_3_566 -2.6179938779914944e0
 RHS absm_3_566 2.6179938779914944e0
 RHS absp_3_567 -2.6179938779914944e0
 RHS absm_3_567 2.6179938779914944e0
 RHS absp_3_568 -2.6179938779914944e0
 RHS absm_3_568 2.6179938779914944e0
 RHS absp_3_569 -2.6179938779914944e0
 RHS absm_3_569 2.6179938779914944e0
 RHS absp_3_570 -2.6179938779914944e0
 RHS absm_3_570 2.6179938779914944e0
 RHS absp_3_571 -2.6179938779914944e0
 RHS absm_3_571 2.6179938779914944e0
 RHS absp_3_572 -2.6179938779914944e0
 RHS absm_3_572 2.6179938779914944e0
 RHS absp_3_573 -2.6179938779914944e0
 RHS absm_3_573 2.6179938779914944e0
 RHS absp_3_574 -2.6179938779914944e0
 RHS absm_3_574 2.6179938779914944e0
 RHS absp_3_575 -2.6179938779914944e0
 RHS absm_3_575 2.6179938779914944e0
 RHS absp_3_576 -2.6179938779914944e0
 RHS absm_3_576 2.6179938779914944e0
 RHS absp_3_577 -2.6179938779914944e0
 RHS absm_3_577 2.6179938779914944e0
 RHS absp_3_578 -2.6179938779914944e0
 RHS absm_3_578 2.6179938779914944e0
 RHS absp_3_579 -2.6179938779914944e0
 RHS absm_3_579 2.6179938779914944e0
 RHS absp_3_580 -2.6179938779914944e0
 RHS absm_3_580 2.6179938779914944e0
 RHS absp_3_581 -2.6179938779914944e0
 RHS absm_3_581 2.6179938779914944e0
 RHS absp_3_582 -2.6179938779914944e0
 RHS absm_3_582 2.6179938779914944e0
 RHS absp_3_583 -2.6179938779914944e0
 RHS absm_3_583 2.6179938779914944e0
 RHS absp_3_584 -2.6179938779914944e0
 RHS absm_3_584 2.6179938779914944e0
 RHS absp_3_585 -2.6179938779914944e0
 RHS absm_3_585 2.6179938779914944e0
 RHS absp_3_586 -2.6179938779914944e0
 RHS absm_3_586 2.6179938779914944e0
 RHS absp_3_587 -2.6179938779914944e0
 RHS absm_3_587 2.6179938779914944e0
 RHS absp_3_588 -2.6179938779914944e0
 RHS absm_3_588 2.6179938779914944e0
 RHS absp_3_589 -2.6179938779914944e0
 RHS absm_3_589 2.6179938779914944e0
 RHS absp_3_590 -2.6179938779914944e0
 RHS absm_3_590 2.6179938779914944e0
 RHS absp_3_591 -2.6179938779914944e0
 RHS absm_3_591 2.6179938779914944e0
 RHS absp_3_592 -2.6179938779914944e0
 RHS absm_3_592 2.6179938779914944e0
 RHS absp_3_593 -2.6179938779914944e0
 RHS absm_3_593 2.6179938779914944e0
 RHS absp_3_594 -2.6179938779914944e0
 RHS absm_3_594 2.6179938779914944e0
 RHS absp_3_595 -2.6179938779914944e0
 RHS absm_3_595 2.6179938779914944e0
 RHS absp_3_596 -2.6179938779914944e0
 RHS absm_3_596 2.6179938779914944e0
 RHS absp_3_597 -2.6179938779914944e0
 RHS absm_3_597 2.6179938779914944e0
 RHS absp_3_598 -2.6179938779914944e0
 RHS absm_3_598 2.6179938779914944e0
 RHS absp_3_599 -2.6179938779914944e0
 RHS absm_3_599 2.6179938779914944e0
 RHS absp_3_600 -2.6179938779914944e0
 RHS absm_3_600 2.6179938779914944e0
 RHS absp_3_601 -2.6179938779914944e0
 RHS absm_3_601 2.6179938779914944e0
 RHS absp_3_602 -2.6179938779914944e0
 RHS absm_3_602 2.6179938779914944e0
 RHS absp_3_603 -2.6179938779914944e0
 RHS absm_3_603 2.6179938779914944e0
 RHS absp_3_604 -2.6179938779914944e0
 RHS absm_3_604 2.6179938779914944e0
 RHS absp_3_605 -2.6179938779914944e0
 RHS absm_3_605 2.6179938779914944e0
 RHS absp_3_606 -2.6179938779914944e0
 RHS absm_3_606 2.6179938779914944e0
 RHS absp_3_607 -2.6179938779914944e0
 RHS absm_3_607 2.6179938779914944e0
 RHS absp_3_608 -2.6179938779914944e0
 RHS absm_3_608 2.6179938779914944e0
 RHS absp_3_609 -2.6179938779914944e0
 RHS absm_3_609 2.6179938779914944e0
 RHS absp_3_610 -2.6179938779914944e0
 RHS absm_3_610 2.6179938779914944e0
 RHS absp_3_611 -2.6179938779914944e0
 RHS absm_3_611 2.6179938779914944e0
 RHS absp_3_612 -2.6179938779914944e0
 RHS absm_3_612 2.6179938779914944e0
 RHS absp_3_613 -2.6179938779914944e0
 RHS absm_3_613 2.6179938779914944e0
 RHS absp_3_614 -2.6179938779914944e0
 RHS absm_3_614 2.6179938779914944e0
 RHS absp_3_615 -2.6179938779914944e0
 RHS absm_3_615 2.6179938779914944e0
 RHS absp_3_616 -2.6179938779914944e0
 RHS absm_3_616 2.6179938779914944e0
 RHS absp_3_617 -2.6179938779914944e0
 RHS absm_3_617 2.6179938779914944e0
 RHS absp_3_618 -2.6179938779914944e0
 RHS absm_3_618 2.6179938779914944e0
 RHS absp_3_619 -2.6179938779914944e0
 RHS absm_3_619 2.6179938779914944e0
 RHS absp_3_620 -2.6179938779914944e0
 RHS absm_3_620 2.6179938779914944e0
 RHS absp_3_621 -2.6179938779914944e0
 RHS absm_3_621 2.6179938779914944e0
 RHS absp_3_622 -2.6179938779914944e0
 RHS absm_3_622 2.6179938779914944e0
 RHS absp_3_623 -2.6179938779914944e0
 RHS absm_3_623 2.6179938779914944e0
 RHS absp_3_624 -2.6179938779914944e0
 RHS absm_3_624 2.6179938779914944e0
 RHS absp_3_625 -2.6179938779914944e0
 RHS absm_3_625 2.6179938779914944e0
 RHS absp_3_626 -2.6179938779914944e0
 RHS absm_3_626 2.6179938779914944e0
 RHS absp_3_627 -2.6179938779914944e0
 RHS absm_3_627 2.6179938779914944e0
 RHS absp_3_628 -2.6179938779914944e0
 RHS absm_3_628 2.6179938779914944e0
 RHS absp_3_629 -2.6179938779914944e0
 RHS absm_3_629 2.6179938779914944e0
 RHS absp_3_630 -2.6179938779914944e0
 RHS absm_3_630 2.6179938779914944e0
 RHS absp_3_631 -2.6179938779914944e0
 RHS absm_3_631 2.6179938779914944e0
 RHS absp_3_632 -2.6179938779914944e0
 RHS absm_3_632 2.6179938779914944e0
 RHS absp_3_633 -2.6179938779914944e0
 RHS absm_3_633 2.6179938779914944e0
 RHS absp_3_634 -2.6179938779914944e0
 RHS absm_3_634 2.6179938779914944e0
 RHS absp_3_635 -2.6179938779914944e0
 RHS absm_3_635 2.6179938779914944e0
 RHS absp_3_636 -2.6179938779914944e0
 RHS absm_3_636 2.6179938779914944e0
 RHS absp_3_637 -2.6179938779914944e0
 RHS absm_3_637 2.6179938779914944e0
 RHS absp_3_638 -2.6179938779914944e0
 RHS absm_3_638 2.6179938779914944e0
 RHS absp_3_639 -2.6179938779914944e0
 RHS absm_3_639 2.6179938779914944e0
 RHS absp_3_640 -2.6179938779914944e0
 RHS absm_3_640 2.6179938779914944e0
 RHS absp_3_641 -2.6179938779914944e0
 RHS absm_3_641 2.6179938779914944e0
 RHS absp_3_642 -2.6179938779914944e0
 RHS absm_3_642 2.6179938779914944e0
 RHS absp_3_643 -2.6179938779914944e0
 RHS absm_3_643 2.6179938779914944e0
 RHS absp_3_644 -2.6179938779914944e0
 RHS absm_3_644 2.6179938779914944e0
 RHS absp_3_645 -2.6179938779914944e0
 RHS absm_3_645 2.6179938779914944e0
 RHS absp_3_646 -2.6179938779914944e0
 RHS absm_3_646 2.6179938779914944e0
 RHS absp_3_647 -2.6179938779914944e0
 RHS absm_3_647 2.6179938779914944e0
 RHS absp_3_648 -2.6179938779914944e0
 RHS absm_3_648 2.6179938779914944e0
 RHS absp_3_649 -2.6179938779914944e0
 RHS absm_3_649 2.6179938779914944e0
 RHS absp_3_650 -2.6179938779914944e0
 RHS absm_3_650 2.6179938779914944e0
 RHS absp_3_651 -2.6179938779914944e0
 RHS absm_3_651 2.6179938779914944e0
 RHS absp_3_652 -2.6179938779914944e0
 RHS absm_3_652 2.6179938779914944e0
 RHS absp_3_653 -2.6179938779914944e0
 RHS absm_3_653 2.6179938779914944e0
 RHS absp_3_654 -2.6179938779914944e0
 RHS absm_3_654 2.6179938779914944e0
 RHS absp_3_655 -2.6179938779914944e0
 RHS absm_3_655 2.6179938779914944e0
 RHS absp_3_656 -2.6179938779914944e0
 RHS absm_3_656 2.6179938779914944e0
 RHS absp_3_657 -2.6179938779914944e0
 RHS absm_3_657 2.6179938779914944e0
 RHS absp_3_658 -2.6179938779914944e0
 RHS absm_3_658 2.6179938779914944e0
 RHS absp_3_659 -2.6179938779914944e0
 RHS absm_3_659 2.6179938779914944e0
 RHS absp_3_660 -2.6179938779914944e0
 RHS absm_3_660 2.6179938779914944e0
 RHS absp_3_661 -2.6179938779914944e0
 RHS absm_3_661 2.6179938779914944e0
 RHS absp_3_662 -2.6179938779914944e0
 RHS absm_3_662 2.6179938779914944e0
 RHS absp_3_663 -2.6179938779914944e0
 RHS absm_3_663 2.6179938779914944e0
 RHS absp_3_664 -2.6179938779914944e0
 RHS absm_3_664 2.6179938779914944e0
 RHS absp_3_665 -2.6179938779914944e0
 RHS absm_3_665 2.6179938779914944e0
 RHS absp_3_666 -2.6179938779914944e0
 RHS absm_3_666 2.6179938779914944e0
 RHS absp_3_667 -2.6179938779914944e0
 RHS absm_3_667 2.6179938779914944e0
 RHS absp_3_668 -2.6179938779914944e0
 RHS absm_3_668 2.6179938779914944e0
 RHS absp_3_669 -2.6179938779914944e0
 RHS absm_3_669 2.6179938779914944e0
 RHS absp_3_670 -2.6179938779914944e0
 RHS absm_3_670 2.6179938779914944e0
 RHS absp_3_671 -2.6179938779914944e0
 RHS absm_3_671 2.6179938779914944e0
 RHS absp_3_672 -2.6179938779914944e0
 RHS absm_3_672 2.6179938779914944e0
 RHS absp_3_673 -2.6179938779914944e0
 RHS absm_3_673 2.6179938779914944e0
 RHS absp_3_674 -2.6179938779914944e0
 RHS absm_3_674 2.6179938779914944e0
 RHS absp_3_675 -2.6179938779914944e0
 RHS absm_3_675 2.6179938779914944e0
 RHS absp_3_676 -2.6179938779914944e0
 RHS absm_3_676 2.6179938779914944e0
 RHS absp_3_677 -2.6179938779914944e0
 RHS absm_3_677 2.6179938779914944e0
 RHS absp_3_678 -2.6179938779914944e0
 RHS absm_3_678 2.6179938779914944e0
 RHS absp_3_679 -2.6179938779914944e0
 RHS absm_3_679 2.6179938779914944e0
 RHS absp_3_680 -2.6179938779914944e0
 RHS absm_3_680 2.6179938779914944e0
 RHS absp_3_681 -2.6179938779914944e0
 RHS absm_3_681 2.6179938779914944e0
 RHS absp_3_682 -2.6179938779914944e0
 RHS absm_3_682 2.6179938779914944e0
 RHS absp_3_683 -2.6179938779914944e0
 RHS absm_3_683 2.6179938779914944e0
 RHS absp_3_684 -2.6179938779914944e0
 RHS absm_3_684 2.6179938779914944e0
 RHS absp_3_685 -2.6179938779914944e0
 RHS absm_3_685 2.6179938779914944e0
 RHS absp_3_686 -2.6179938779914944e0
 RHS absm_3_686 2.6179938779914944e0
 RHS absp_3_687 -2.6179938779914944e0
 RHS absm_3_687 2.6179938779914944e0
 RHS absp_3_688 -2.6179938779914944e0
 RHS absm_3_688 2.6179938779914944e0
 RHS absp_3_689 -2.6179938779914944e0
 RHS absm_3_689 2.6179938779914944e0
 RHS absp_3_690 -2.6179938779914944e0
 RHS absm_3_690 2.6179938779914944e0
 RHS absp_3_691 -2.6179938779914944e0
 RHS absm_3_691 2.6179938779914944e0
 RHS absp_3_692 -2.6179938779914944e0
 RHS absm_3_692 2.6179938779914944e0
 RHS absp_3_693 -2.6179938779914944e0
 RHS absm_3_693 2.6179938779914944e0
 RHS absp_3_694 -2.6179938779914944e0
 RHS absm_3_694 2.6179938779914944e0
 RHS absp_3_695 -2.6179938779914944e0
 RHS absm_3_695 2.6179938779914944e0
 RHS absp_3_696 -2.6179938779914944e0
 RHS absm_3_696 2.6179938779914944e0
 RHS absp_3_697 -2.6179938779914944e0
 RHS absm_3_697 2.6179938779914944e0
 RHS absp_3_698 -2.6179938779914944e0
 RHS absm_3_698 2.6179938779914944e0
 RHS absp_3_699 -2.6179938779914944e0
 RHS absm_3_699 2.6179938779914944e0
 RHS absp_3_700 -2.6179938779914944e0
 RHS absm_3_700 2.6179938779914944e0
BOUNDS
 LO BND u_1_1 2e-1
 UP BND u_1_1 1e0
 LO BND u_1_2 2e-1
 UP BND u_1_2 1e0
 LO BND u_1_3 2e-1
 UP BND u_1_3 1e0
 LO BND u_1_4 2e-1
 UP BND u_1_4 1e0
 LO BND u_1_5 2e-1
 UP BND u_1_5 1e0
 LO BND u_1_6 2e-1
 UP BND u_1_6 1e0
 LO BND u_1_7 2e-1
 UP BND u_1_7 1e0
 LO BND u_1_8 2e-1
 UP BND u_1_8 1e0
 LO BND u_1_9 2e-1
 UP BND u_1_9 1e0
 LO BND u_1_10 2e-1
 UP BND u_1_10 1e0
 LO BND u_1_11 2e-1
 UP BND u_1_11 1e0
 LO BND u_1_12 2e-1
 UP BND u_1_12 1e0
 LO BND u_1_13 2e-1
 UP BND u_1_13 1e0
 LO BND u_1_14 2e-1
 UP BND u_1_14 1e0
 LO BND u_1_15 2e-1
 UP BND u_1_15 1e0
 LO BND u_1_16 2e-1
 UP BND u_1_16 1e0
 LO BND u_1_17 2e-1
 UP BND u_1_17 1e0
 LO BND u_1_18 2e-1
 UP BND u_1_18 1e0
 LO BND u_1_19 2e-1
 UP BND u_1_19 1e0
 LO BND u_1_20 2e-1
 UP BND u_1_20 1e0
 LO BND u_1_21 2e-1
 UP BND u_1_21 1e0
 LO BND u_1_22 2e-1
 UP BND u_1_22 1e0
 LO BND u_1_23 2e-1
 UP BND u_1_23 1e0
 LO BND u_1_24 2e-1
 UP BND u_1_24 1e0
 LO BND u_1_25 2e-1
 UP BND u_1_25 1e0
 LO BND u_1_26 2e-1
 UP BND u_1_26 1e0
 LO BND u_1_27 2e-1
 UP BND u_1_27 1e0
 LO BND u_1_28 2e-1
 UP BND u_1_28 1e0
 LO BND u_1_29 2e-1
 UP BND u_1_29 1e0
 LO BND u_1_30 2e-1
 UP BND u_1_30 1e0
 LO BND u_1_31 2e-1
 UP BND u_1_31 1e0
 LO BND u_1_32 2e-1
 UP BND u_1_32 1e0
 LO BND u_1_33 2e-1
 UP BND u_1_33 1e0
 LO BND u_1_34 2e-1
 UP BND u_1_34 1e0
 LO BND u_1_35 2e-1
 UP BND u_1_35 1e0
 LO BND u_1_36 2e-1
 UP BND u_1_36 1e0
 LO BND u_1_37 2e-1
 UP BND u_1_37 1e0
 LO BND u_1_38 2e-1
 UP BND u_1_38 1e0
 LO BND u_1_39 2e-1
 UP BND u_1_39 1e0
 LO BND u_1_40 2e-1
 UP BND u_1_40 1e0
 LO BND u_1_41 2e-1
 UP BND u_1_41 1e0
 LO BND u_1_42 2e-1
 UP BND u_1_42 1e0
 LO BND u_1_43 2e-1
 UP BND u_1_43 1e0
 LO BND u_1_44 2e-1
 UP BND u_1_44 1e0
 LO BND u_1_45 2e-1
 UP BND u_1_45 1e0
 LO BND u_1_46 2e-1
 UP BND u_1_46 1e0
 LO BND u_1_47 2e-1
 UP BND u_1_47 1e0
 LO BND u_1_48 2e-1
 UP BND u_1_48 1e0
 LO BND u_1_49 2e-1
 UP BND u_1_49 1e0
 LO BND u_1_50 2e-1
 UP BND u_1_50 1e0
 LO BND u_1_51 2e-1
 UP BND u_1_51 1e0
 LO BND u_1_52 2e-1
 UP BND u_1_52 1e0
 LO BND u_1_53 2e-1
 UP BND u_1_53 1e0
 LO BND u_1_54 2e-1
 UP BND u_1_54 1e0
 LO BND u_1_55 2e-1
 UP BND u_1_55 1e0
 LO BND u_1_56 2e-1
 UP BND u_1_56 1e0
 LO BND u_1_57 2e-1
 UP BND u_1_57 1e0
 LO BND u_1_58 2e-1
 UP BND u_1_58 1e0
 LO BND u_1_59 2e-1
 UP BND u_1_59 1e0
 LO BND u_1_60 2e-1
 UP BND u_1_60 1e0
 LO BND u_1_61 2e-1
 UP BND u_1_61 1e0
 LO BND u_1_62 2e-1
 UP BND u_1_62 1e0
 LO BND u_1_63 2e-1
 UP BND u_1_63 1e0
 LO BND u_1_64 2e-1
 UP BND u_1_64 1e0
 LO BND u_1_65 2e-1
 UP BND u_1_65 1e0
 LO BND u_1_66 2e-1
 UP BND u_1_66 1e0
 LO BND u_1_67 2e-1
 UP BND u_1_67 1e0
 LO BND u_1_68 2e-1
 UP BND u_1_68 1e0
 LO BND u_1_69 2e-1
 UP BND u_1_69 1e0
 LO BND u_1_70 2e-1
 UP BND u_1_70 1e0
 LO BND u_1_71 2e-1
 UP BND u_1_71 1e0
 LO BND u_1_72 2e-1
 UP BND u_1_72 1e0
 LO BND u_1_73 2e-1
 UP BND u_1_73 1e0
 LO BND u_1_74 2e-1
 UP BND u_1_74 1e0
 LO BND u_1_75 2e-1
 UP BND u_1_75 1e0
 LO BND u_1_76 2e-1
 UP BND u_1_76 1e0
 LO BND u_1_77 2e-1
 UP BND u_1_77 1e0
 LO BND u_1_78 2e-1
 UP BND u_1_78 1e0
 LO BND u_1_79 2e-1
 UP BND u_1_79 1e0
 LO BND u_1_80 2e-1
 UP BND u_1_80 1e0
 LO BND u_1_81 2e-1
 UP BND u_1_81 1e0
 LO BND u_1_82 2e-1
 UP BND u_1_82 1e0
 LO BND u_1_83 2e-1
 UP BND u_1_83 1e0
 LO BND u_1_84 2e-1
 UP BND u_1_84 1e0
 LO BND u_1_85 2e-1
 UP BND u_1_85 1e0
 LO BND u_1_86 2e-1
 UP BND u_1_86 1e0
 LO BND u_1_87 2e-1
 UP BND u_1_87 1e0
 LO BND u_1_88 2e-1
 UP BND u_1_88 1e0
 LO BND u_1_89 2e-1
 UP BND u_1_89 1e0
 LO BND u_1_90 2e-1
 UP BND u_1_90 1e0
 LO BND u_1_91 2e-1
 UP BND u_1_91 1e0
 LO BND u_1_92 2e-1
 UP BND u_1_92 1e0
 LO BND u_1_93 2e-1
 UP BND u_1_93 1e0
 LO BND u_1_94 2e-1
 UP BND u_1_94 1e0
 LO BND u_1_95 2e-1
 UP BND u_1_95 1e0
 LO BND u_1_96 2e-1
 UP BND u_1_96 1e0
 LO BND u_1_97 2e-1
 UP BND u_1_97 1e0
 LO BND u_1_98 2e-1
 UP BND u_1_98 1e0
 LO BND u_1_99 2e-1
 UP BND u_1_99 1e0
 LO BND u_1_100 2e-1
 UP BND u_1_100 1e0
 LO BND u_1_101 2e-1
 UP BND u_1_101 1e0
 LO BND u_1_102 2e-1
 UP BND u_1_102 1e0
 LO BND u_1_103 2e-1
 UP BND u_1_103 1e0
 LO BND u_1_104 2e-1
 UP BND u_1_104 1e0
 LO BND u_1_105 2e-1
 UP BND u_1_105 1e0
 LO BND u_1_106 2e-1
 UP BND u_1_106 1e0
 LO BND u_1_107 2e-1
 UP BND u_1_107 1e0
 LO BND u_1_108 2e-1
 UP BND u_1_108 1e0
 LO BND u_1_109 2e-1
 UP BND u_1_109 1e0
 LO BND u_1_110 2e-1
 UP BND u_1_110 1e0
 LO BND u_1_111 2e-1
 UP BND u_1_111 1e0
 LO BND u_1_112 2e-1
 UP BND u_1_112 1e0
 LO BND u_1_113 2e-1
 UP BND u_1_113 1e0
 LO BND u_1_114 2e-1
 UP BND u_1_114 1e0
 LO BND u_1_115 2e-1
 UP BND u_1_115 1e0
 LO BND u_1_116 2e-1
 UP BND u_1_116 1e0
 LO BND u_1_117 2e-1
 UP BND u_1_117 1e0
 LO BND u_1_118 2e-1
 UP BND u_1_118 1e0
 LO BND u_1_119 2e-1
 UP BND u_1_119 1e0
 LO BND u_1_120 2e-1
 UP BND u_1_120 1e0
 LO BND u_1_121 2e-1
 UP BND u_1_121 1e0
 LO BND u_1_122 2e-1
 UP BND u_1_122 1e0
 LO BND u_1_123 2e-1
 UP BND u_1_123 1e0
 LO BND u_1_124 2e-1
 UP BND u_1_124 1e0
 LO BND u_1_125 2e-1
 UP BND u_1_125 1e0
 LO BND u_1_126 2e-1
 UP BND u_1_126 1e0
 LO BND u_1_127 2e-1
 UP BND u_1_127 1e0
 LO BND u_1_128 2e-1
 UP BND u_1_128 1e0
 LO BND u_1_129 2e-1
 UP BND u_1_129 1e0
 LO BND u_1_130 2e-1
 UP BND u_1_130 1e0
 LO BND u_1_131 2e-1
 UP BND u_1_131 1e0
 LO BND u_1_132 2e-1
 UP BND u_1_132 1e0
 LO BND u_1_133 2e-1
 UP BND u_1_133 1e0
 LO BND u_1_134 2e-1
 UP BND u_1_134 1e0
 LO BND u_1_135 2e-1
 UP BND u_1_135 1e0
 LO BND u_1_136 2e-1
 UP BND u_1_136 1e0
 LO BND u_1_137 2e-1
 UP BND u_1_137 1e0
 LO BND u_1_138 2e-1
 UP BND u_1_138 1e0
 LO BND u_1_139 2e-1
 UP BND u_1_139 1e0
 LO BND u_1_140 2e-1
 UP BND u_1_140 1e0
 LO BND u_1_141 2e-1
 UP BND u_1_141 1e0
 LO BND u_1_142 2e-1
 UP BND u_1_142 1e0
 LO BND u_1_143 2e-1
 UP BND u_1_143 1e0
 LO BND u_1_144 2e-1
 UP BND u_1_144 1e0
 LO BND u_1_145 2e-1
 UP BND u_1_145 1e0
 LO BND u_1_146 2e-1
 UP BND u_1_146 1e0
 LO BND u_1_147 2e-1
 UP BND u_1_147 1e0
 LO BND u_1_148 2e-1
 UP BND u_1_148 1e0
 LO BND u_1_149 2e-1
 UP BND u_1_149 1e0
 LO BND u_1_150 2e-1
 UP BND u_1_150 1e0
 LO BND u_1_151 2e-1
 UP BND u_1_151 1e0
 LO BND u_1_152 2e-1
 UP BND u_1_152 1e0
 LO BND u_1_153 2e-1
 UP BND u_1_153 1e0
 LO BND u_1_154 2e-1
 UP BND u_1_154 1e0
 LO BND u_1_155 2e-1
 UP BND u_1_155 1e0
 LO BND u_1_156 2e-1
 UP BND u_1_156 1e0
 LO BND u_1_157 2e-1
 UP BND u_1_157 1e0
 LO BND u_1_158 2e-1
 UP BND u_1_158 1e0
 LO BND u_1_159 2e-1
 UP BND u_1_159 1e0
 LO BND u_1_160 2e-1
 UP BND u_1_160 1e0
 LO BND u_1_161 2e-1
 UP BND u_1_161 1e0
 LO BND u_1_162 2e-1
 UP BND u_1_162 1e0
 LO BND u_1_163 2e-1
 UP BND u_1_163 1e0
 LO BND u_1_164 2e-1
 UP BND u_1_164 1e0
 LO BND u_1_165 2e-1
 UP BND u_1_165 1e0
 LO BND u_1_166 2e-1
 UP BND u_1_166 1e0
 LO BND u_1_167 2e-1
 UP BND u_1_167 1e0
 LO BND u_1_168 2e-1
 UP BND u_1_168 1e0
 LO BND u_1_169 2e-1
 UP BND u_1_169 1e0
 LO BND u_1_170 2e-1
 UP BND u_1_170 1e0
 LO BND u_1_171 2e-1
 UP BND u_1_171 1e0
 LO BND u_1_172 2e-1
 UP BND u_1_172 1e0
 LO BND u_1_173 2e-1
 UP BND u_1_173 1e0
 LO BND u_1_174 2e-1
 UP BND u_1_174 1e0
 LO BND u_1_175 2e-1
 UP BND u_1_175 1e0
 LO BND u_1_176 2e-1
 UP BND u_1_176 1e0
 LO BND u_1_177 2e-1
 UP BND u_1_177 1e0
 LO BND u_1_178 2e-1
 UP BND u_1_178 1e0
 LO BND u_1_179 2e-1
 UP BND u_1_179 1e0
 LO BND u_1_180 2e-1
 UP BND u_1_180 1e0
 LO BND u_1_181 2e-1
 UP BND u_1_181 1e0
 LO BND u_1_182 2e-1
 UP BND u_1_182 1e0
 LO BND u_1_183 2e-1
 UP BND u_1_183 1e0
 LO BND u_1_184 2e-1
 UP BND u_1_184 1e0
 LO BND u_1_185 2e-1
 UP BND u_1_185 1e0
 LO BND u_1_186 2e-1
 UP BND u_1_186 1e0
 LO BND u_1_187 2e-1
 UP BND u_1_187 1e0
 LO BND u_1_188 2e-1
 UP BND u_1_188 1e0
 LO BND u_1_189 2e-1
 UP BND u_1_189 1e0
 LO BND u_1_190 2e-1
 UP BND u_1_190 1e0
 LO BND u_1_191 2e-1
 UP BND u_1_191 1e0
 LO BND u_1_192 2e-1
 UP BND u_1_192 1e0
 LO BND u_1_193 2e-1
 UP BND u_1_193 1e0
 LO BND u_1_194 2e-1
 UP BND u_1_194 1e0
 LO BND u_1_195 2e-1
 UP BND u_1_195 1e0
 LO BND u_1_196 2e-1
 UP BND u_1_196 1e0
 LO BND u_1_197 2e-1
 UP BND u_1_197 1e0
 LO BND u_1_198 2e-1
 UP BND u_1_198 1e0
 LO BND u_1_199 2e-1
 UP BND u_1_199 1e0
 LO BND u_1_200 2e-1
 UP BND u_1_200 1e0
 LO BND u_1_201 2e-1
 UP BND u_1_201 1e0
 LO BND u_1_202 2e-1
 UP BND u_1_202 1e0
 LO BND u_1_203 2e-1
 UP BND u_1_203 1e0
 LO BND u_1_204 2e-1
 UP BND u_1_204 1e0
 LO BND u_1_205 2e-1
 UP BND u_1_205 1e0
 LO BND u_1_206 2e-1
 UP BND u_1_206 1e0
 LO BND u_1_207 2e-1
 UP BND u_1_207 1e0
 LO BND u_1_208 2e-1
 UP BND u_1_208 1e0
 LO BND u_1_209 2e-1
 UP BND u_1_209 1e0
 LO BND u_1_210 2e-1
 UP BND u_1_210 1e0
 LO BND u_1_211 2e-1
 UP BND u_1_211 1e0
 LO BND u_1_212 2e-1
 UP BND u_1_212 1e0
 LO BND u_1_213 2e-1
 UP BND u_1_213 1e0
 LO BND u_1_214 2e-1
 UP BND u_1_214 1e0
 LO BND u_1_215 2e-1
 UP BND u_1_215 1e0
 LO BND u_1_216 2e-1
 UP BND u_1_216 1e0
 LO BND u_1_217 2e-1
 UP BND u_1_217 1e0
 LO BND u_1_218 2e-1
 UP BND u_1_218 1e0
 LO BND u_1_219 2e-1
 UP BND u_1_219 1e0
 LO BND u_1_220 2e-1
 UP BND u_1_220 1e0
 LO BND u_1_221 2e-1
 UP BND u_1_221 1e0
 LO BND u_1_222 2e-1
 UP BND u_1_222 1e0
 LO BND u_1_223 2e-1
 UP BND u_1_223 1e0
 LO BND u_1_224 2e-1
 UP BND u_1_224 1e0
 LO BND u_1_225 2e-1
 UP BND u_1_225 1e0
 LO BND u_1_226 2e-1
 UP BND u_1_226 1e0
 LO BND u_1_227 2e-1
 UP BND u_1_227 1e0
 LO BND u_1_228 2e-1
 UP BND u_1_228 1e0
 LO BND u_1_229 2e-1
 UP BND u_1_229 1e0
 LO BND u_1_230 2e-1
 UP BND u_1_230 1e0
 LO BND u_1_231 2e-1
 UP BND u_1_231 1e0
 LO BND u_1_232 2e-1
 UP BND u_1_232 1e0
 LO BND u_1_233 2e-1
 UP BND u_1_233 1e0
 LO BND u_1_234 2e-1
 UP BND u_1_234 1e0
 LO BND u_1_235 2e-1
 UP BND u_1_235 1e0
 LO BND u_1_236 2e-1
 UP BND u_1_236 1e0
 LO BND u_1_237 2e-1
 UP BND u_1_237 1e0
 LO BND u_1_238 2e-1
 UP BND u_1_238 1e0
 LO BND u_1_239 2e-1
 UP BND u_1_239 1e0
 LO BND u_1_240 2e-1
 UP BND u_1_240 1e0
 LO BND u_1_241 2e-1
 UP BND u_1_241 1e0
 LO BND u_1_242 2e-1
 UP BND u_1_242 1e0
 LO BND u_1_243 2e-1
 UP BND u_1_243 1e0
 LO BND u_1_244 2e-1
 UP BND u_1_244 1e0
 LO BND u_1_245 2e-1
 UP BND u_1_245 1e0
 LO BND u_1_246 2e-1
 UP BND u_1_246 1e0
 LO BND u_1_247 2e-1
 UP BND u_1_247 1e0
 LO BND u_1_248 2e-1
 UP BND u_1_248 1e0
 LO BND u_1_249 2e-1
 UP BND u_1_249 1e0
 LO BND u_1_250 2e-1
 UP BND u_1_250 1e0
 LO BND u_1_251 2e-1
 UP BND u_1_251 1e0
 LO BND u_1_252 2e-1
 UP BND u_1_252 1e0
 LO BND u_1_253 2e-1
 UP BND u_1_253 1e0
 LO BND u_1_254 2e-1
 UP BND u_1_254 1e0
 LO BND u_1_255 2e-1
 UP BND u_1_255 1e0
 LO BND u_1_256 2e-1
 UP BND u_1_256 1e0
 LO BND u_1_257 2e-1
 UP BND u_1_257 1e0
 LO BND u_1_258 2e-1
 UP BND u_1_258 1e0
 LO BND u_1_259 2e-1
 UP BND u_1_259 1e0
 LO BND u_1_260 2e-1
 UP BND u_1_260 1e0
 LO BND u_1_261 2e-1
 UP BND u_1_261 1e0
 LO BND u_1_262 2e-1
 UP BND u_1_262 1e0
 LO BND u_1_263 2e-1
 UP BND u_1_263 1e0
 LO BND u_1_264 2e-1
 UP BND u_1_264 1e0
 LO BND u_1_265 2e-1
 UP BND u_1_265 1e0
 LO BND u_1_266 2e-1
 UP BND u_1_266 1e0
 LO BND u_1_267 2e-1
 UP BND u_1_267 1e0
 LO BND u_1_268 2e-1
 UP BND u_1_268 1e0
 LO BND u_1_269 2e-1
 UP BND u_1_269 1e0
 LO BND u_1_270 2e-1
 UP BND u_1_270 1e0
 LO BND u_1_271 2e-1
 UP BND u_1_271 1e0
 LO BND u_1_272 2e-1
 UP BND u_1_272 1e0
 LO BND u_1_273 2e-1
 UP BND u_1_273 1e0
 LO BND u_1_274 2e-1
 UP BND u_1_274 1e0
 LO BND u_1_275 2e-1
 UP BND u_1_275 1e0
 LO BND u_1_276 2e-1
 UP BND u_1_276 1e0
 LO BND u_1_277 2e-1
 UP BND u_1_277 1e0
 LO BND u_1_278 2e-1
 UP BND u_1_278 1e0
 LO BND u_1_279 2e-1
 UP BND u_1_279 1e0
 LO BND u_1_280 2e-1
 UP BND u_1_280 1e0
 LO BND u_1_281 2e-1
 UP BND u_1_281 1e0
 LO BND u_1_282 2e-1
 UP BND u_1_282 1e0
 LO BND u_1_283 2e-1
 UP BND u_1_283 1e0
 LO BND u_1_284 2e-1
 UP BND u_1_284 1e0
 LO BND u_1_285 2e-1
 UP BND u_1_285 1e0
 LO BND u_1_286 2e-1
 UP BND u_1_286 1e0
 LO BND u_1_287 2e-1
 UP BND u_1_287 1e0
 LO BND u_1_288 2e-1
 UP BND u_1_288 1e0
 LO BND u_1_289 2e-1
 UP BND u_1_289 1e0
 LO BND u_1_290 2e-1
 UP BND u_1_290 1e0
 LO BND u_1_291 2e-1
 UP BND u_1_291 1e0
 LO BND u_1_292 2e-1
 UP BND u_1_292 1e0
 LO BND u_1_293 2e-1
 UP BND u_1_293 1e0
 LO BND u_1_294 2e-1
 UP BND u_1_294 1e0
 LO BND u_1_295 2e-1
 UP BND u_1_295 1e0
 LO BND u_1_296 2e-1
 UP BND u_1_296 1e0
 LO BND u_1_297 2e-1
 UP BND u_1_297 1e0
 LO BND u_1_298 2e-1
 UP BND u_1_298 1e0
 LO BND u_1_299 2e-1
 UP BND u_1_299 1e0
 LO BND u_1_300 2e-1
 UP BND u_1_300 1e0
 LO BND u_1_301 2e-1
 UP BND u_1_301 1e0
 LO BND u_1_302 2e-1
 UP BND u_1_302 1e0
 LO BND u_1_303 2e-1
 UP BND u_1_303 1e0
 LO BND u_1_304 2e-1
 UP BND u_1_304 1e0
 LO BND u_1_305 2e-1
 UP BND u_1_305 1e0
 LO BND u_1_306 2e-1
 UP BND u_1_306 1e0
 LO BND u_1_307 2e-1
 UP BND u_1_307 1e0
 LO BND u_1_308 2e-1
 UP BND u_1_308 1e0
 LO BND u_1_309 2e-1
 UP BND u_1_309 1e0
 LO BND u_1_310 2e-1
 UP BND u_1_310 1e0
 LO BND u_1_311 2e-1
 UP BND u_1_311 1e0
 LO BND u_1_312 2e-1
 UP BND u_1_312 1e0
 LO BND u_1_313 2e-1
 UP BND u_1_313 1e0
 LO BND u_1_314 2e-1
 UP BND u_1_314 1e0
 LO BND u_1_315 2e-1
 UP BND u_1_315 1e0
 LO BND u_1_316 2e-1
 UP BND u_1_316 1e0
 LO BND u_1_317 2e-1
 UP BND u_1_317 1e0
 LO BND u_1_318 2e-1
 UP BND u_1_318 1e0
 LO BND u_1_319 2e-1
 UP BND u_1_319 1e0
 LO BND u_1_320 2e-1
 UP BND u_1_320 1e0
 LO BND u_1_321 2e-1
 UP BND u_1_321 1e0
 LO BND u_1_322 2e-1
 UP BND u_1_322 1e0
 LO BND u_1_323 2e-1
 UP BND u_1_323 1e0
 LO BND u_1_324 2e-1
 UP BND u_1_324 1e0
 LO BND u_1_325 2e-1
 UP BND u_1_325 1e0
 LO BND u_1_326 2e-1
 UP BND u_1_326 1e0
 LO BND u_1_327 2e-1
 UP BND u_1_327 1e0
 LO BND u_1_328 2e-1
 UP BND u_1_328 1e0
 LO BND u_1_329 2e-1
 UP BND u_1_329 1e0
 LO BND u_1_330 2e-1
 UP BND u_1_330 1e0
 LO BND u_1_331 2e-1
 UP BND u_1_331 1e0
 LO BND u_1_332 2e-1
 UP BND u_1_332 1e0
 LO BND u_1_333 2e-1
 UP BND u_1_333 1e0
 LO BND u_1_334 2e-1
 UP BND u_1_334 1e0
 LO BND u_1_335 2e-1
 UP BND u_1_335 1e0
 LO BND u_1_336 2e-1
 UP BND u_1_336 1e0
 LO BND u_1_337 2e-1
 UP BND u_1_337 1e0
 LO BND u_1_338 2e-1
 UP BND u_1_338 1e0
 LO BND u_1_339 2e-1
 UP BND u_1_339 1e0
 LO BND u_1_340 2e-1
 UP BND u_1_340 1e0
 LO BND u_1_341 2e-1
 UP BND u_1_341 1e0
 LO BND u_1_342 2e-1
 UP BND u_1_342 1e0
 LO BND u_1_343 2e-1
 UP BND u_1_343 1e0
 LO BND u_1_344 2e-1
 UP BND u_1_344 1e0
 LO BND u_1_345 2e-1
 UP BND u_1_345 1e0
 LO BND u_1_346 2e-1
 UP BND u_1_346 1e0
 LO BND u_1_347 2e-1
 UP BND u_1_347 1e0
 LO BND u_1_348 2e-1
 UP BND u_1_348 1e0
 LO BND u_1_349 2e-1
 UP BND u_1_349 1e0
 LO BND u_1_350 2e-1
 UP BND u_1_350 1e0
 LO BND u_1_351 2e-1
 UP BND u_1_351 1e0
 LO BND u_1_352 2e-1
 UP BND u_1_352 1e0
 LO BND u_1_353 2e-1
 UP BND u_1_353 1e0
 LO BND u_1_354 2e-1
 UP BND u_1_354 1e0
 LO BND u_1_355 2e-1
 UP BND u_1_355 1e0
 LO BND u_1_356 2e-1
 UP BND u_1_356 1e0
 LO BND u_1_357 2e-1
 UP BND u_1_357 1e0
 LO BND u_1_358 2e-1
 UP BND u_1_358 1e0
 LO BND u_1_359 2e-1
 UP BND u_1_359 1e0
 LO BND u_1_360 2e-1
 UP BND u_1_360 1e0
 LO BND u_1_361 2e-1
 UP BND u_1_361 1e0
 LO BND u_1_362 2e-1
 UP BND u_1_362 1e0
 LO BND u_1_363 2e-1
 UP BND u_1_363 1e0
 LO BND u_1_364 2e-1
 UP BND u_1_364 1e0
 LO BND u_1_365 2e-1
 UP BND u_1_365 1e0
 LO BND u_1_366 2e-1
 UP BND u_1_366 1e0
 LO BND u_1_367 2e-1
 UP BND u_1_367 1e0
 LO BND u_1_368 2e-1
 UP BND u_1_368 1e0
 LO BND u_1_369 2e-1
 UP BND u_1_369 1e0
 LO BND u_1_370 2e-1
 UP BND u_1_370 1e0
 LO BND u_1_371 2e-1
 UP BND u_1_371 1e0
 LO BND u_1_372 2e-1
 UP BND u_1_372 1e0
 LO BND u_1_373 2e-1
 UP BND u_1_373 1e0
 LO BND u_1_374 2e-1
 UP BND u_1_374 1e0
 LO BND u_1_375 2e-1
 UP BND u_1_375 1e0
 LO BND u_1_376 2e-1
 UP BND u_1_376 1e0
 LO BND u_1_377 2e-1
 UP BND u_1_377 1e0
 LO BND u_1_378 2e-1
 UP BND u_1_378 1e0
 LO BND u_1_379 2e-1
 UP BND u_1_379 1e0
 LO BND u_1_380 2e-1
 UP BND u_1_380 1e0
 LO BND u_1_381 2e-1
 UP BND u_1_381 1e0
 LO BND u_1_382 2e-1
 UP BND u_1_382 1e0
 LO BND u_1_383 2e-1
 UP BND u_1_383 1e0
 LO BND u_1_384 2e-1
 UP BND u_1_384 1e0
 LO BND u_1_385 2e-1
 UP BND u_1_385 1e0
 LO BND u_1_386 2e-1
 UP BND u_1_386 1e0
 LO BND u_1_387 2e-1
 UP BND u_1_387 1e0
 LO BND u_1_388 2e-1
 UP BND u_1_388 1e0
 LO BND u_1_389 2e-1
 UP BND u_1_389 1e0
 LO BND u_1_390 2e-1
 UP BND u_1_390 1e0
 LO BND u_1_391 2e-1
 UP BND u_1_391 1e0
 LO BND u_1_392 2e-1
 UP BND u_1_392 1e0
 LO BND u_1_393 2e-1
 UP BND u_1_393 1e0
 LO BND u_1_394 2e-1
 UP BND u_1_394 1e0
 LO BND u_1_395 2e-1
 UP BND u_1_395 1e0
 LO BND u_1_396 2e-1
 UP BND u_1_396 1e0
 LO BND u_1_397 2e-1
 UP BND u_1_397 1e0
 LO BND u_1_398 2e-1
 UP BND u_1_398 1e0
 LO BND u_1_399 2e-1
 UP BND u_1_399 1e0
 LO BND u_1_400 2e-1
 UP BND u_1_400 1e0
 LO BND u_1_401 2e-1
 UP BND u_1_401 1e0
 LO BND u_1_402 2e-1
 UP BND u_1_402 1e0
 LO BND u_1_403 2e-1
 UP BND u_1_403 1e0
 LO BND u_1_404 2e-1
 UP BND u_1_404 1e0
 LO BND u_1_405 2e-1
 UP BND u_1_405 1e0
 LO BND u_1_406 2e-1
 UP BND u_1_406 1e0
 LO BND u_1_407 2e-1
 UP BND u_1_407 1e0
 LO BND u_1_408 2e-1
 UP BND u_1_408 1e0
 LO BND u_1_409 2e-1
 UP BND u_1_409 1e0
 LO BND u_1_410 2e-1
 UP BND u_1_410 1e0
 LO BND u_1_411 2e-1
 UP BND u_1_411 1e0
 LO BND u_1_412 2e-1
 UP BND u_1_412 1e0
 LO BND u_1_413 2e-1
 UP BND u_1_413 1e0
 LO BND u_1_414 2e-1
 UP BND u_1_414 1e0
 LO BND u_1_415 2e-1
 UP BND u_1_415 1e0
 LO BND u_1_416 2e-1
 UP BND u_1_416 1e0
 LO BND u_1_417 2e-1
 UP BND u_1_417 1e0
 LO BND u_1_418 2e-1
 UP BND u_1_418 1e0
 LO BND u_1_419 2e-1
 UP BND u_1_419 1e0
 LO BND u_1_420 2e-1
 UP BND u_1_420 1e0
 LO BND u_1_421 2e-1
 UP BND u_1_421 1e0
 LO BND u_1_422 2e-1
 UP BND u_1_422 1e0
 LO BND u_1_423 2e-1
 UP BND u_1_423 1e0
 LO BND u_1_424 2e-1
 UP BND u_1_424 1e0
 LO BND u_1_425 2e-1
 UP BND u_1_425 1e0
 LO BND u_1_426 2e-1
 UP BND u_1_426 1e0
 LO BND u_1_427 2e-1
 UP BND u_1_427 1e0
 LO BND u_1_428 2e-1
 UP BND u_1_428 1e0
 LO BND u_1_429 2e-1
 UP BND u_1_429 1e0
 LO BND u_1_430 2e-1
 UP BND u_1_430 1e0
 LO BND u_1_431 2e-1
 UP BND u_1_431 1e0
 LO BND u_1_432 2e-1
 UP BND u_1_432 1e0
 LO BND u_1_433 2e-1
 UP BND u_1_433 1e0
 LO BND u_1_434 2e-1
 UP BND u_1_434 1e0
 LO BND u_1_435 2e-1
 UP BND u_1_435 1e0
 LO BND u_1_436 2e-1
 UP BND u_1_436 1e0
 LO BND u_1_437 2e-1
 UP BND u_1_437 1e0
 LO BND u_1_438 2e-1
 UP BND u_1_438 1e0
 LO BND u_1_439 2e-1
 UP BND u_1_439 1e0
 LO BND u_1_440 2e-1
 UP BND u_1_440 1e0
 LO BND u_1_441 2e-1
 UP BND u_1_441 1e0
 LO BND u_1_442 2e-1
 UP BND u_1_442 1e0
 LO BND u_1_443 2e-1
 UP BND u_1_443 1e0
 LO BND u_1_444 2e-1
 UP BND u_1_444 1e0
 LO BND u_1_445 2e-1
 UP BND u_1_445 1e0
 LO BND u_1_446 2e-1
 UP BND u_1_446 1e0
 LO BND u_1_447 2e-1
 UP BND u_1_447 1e0
 LO BND u_1_448 2e-1
 UP BND u_1_448 1e0
 LO BND u_1_449 2e-1
 UP BND u_1_449 1e0
 LO BND u_1_450 2e-1
 UP BND u_1_450 1e0
 LO BND u_1_451 2e-1
 UP BND u_1_451 1e0
 LO BND u_1_452 2e-1
 UP BND u_1_452 1e0
 LO BND u_1_453 2e-1
 UP BND u_1_453 1e0
 LO BND u_1_454 2e-1
 UP BND u_1_454 1e0
 LO BND u_1_455 2e-1
 UP BND u_1_455 1e0
 LO BND u_1_456 2e-1
 UP BND u_1_456 1e0
 LO BND u_1_457 2e-1
 UP BND u_1_457 1e0
 LO BND u_1_458 2e-1
 UP BND u_1_458 1e0
 LO BND u_1_459 2e-1
 UP BND u_1_459 1e0
 LO BND u_1_460 2e-1
 UP BND u_1_460 1e0
 LO BND u_1_461 2e-1
 UP BND u_1_461 1e0
 LO BND u_1_462 2e-1
 UP BND u_1_462 1e0
 LO BND u_1_463 2e-1
 UP BND u_1_463 1e0
 LO BND u_1_464 2e-1
 UP BND u_1_464 1e0
 LO BND u_1_465 2e-1
 UP BND u_1_465 1e0
 LO BND u_1_466 2e-1
 UP BND u_1_466 1e0
 LO BND u_1_467 2e-1
 UP BND u_1_467 1e0
 LO BND u_1_468 2e-1
 UP BND u_1_468 1e0
 LO BND u_1_469 2e-1
 UP BND u_1_469 1e0
 LO BND u_1_470 2e-1
 UP BND u_1_470 1e0
 LO BND u_1_471 2e-1
 UP BND u_1_471 1e0
 LO BND u_1_472 2e-1
 UP BND u_1_472 1e0
 LO BND u_1_473 2e-1
 UP BND u_1_473 1e0
 LO BND u_1_474 2e-1
 UP BND u_1_474 1e0
 LO BND u_1_475 2e-1
 UP BND u_1_475 1e0
 LO BND u_1_476 2e-1
 UP BND u_1_476 1e0
 LO BND u_1_477 2e-1
 UP BND u_1_477 1e0
 LO BND u_1_478 2e-1
 UP BND u_1_478 1e0
 LO BND u_1_479 2e-1
 UP BND u_1_479 1e0
 LO BND u_1_480 2e-1
 UP BND u_1_480 1e0
 LO BND u_1_481 2e-1
 UP BND u_1_481 1e0
 LO BND u_1_482 2e-1
 UP BND u_1_482 1e0
 LO BND u_1_483 2e-1
 UP BND u_1_483 1e0
 LO BND u_1_484 2e-1
 UP BND u_1_484 1e0
 LO BND u_1_485 2e-1
 UP BND u_1_485 1e0
 LO BND u_1_486 2e-1
 UP BND u_1_486 1e0
 LO BND u_1_487 2e-1
 UP BND u_1_487 1e0
 LO BND u_1_488 2e-1
 UP BND u_1_488 1e0
 LO BND u_1_489 2e-1
 UP BND u_1_489 1e0
 LO BND u_1_490 2e-1
 UP BND u_1_490 1e0
 LO BND u_1_491 2e-1
 UP BND u_1_491 1e0
 LO BND u_1_492 2e-1
 UP BND u_1_492 1e0
 LO BND u_1_493 2e-1
 UP BND u_1_493 1e0
 LO BND u_1_494 2e-1
 UP BND u_1_494 1e0
 LO BND u_1_495 2e-1
 UP BND u_1_495 1e0
 LO BND u_1_496 2e-1
 UP BND u_1_496 1e0
 LO BND u_1_497 2e-1
 UP BND u_1_497 1e0
 LO BND u_1_498 2e-1
 UP BND u_1_498 1e0
 LO BND u_1_499 2e-1
 UP BND u_1_499 1e0
 LO BND u_1_500 2e-1
 UP BND u_1_500 1e0
 LO BND u_1_501 2e-1
 UP BND u_1_501 1e0
 LO BND u_1_502 2e-1
 UP BND u_1_502 1e0
 LO BND u_1_503 2e-1
 UP BND u_1_503 1e0
 LO BND u_1_504 2e-1
 UP BND u_1_504 1e0
 LO BND u_1_505 2e-1
 UP BND u_1_505 1e0
 LO BND u_1_506 2e-1
 UP BND u_1_506 1e0
 LO BND u_1_507 2e-1
 UP BND u_1_507 1e0
 LO BND u_1_508 2e-1
 UP BND u_1_508 1e0
 LO BND u_1_509 2e-1
 UP BND u_1_509 1e0
 LO BND u_1_510 2e-1
 UP BND u_1_510 1e0
 LO BND u_1_511 2e-1
 UP BND u_1_511 1e0
 LO BND u_1_512 2e-1
 UP BND u_1_512 1e0
 LO BND u_1_513 2e-1
 UP BND u_1_513 1e0
 LO BND u_1_514 2e-1
 UP BND u_1_514 1e0
 LO BND u_1_515 2e-1
 UP BND u_1_515 1e0
 LO BND u_1_516 2e-1
 UP BND u_1_516 1e0
 LO BND u_1_517 2e-1
 UP BND u_1_517 1e0
 LO BND u_1_518 2e-1
 UP BND u_1_518 1e0
 LO BND u_1_519 2e-1
 UP BND u_1_519 1e0
 LO BND u_1_520 2e-1
 UP BND u_1_520 1e0
 LO BND u_1_521 2e-1
 UP BND u_1_521 1e0
 LO BND u_1_522 2e-1
 UP BND u_1_522 1e0
 LO BND u_1_523 2e-1
 UP BND u_1_523 1e0
 LO BND u_1_524 2e-1
 UP BND u_1_524 1e0
 LO BND u_1_525 2e-1
 UP BND u_1_525 1e0
 LO BND u_1_526 2e-1
 UP BND u_1_526 1e0
 LO BND u_1_527 2e-1
 UP BND u_1_527 1e0
 LO BND u_1_528 2e-1
 UP BND u_1_528 1e0
 LO BND u_1_529 2e-1
 UP BND u_1_529 1e0
 LO BND u_1_530 2e-1
 UP BND u_1_530 1e0
 LO BND u_1_531 2e-1
 UP BND u_1_531 1e0
 LO BND u_1_532 2e-1
 UP BND u_1_532 1e0
 LO BND u_1_533 2e-1
 UP BND u_1_533 1e0
 LO BND u_1_534 2e-1
 UP BND u_1_534 1e0
 LO BND u_1_535 2e-1
 UP BND u_1_535 1e0
 LO BND u_1_536 2e-1
 UP BND u_1_536 1e0
 LO BND u_1_537 2e-1
 UP BND u_1_537 1e0
 LO BND u_1_538 2e-1
 UP BND u_1_538 1e0
 LO BND u_1_539 2e-1
 UP BND u_1_539 1e0
 LO BND u_1_540 2e-1
 UP BND u_1_540 1e0
 LO BND u_1_541 2e-1
 UP BND u_1_541 1e0
 LO BND u_1_542 2e-1
 UP BND u_1_542 1e0
 LO BND u_1_543 2e-1
 UP BND u_1_543 1e0
 LO BND u_1_544 2e-1
 UP BND u_1_544 1e0
 LO BND u_1_545 2e-1
 UP BND u_1_545 1e0
 LO BND u_1_546 2e-1
 UP BND u_1_546 1e0
 LO BND u_1_547 2e-1
 UP BND u_1_547 1e0
 LO BND u_1_548 2e-1
 UP BND u_1_548 1e0
 LO BND u_1_549 2e-1
 UP BND u_1_549 1e0
 LO BND u_1_550 2e-1
 UP BND u_1_550 1e0
 LO BND u_1_551 2e-1
 UP BND u_1_551 1e0
 LO BND u_1_552 2e-1
 UP BND u_1_552 1e0
 LO BND u_1_553 2e-1
 UP BND u_1_553 1e0
 LO BND u_1_554 2e-1
 UP BND u_1_554 1e0
 LO BND u_1_555 2e-1
 UP BND u_1_555 1e0
 LO BND u_1_556 2e-1
 UP BND u_1_556 1e0
 LO BND u_1_557 2e-1
 UP BND u_1_557 1e0
 LO BND u_1_558 2e-1
 UP BND u_1_558 1e0
 LO BND u_1_559 2e-1
 UP BND u_1_559 1e0
 LO BND u_1_560 2e-1
 UP BND u_1_560 1e0
 LO BND u_1_561 2e-1
 UP BND u_1_561 1e0
 LO BND u_1_562 2e-1
 UP BND u_1_562 1e0
 LO BND u_1_563 2e-1
 UP BND u_1_563 1e0
 LO BND u_1_564 2e-1
 UP BND u_1_564 1e0
 LO BND u_1_565 2e-1
 UP BND u_1_565 1e0
 LO BND u_1_566 2e-1
 UP BND u_1_566 1e0
 LO BND u_1_567 2e-1
 UP BND u_1_567 1e0
 LO BND u_1_568 2e-1
 UP BND u_1_568 1e0
 LO BND u_1_569 2e-1
 UP BND u_1_569 1e0
 LO BND u_1_570 2e-1
 UP BND u_1_570 1e0
 LO BND u_1_571 2e-1
 UP BND u_1_571 1e0
 LO BND u_1_572 2e-1
 UP BND u_1_572 1e0
 LO BND u_1_573 2e-1
 UP BND u_1_573 1e0
 LO BND u_1_574 2e-1
 UP BND u_1_574 1e0
 LO BND u_1_575 2e-1
 UP BND u_1_575 1e0
 LO BND u_1_576 2e-1
 UP BND u_1_576 1e0
 LO BND u_1_577 2e-1
 UP BND u_1_577 1e0
 LO BND u_1_578 2e-1
 UP BND u_1_578 1e0
 LO BND u_1_579 2e-1
 UP BND u_1_579 1e0
 LO BND u_1_580 2e-1
 UP BND u_1_580 1e0
 LO BND u_1_581 2e-1
 UP BND u_1_581 1e0
 LO BND u_1_582 2e-1
 UP BND u_1_582 1e0
 LO BND u_1_583 2e-1
 UP BND u_1_583 1e0
 LO BND u_1_584 2e-1
 UP BND u_1_584 1e0
 LO BND u_1_585 2e-1
 UP BND u_1_585 1e0
 LO BND u_1_586 2e-1
 UP BND u_1_586 1e0
 LO BND u_1_587 2e-1
 UP BND u_1_587 1e0
 LO BND u_1_588 2e-1
 UP BND u_1_588 1e0
 LO BND u_1_589 2e-1
 UP BND u_1_589 1e0
 LO BND u_1_590 2e-1
 UP BND u_1_590 1e0
 LO BND u_1_591 2e-1
 UP BND u_1_591 1e0
 LO BND u_1_592 2e-1
 UP BND u_1_592 1e0
 LO BND u_1_593 2e-1
 UP BND u_1_593 1e0
 LO BND u_1_594 2e-1
 UP BND u_1_594 1e0
 LO BND u_1_595 2e-1
 UP BND u_1_595 1e0
 LO BND u_1_596 2e-1
 UP BND u_1_596 1e0
 LO BND u_1_597 2e-1
 UP BND u_1_597 1e0
 LO BND u_1_598 2e-1
 UP BND u_1_598 1e0
 LO BND u_1_599 2e-1
 UP BND u_1_599 1e0
 LO BND u_1_600 2e-1
 UP BND u_1_600 1e0
 LO BND u_1_601 2e-1
 UP BND u_1_601 1e0
 LO BND u_1_602 2e-1
 UP BND u_1_602 1e0
 LO BND u_1_603 2e-1
 UP BND u_1_603 1e0
 LO BND u_1_604 2e-1
 UP BND u_1_604 1e0
 LO BND u_1_605 2e-1
 UP BND u_1_605 1e0
 LO BND u_1_606 2e-1
 UP BND u_1_606 1e0
 LO BND u_1_607 2e-1
 UP BND u_1_607 1e0
 LO BND u_1_608 2e-1
 UP BND u_1_608 1e0
 LO BND u_1_609 2e-1
 UP BND u_1_609 1e0
 LO BND u_1_610 2e-1
 UP BND u_1_610 1e0
 LO BND u_1_611 2e-1
 UP BND u_1_611 1e0
 LO BND u_1_612 2e-1
 UP BND u_1_612 1e0
 LO BND u_1_613 2e-1
 UP BND u_1_613 1e0
 LO BND u_1_614 2e-1
 UP BND u_1_614 1e0
 LO BND u_1_615 2e-1
 UP BND u_1_615 1e0
 LO BND u_1_616 2e-1
 UP BND u_1_616 1e0
 LO BND u_1_617 2e-1
 UP BND u_1_617 1e0
 LO BND u_1_618 2e-1
 UP BND u_1_618 1e0
 LO BND u_1_619 2e-1
 UP BND u_1_619 1e0
 LO BND u_1_620 2e-1
 UP BND u_1_620 1e0
 LO BND u_1_621 2e-1
 UP BND u_1_621 1e0
 LO BND u_1_622 2e-1
 UP BND u_1_622 1e0
 LO BND u_1_623 2e-1
 UP BND u_1_623 1e0
 LO BND u_1_624 2e-1
 UP BND u_1_624 1e0
 LO BND u_1_625 2e-1
 UP BND u_1_625 1e0
 LO BND u_1_626 2e-1
 UP BND u_1_626 1e0
 LO BND u_1_627 2e-1
 UP BND u_1_627 1e0
 LO BND u_1_628 2e-1
 UP BND u_1_628 1e0
 LO BND u_1_629 2e-1
 UP BND u_1_629 1e0
 LO BND u_1_630 2e-1
 UP BND u_1_630 1e0
 LO BND u_1_631 2e-1
 UP BND u_1_631 1e0
 LO BND u_1_632 2e-1
 UP BND u_1_632 1e0
 LO BND u_1_633 2e-1
 UP BND u_1_633 1e0
 LO BND u_1_634 2e-1
 UP BND u_1_634 1e0
 LO BND u_1_635 2e-1
 UP BND u_1_635 1e0
 LO BND u_1_636 2e-1
 UP BND u_1_636 1e0
 LO BND u_1_637 2e-1
 UP BND u_1_637 1e0
 LO BND u_1_638 2e-1
 UP BND u_1_638 1e0
 LO BND u_1_639 2e-1
 UP BND u_1_639 1e0
 LO BND u_1_640 2e-1
 UP BND u_1_640 1e0
 LO BND u_1_641 2e-1
 UP BND u_1_641 1e0
 LO BND u_1_642 2e-1
 UP BND u_1_642 1e0
 LO BND u_1_643 2e-1
 UP BND u_1_643 1e0
 LO BND u_1_644 2e-1
 UP BND u_1_644 1e0
 LO BND u_1_645 2e-1
 UP BND u_1_645 1e0
 LO BND u_1_646 2e-1
 UP BND u_1_646 1e0
 LO BND u_1_647 2e-1
 UP BND u_1_647 1e0
 LO BND u_1_648 2e-1
 UP BND u_1_648 1e0
 LO BND u_1_649 2e-1
 UP BND u_1_649 1e0
 LO BND u_1_650 2e-1
 UP BND u_1_650 1e0
 LO BND u_1_651 2e-1
 UP BND u_1_651 1e0
 LO BND u_1_652 2e-1
 UP BND u_1_652 1e0
 LO BND u_1_653 2e-1
 UP BND u_1_653 1e0
 LO BND u_1_654 2e-1
 UP BND u_1_654 1e0
 LO BND u_1_655 2e-1
 UP BND u_1_655 1e0
 LO BND u_1_656 2e-1
 UP BND u_1_656 1e0
 LO BND u_1_657 2e-1
 UP BND u_1_657 1e0
 LO BND u_1_658 2e-1
 UP BND u_1_658 1e0
 LO BND u_1_659 2e-1
 UP BND u_1_659 1e0
 LO BND u_1_660 2e-1
 UP BND u_1_660 1e0
 LO BND u_1_661 2e-1
 UP BND u_1_661 1e0
 LO BND u_1_662 2e-1
 UP BND u_1_662 1e0
 LO BND u_1_663 2e-1
 UP BND u_1_663 1e0
 LO BND u_1_664 2e-1
 UP BND u_1_664 1e0
 LO BND u_1_665 2e-1
 UP BND u_1_665 1e0
 LO BND u_1_666 2e-1
 UP BND u_1_666 1e0
 LO BND u_1_667 2e-1
 UP BND u_1_667 1e0
 LO BND u_1_668 2e-1
 UP BND u_1_668 1e0
 LO BND u_1_669 2e-1
 UP BND u_1_669 1e0
 LO BND u_1_670 2e-1
 UP BND u_1_670 1e0
 LO BND u_1_671 2e-1
 UP BND u_1_671 1e0
 LO BND u_1_672 2e-1
 UP BND u_1_672 1e0
 LO BND u_1_673 2e-1
 UP BND u_1_673 1e0
 LO BND u_1_674 2e-1
 UP BND u_1_674 1e0
 LO BND u_1_675 2e-1
 UP BND u_1_675 1e0
 LO BND u_1_676 2e-1
 UP BND u_1_676 1e0
 LO BND u_1_677 2e-1
 UP BND u_1_677 1e0
 LO BND u_1_678 2e-1
 UP BND u_1_678 1e0
 LO BND u_1_679 2e-1
 UP BND u_1_679 1e0
 LO BND u_1_680 2e-1
 UP BND u_1_680 1e0
 LO BND u_1_681 2e-1
 UP BND u_1_681 1e0
 LO BND u_1_682 2e-1
 UP BND u_1_682 1e0
 LO BND u_1_683 2e-1
 UP BND u_1_683 1e0
 LO BND u_1_684 2e-1
 UP BND u_1_684 1e0
 LO BND u_1_685 2e-1
 UP BND u_1_685 1e0
 LO BND u_1_686 2e-1
 UP BND u_1_686 1e0
 LO BND u_1_687 2e-1
 UP BND u_1_687 1e0
 LO BND u_1_688 2e-1
 UP BND u_1_688 1e0
 LO BND u_1_689 2e-1
 UP BND u_1_689 1e0
 LO BND u_1_690 2e-1
 UP BND u_1_690 1e0
 LO BND u_1_691 2e-1
 UP BND u_1_691 1e0
 LO BND u_1_692 2e-1
 UP BND u_1_692 1e0
 LO BND u_1_693 2e-1
 UP BND u_1_693 1e0
 LO BND u_1_694 2e-1
 UP BND u_1_694 1e0
 LO BND u_1_695 2e-1
 UP BND u_1_695 1e0
 LO BND u_1_696 2e-1
 UP BND u_1_696 1e0
 LO BND u_1_697 2e-1
 UP BND u_1_697 1e0
 LO BND u_1_698 2e-1
 UP BND u_1_698 1e0
 LO BND u_1_699 2e-1
 UP BND u_1_699 1e0
 LO BND u_2_1 2e-1
 UP BND u_2_1 1e0
 LO BND u_2_2 2e-1
 UP BND u_2_2 1e0
 LO BND u_2_3 2e-1
 UP BND u_2_3 1e0
 LO BND u_2_4 2e-1
 UP BND u_2_4 1e0
 LO BND u_2_5 2e-1
 UP BND u_2_5 1e0
 LO BND u_2_6 2e-1
 UP BND u_2_6 1e0
 LO BND u_2_7 2e-1
 UP BND u_2_7 1e0
 LO BND u_2_8 2e-1
 UP BND u_2_8 1e0
 LO BND u_2_9 2e-1
 UP BND u_2_9 1e0
 LO BND u_2_10 2e-1
 UP BND u_2_10 1e0
 LO BND u_2_11 2e-1
 UP BND u_2_11 1e0
 LO BND u_2_12 2e-1
 UP BND u_2_12 1e0
 LO BND u_2_13 2e-1
 UP BND u_2_13 1e0
 LO BND u_2_14 2e-1
 UP BND u_2_14 1e0
 LO BND u_2_15 2e-1
 UP BND u_2_15 1e0
 LO BND u_2_16 2e-1
 UP BND u_2_16 1e0
 LO BND u_2_17 2e-1
 UP BND u_2_17 1e0
 LO BND u_2_18 2e-1
 UP BND u_2_18 1e0
 LO BND u_2_19 2e-1
 UP BND u_2_19 1e0
 LO BND u_2_20 2e-1
 UP BND u_2_20 1e0
 LO BND u_2_21 2e-1
 UP BND u_2_21 1e0
 LO BND u_2_22 2e-1
 UP BND u_2_22 1e0
 LO BND u_2_23 2e-1
 UP BND u_2_23 1e0
 LO BND u_2_24 2e-1
 UP BND u_2_24 1e0
 LO BND u_2_25 2e-1
 UP BND u_2_25 1e0
 LO BND u_2_26 2e-1
 UP BND u_2_26 1e0
 LO BND u_2_27 2e-1
 UP BND u_2_27 1e0
 LO BND u_2_28 2e-1
 UP BND u_2_28 1e0
 LO BND u_2_29 2e-1
 UP BND u_2_29 1e0
 LO BND u_2_30 2e-1
 UP BND u_2_30 1e0
 LO BND u_2_31 2e-1
 UP BND u_2_31 1e0
 LO BND u_2_32 2e-1
 UP BND u_2_32 1e0
 LO BND u_2_33 2e-1
 UP BND u_2_33 1e0
 LO BND u_2_34 2e-1
 UP BND u_2_34 1e0
 LO BND u_2_35 2e-1
 UP BND u_2_35 1e0
 LO BND u_2_36 2e-1
 UP BND u_2_36 1e0
 LO BND u_2_37 2e-1
 UP BND u_2_37 1e0
 LO BND u_2_38 2e-1
 UP BND u_2_38 1e0
 LO BND u_2_39 2e-1
 UP BND u_2_39 1e0
 LO BND u_2_40 2e-1
 UP BND u_2_40 1e0
 LO BND u_2_41 2e-1
 UP BND u_2_41 1e0
 LO BND u_2_42 2e-1
 UP BND u_2_42 1e0
 LO BND u_2_43 2e-1
 UP BND u_2_43 1e0
 LO BND u_2_44 2e-1
 UP BND u_2_44 1e0
 LO BND u_2_45 2e-1
 UP BND u_2_45 1e0
 LO BND u_2_46 2e-1
 UP BND u_2_46 1e0
 LO BND u_2_47 2e-1
 UP BND u_2_47 1e0
 LO BND u_2_48 2e-1
 UP BND u_2_48 1e0
 LO BND u_2_49 2e-1
 UP BND u_2_49 1e0
 LO BND u_2_50 2e-1
 UP BND u_2_50 1e0
 LO BND u_2_51 2e-1
 UP BND u_2_51 1e0
 LO BND u_2_52 2e-1
 UP BND u_2_52 1e0
 LO BND u_2_53 2e-1
 UP BND u_2_53 1e0
 LO BND u_2_54 2e-1
 UP BND u_2_54 1e0
 LO BND u_2_55 2e-1
 UP BND u_2_55 1e0
 LO BND u_2_56 2e-1
 UP BND u_2_56 1e0
 LO BND u_2_57 2e-1
 UP BND u_2_57 1e0
 LO BND u_2_58 2e-1
 UP BND u_2_58 1e0
 LO BND u_2_59 2e-1
 UP BND u_2_59 1e0
 LO BND u_2_60 2e-1
 UP BND u_2_60 1e0
 LO BND u_2_61 2e-1
 UP BND u_2_61 1e0
 LO BND u_2_62 2e-1
 UP BND u_2_62 1e0
 LO BND u_2_63 2e-1
 UP BND u_2_63 1e0
 LO BND u_2_64 2e-1
 UP BND u_2_64 1e0
 LO BND u_2_65 2e-1
 UP BND u_2_65 1e0
 LO BND u_2_66 2e-1
 UP BND u_2_66 1e0
 LO BND u_2_67 2e-1
 UP BND u_2_67 1e0
 LO BND u_2_68 2e-1
 UP BND u_2_68 1e0
 LO BND u_2_69 2e-1
 UP BND u_2_69 1e0
 LO BND u_2_70 2e-1
 UP BND u_2_70 1e0
 LO BND u_2_71 2e-1
 UP BND u_2_71 1e0
 LO BND u_2_72 2e-1
 UP BND u_2_72 1e0
 LO BND u_2_73 2e-1
 UP BND u_2_73 1e0
 LO BND u_2_74 2e-1
 UP BND u_2_74 1e0
 LO BND u_2_75 2e-1
 UP BND u_2_75 1e0
 LO BND u_2_76 2e-1
 UP BND u_2_76 1e0
 LO BND u_2_77 2e-1
 UP BND u_2_77 1e0
 LO BND u_2_78 2e-1
 UP BND u_2_78 1e0
 LO BND u_2_79 2e-1
 UP BND u_2_79 1e0
 LO BND u_2_80 2e-1
 UP BND u_2_80 1e0
 LO BND u_2_81 2e-1
 UP BND u_2_81 1e0
 LO BND u_2_82 2e-1
 UP BND u_2_82 1e0
 LO BND u_2_83 2e-1
 UP BND u_2_83 1e0
 LO BND u_2_84 2e-1
 UP BND u_2_84 1e0
 LO BND u_2_85 2e-1
 UP BND u_2_85 1e0
 LO BND u_2_86 2e-1
 UP BND u_2_86 1e0
 LO BND u_2_87 2e-1
 UP BND u_2_87 1e0
 LO BND u_2_88 2e-1
 UP BND u_2_88 1e0
 LO BND u_2_89 2e-1
 UP BND u_2_89 1e0
 LO BND u_2_90 2e-1
 UP BND u_2_90 1e0
 LO BND u_2_91 2e-1
 UP BND u_2_91 1e0
 LO BND u_2_92 2e-1
 UP BND u_2_92 1e0
 LO BND u_2_93 2e-1
 UP BND u_2_93 1e0
 LO BND u_2_94 2e-1
 UP BND u_2_94 1e0
 LO BND u_2_95 2e-1
 UP BND u_2_95 1e0
 LO BND u_2_96 2e-1
 UP BND u_2_96 1e0
 LO BND u_2_97 2e-1
 UP BND u_2_97 1e0
 LO BND u_2_98 2e-1
 UP BND u_2_98 1e0
 LO BND u_2_99 2e-1
 UP BND u_2_99 1e0
 LO BND u_2_100 2e-1
 UP BND u_2_100 1e0
 LO BND u_2_101 2e-1
 UP BND u_2_101 1e0
 LO BND u_2_102 2e-1
 UP BND u_2_102 1e0
 LO BND u_2_103 2e-1
 UP BND u_2_103 1e0
 LO BND u_2_104 2e-1
 UP BND u_2_104 1e0
 LO BND u_2_105 2e-1
 UP BND u_2_105 1e0
 LO BND u_2_106 2e-1
 UP BND u_2_106 1e0
 LO BND u_2_107 2e-1
 UP BND u_2_107 1e0
 LO BND u_2_108 2e-1
 UP BND u_2_108 1e0
 LO BND u_2_109 2e-1
 UP BND u_2_109 1e0
 LO BND u_2_110 2e-1
 UP BND u_2_110 1e0
 LO BND u_2_111 2e-1
 UP BND u_2_111 1e0
 LO BND u_2_112 2e-1
 UP BND u_2_112 1e0
 LO BND u_2_113 2e-1
 UP BND u_2_113 1e0
 LO BND u_2_114 2e-1
 UP BND u_2_114 1e0
 LO BND u_2_115 2e-1
 UP BND u_2_115 1e0
 LO BND u_2_116 2e-1
 UP BND u_2_116 1e0
 LO BND u_2_117 2e-1
 UP BND u_2_117 1e0
 LO BND u_2_118 2e-1
 UP BND u_2_118 1e0
 LO BND u_2_119 2e-1
 UP BND u_2_119 1e0
 LO BND u_2_120 2e-1
 UP BND u_2_120 1e0
 LO BND u_2_121 2e-1
 UP BND u_2_121 1e0
 LO BND u_2_122 2e-1
 UP BND u_2_122 1e0
 LO BND u_2_123 2e-1
 UP BND u_2_123 1e0
 LO BND u_2_124 2e-1
 UP BND u_2_124 1e0
 LO BND u_2_125 2e-1
 UP BND u_2_125 1e0
 LO BND u_2_126 2e-1
 UP BND u_2_126 1e0
 LO BND u_2_127 2e-1
 UP BND u_2_127 1e0
 LO BND u_2_128 2e-1
 UP BND u_2_128 1e0
 LO BND u_2_129 2e-1
 UP BND u_2_129 1e0
 LO BND u_2_130 2e-1
 UP BND u_2_130 1e0
 LO BND u_2_131 2e-1
 UP BND u_2_131 1e0
 LO BND u_2_132 2e-1
 UP BND u_2_132 1e0
 LO BND u_2_133 2e-1
 UP BND u_2_133 1e0
 LO BND u_2_134 2e-1
 UP BND u_2_134 1e0
 LO BND u_2_135 2e-1
 UP BND u_2_135 1e0
 LO BND u_2_136 2e-1
 UP BND u_2_136 1e0
 LO BND u_2_137 2e-1
 UP BND u_2_137 1e0
 LO BND u_2_138 2e-1
 UP BND u_2_138 1e0
 LO BND u_2_139 2e-1
 UP BND u_2_139 1e0
 LO BND u_2_140 2e-1
 UP BND u_2_140 1e0
 LO BND u_2_141 2e-1
 UP BND u_2_141 1e0
 LO BND u_2_142 2e-1
 UP BND u_2_142 1e0
 LO BND u_2_143 2e-1
 UP BND u_2_143 1e0
 LO BND u_2_144 2e-1
 UP BND u_2_144 1e0
 LO BND u_2_145 2e-1
 UP BND u_2_145 1e0
 LO BND u_2_146 2e-1
 UP BND u_2_146 1e0
 LO BND u_2_147 2e-1
 UP BND u_2_147 1e0
 LO BND u_2_148 2e-1
 UP BND u_2_148 1e0
 LO BND u_2_149 2e-1
 UP BND u_2_149 1e0
 LO BND u_2_150 2e-1
 UP BND u_2_150 1e0
 LO BND u_2_151 2e-1
 UP BND u_2_151 1e0
 LO BND u_2_152 2e-1
 UP BND u_2_152 1e0
 LO BND u_2_153 2e-1
 UP BND u_2_153 1e0
 LO BND u_2_154 2e-1
 UP BND u_2_154 1e0
 LO BND u_2_155 2e-1
 UP BND u_2_155 1e0
 LO BND u_2_156 2e-1
 UP BND u_2_156 1e0
 LO BND u_2_157 2e-1
 UP BND u_2_157 1e0
 LO BND u_2_158 2e-1
 UP BND u_2_158 1e0
 LO BND u_2_159 2e-1
 UP BND u_2_159 1e0
 LO BND u_2_160 2e-1
 UP BND u_2_160 1e0
 LO BND u_2_161 2e-1
 UP BND u_2_161 1e0
 LO BND u_2_162 2e-1
 UP BND u_2_162 1e0
 LO BND u_2_163 2e-1
 UP BND u_2_163 1e0
 LO BND u_2_164 2e-1
 UP BND u_2_164 1e0
 LO BND u_2_165 2e-1
 UP BND u_2_165 1e0
 LO BND u_2_166 2e-1
 UP BND u_2_166 1e0
 LO BND u_2_167 2e-1
 UP BND u_2_167 1e0
 LO BND u_2_168 2e-1
 UP BND u_2_168 1e0
 LO BND u_2_169 2e-1
 UP BND u_2_169 1e0
 LO BND u_2_170 2e-1
 UP BND u_2_170 1e0
 LO BND u_2_171 2e-1
 UP BND u_2_171 1e0
 LO BND u_2_172 2e-1
 UP BND u_2_172 1e0
 LO BND u_2_173 2e-1
 UP BND u_2_173 1e0
 LO BND u_2_174 2e-1
 UP BND u_2_174 1e0
 LO BND u_2_175 2e-1
 UP BND u_2_175 1e0
 LO BND u_2_176 2e-1
 UP BND u_2_176 1e0
 LO BND u_2_177 2e-1
 UP BND u_2_177 1e0
 LO BND u_2_178 2e-1
 UP BND u_2_178 1e0
 LO BND u_2_179 2e-1
 UP BND u_2_179 1e0
 LO BND u_2_180 2e-1
 UP BND u_2_180 1e0
 LO BND u_2_181 2e-1
 UP BND u_2_181 1e0
 LO BND u_2_182 2e-1
 UP BND u_2_182 1e0
 LO BND u_2_183 2e-1
 UP BND u_2_183 1e0
 LO BND u_2_184 2e-1
 UP BND u_2_184 1e0
 LO BND u_2_185 2e-1
 UP BND u_2_185 1e0
 LO BND u_2_186 2e-1
 UP BND u_2_186 1e0
 LO BND u_2_187 2e-1
 UP BND u_2_187 1e0
 LO BND u_2_188 2e-1
 UP BND u_2_188 1e0
 LO BND u_2_189 2e-1
 UP BND u_2_189 1e0
 LO BND u_2_190 2e-1
 UP BND u_2_190 1e0
 LO BND u_2_191 2e-1
 UP BND u_2_191 1e0
 LO BND u_2_192 2e-1
 UP BND u_2_192 1e0
 LO BND u_2_193 2e-1
 UP BND u_2_193 1e0
 LO BND u_2_194 2e-1
 UP BND u_2_194 1e0
 LO BND u_2_195 2e-1
 UP BND u_2_195 1e0
 LO BND u_2_196 2e-1
 UP BND u_2_196 1e0
 LO BND u_2_197 2e-1
 UP BND u_2_197 1e0
 LO BND u_2_198 2e-1
 UP BND u_2_198 1e0
 LO BND u_2_199 2e-1
 UP BND u_2_199 1e0
 LO BND u_2_200 2e-1
 UP BND u_2_200 1e0
 LO BND u_2_201 2e-1
 UP BND u_2_201 1e0
 LO BND u_2_202 2e-1
 UP BND u_2_202 1e0
 LO BND u_2_203 2e-1
 UP BND u_2_203 1e0
 LO BND u_2_204 2e-1
 UP BND u_2_204 1e0
 LO BND u_2_205 2e-1
 UP BND u_2_205 1e0
 LO BND u_2_206 2e-1
 UP BND u_2_206 1e0
 LO BND u_2_207 2e-1
 UP BND u_2_207 1e0
 LO BND u_2_208 2e-1
 UP BND u_2_208 1e0
 LO BND u_2_209 2e-1
 UP BND u_2_209 1e0
 LO BND u_2_210 2e-1
 UP BND u_2_210 1e0
 LO BND u_2_211 2e-1
 UP BND u_2_211 1e0
 LO BND u_2_212 2e-1
 UP BND u_2_212 1e0
 LO BND u_2_213 2e-1
 UP BND u_2_213 1e0
 LO BND u_2_214 2e-1
 UP BND u_2_214 1e0
 LO BND u_2_215 2e-1
 UP BND u_2_215 1e0
 LO BND u_2_216 2e-1
 UP BND u_2_216 1e0
 LO BND u_2_217 2e-1
 UP BND u_2_217 1e0
 LO BND u_2_218 2e-1
 UP BND u_2_218 1e0
 LO BND u_2_219 2e-1
 UP BND u_2_219 1e0
 LO BND u_2_220 2e-1
 UP BND u_2_220 1e0
 LO BND u_2_221 2e-1
 UP BND u_2_221 1e0
 LO BND u_2_222 2e-1
 UP BND u_2_222 1e0
 LO BND u_2_223 2e-1
 UP BND u_2_223 1e0
 LO BND u_2_224 2e-1
 UP BND u_2_224 1e0
 LO BND u_2_225 2e-1
 UP BND u_2_225 1e0
 LO BND u_2_226 2e-1
 UP BND u_2_226 1e0
 LO BND u_2_227 2e-1
 UP BND u_2_227 1e0
 LO BND u_2_228 2e-1
 UP BND u_2_228 1e0
 LO BND u_2_229 2e-1
 UP BND u_2_229 1e0
 LO BND u_2_230 2e-1
 UP BND u_2_230 1e0
 LO BND u_2_231 2e-1
 UP BND u_2_231 1e0
 LO BND u_2_232 2e-1
 UP BND u_2_232 1e0
 LO BND u_2_233 2e-1
 UP BND u_2_233 1e0
 LO BND u_2_234 2e-1
 UP BND u_2_234 1e0
 LO BND u_2_235 2e-1
 UP BND u_2_235 1e0
 LO BND u_2_236 2e-1
 UP BND u_2_236 1e0
 LO BND u_2_237 2e-1
 UP BND u_2_237 1e0
 LO BND u_2_238 2e-1
 UP BND u_2_238 1e0
 LO BND u_2_239 2e-1
 UP BND u_2_239 1e0
 LO BND u_2_240 2e-1
 UP BND u_2_240 1e0
 LO BND u_2_241 2e-1
 UP BND u_2_241 1e0
 LO BND u_2_242 2e-1
 UP BND u_2_242 1e0
 LO BND u_2_243 2e-1
 UP BND u_2_243 1e0
 LO BND u_2_244 2e-1
 UP BND u_2_244 1e0
 LO BND u_2_245 2e-1
 UP BND u_2_245 1e0
 LO BND u_2_246 2e-1
 UP BND u_2_246 1e0
 LO BND u_2_247 2e-1
 UP BND u_2_247 1e0
 LO BND u_2_248 2e-1
 UP BND u_2_248 1e0
 LO BND u_2_249 2e-1
 UP BND u_2_249 1e0
 LO BND u_2_250 2e-1
 UP BND u_2_250 1e0
 LO BND u_2_251 2e-1
 UP BND u_2_251 1e0
 LO BND u_2_252 2e-1
 UP BND u_2_252 1e0
 LO BND u_2_253 2e-1
 UP BND u_2_253 1e0
 LO BND u_2_254 2e-1
 UP BND u_2_254 1e0
 LO BND u_2_255 2e-1
 UP BND u_2_255 1e0
 LO BND u_2_256 2e-1
 UP BND u_2_256 1e0
 LO BND u_2_257 2e-1
 UP BND u_2_257 1e0
 LO BND u_2_258 2e-1
 UP BND u_2_258 1e0
 LO BND u_2_259 2e-1
 UP BND u_2_259 1e0
 LO BND u_2_260 2e-1
 UP BND u_2_260 1e0
 LO BND u_2_261 2e-1
 UP BND u_2_261 1e0
 LO BND u_2_262 2e-1
 UP BND u_2_262 1e0
 LO BND u_2_263 2e-1
 UP BND u_2_263 1e0
 LO BND u_2_264 2e-1
 UP BND u_2_264 1e0
 LO BND u_2_265 2e-1
 UP BND u_2_265 1e0
 LO BND u_2_266 2e-1
 UP BND u_2_266 1e0
 LO BND u_2_267 2e-1
 UP BND u_2_267 1e0
 LO BND u_2_268 2e-1
 UP BND u_2_268 1e0
 LO BND u_2_269 2e-1
 UP BND u_2_269 1e0
 LO BND u_2_270 2e-1
 UP BND u_2_270 1e0
 LO BND u_2_271 2e-1
 UP BND u_2_271 1e0
 LO BND u_2_272 2e-1
 UP BND u_2_272 1e0
 LO BND u_2_273 2e-1
 UP BND u_2_273 1e0
 LO BND u_2_274 2e-1
 UP BND u_2_274 1e0
 LO BND u_2_275 2e-1
 UP BND u_2_275 1e0
 LO BND u_2_276 2e-1
 UP BND u_2_276 1e0
 LO BND u_2_277 2e-1
 UP BND u_2_277 1e0
 LO BND u_2_278 2e-1
 UP BND u_2_278 1e0
 LO BND u_2_279 2e-1
 UP BND u_2_279 1e0
 LO BND u_2_280 2e-1
 UP BND u_2_280 1e0
 LO BND u_2_281 2e-1
 UP BND u_2_281 1e0
 LO BND u_2_282 2e-1
 UP BND u_2_282 1e0
 LO BND u_2_283 2e-1
 UP BND u_2_283 1e0
 LO BND u_2_284 2e-1
 UP BND u_2_284 1e0
 LO BND u_2_285 2e-1
 UP BND u_2_285 1e0
 LO BND u_2_286 2e-1
 UP BND u_2_286 1e0
 LO BND u_2_287 2e-1
 UP BND u_2_287 1e0
 LO BND u_2_288 2e-1
 UP BND u_2_288 1e0
 LO BND u_2_289 2e-1
 UP BND u_2_289 1e0
 LO BND u_2_290 2e-1
 UP BND u_2_290 1e0
 LO BND u_2_291 2e-1
 UP BND u_2_291 1e0
 LO BND u_2_292 2e-1
 UP BND u_2_292 1e0
 LO BND u_2_293 2e-1
 UP BND u_2_293 1e0
 LO BND u_2_294 2e-1
 UP BND u_2_294 1e0
 LO BND u_2_295 2e-1
 UP BND u_2_295 1e0
 LO BND u_2_296 2e-1
 UP BND u_2_296 1e0
 LO BND u_2_297 2e-1
 UP BND u_2_297 1e0
 LO BND u_2_298 2e-1
 UP BND u_2_298 1e0
 LO BND u_2_299 2e-1
 UP BND u_2_299 1e0
 LO BND u_2_300 2e-1
 UP BND u_2_300 1e0
 LO BND u_2_301 2e-1
 UP BND u_2_301 1e0
 LO BND u_2_302 2e-1
 UP BND u_2_302 1e0
 LO BND u_2_303 2e-1
 UP BND u_2_303 1e0
 LO BND u_2_304 2e-1
 UP BND u_2_304 1e0
 LO BND u_2_305 2e-1
 UP BND u_2_305 1e0
 LO BND u_2_306 2e-1
 UP BND u_2_306 1e0
 LO BND u_2_307 2e-1
 UP BND u_2_307 1e0
 LO BND u_2_308 2e-1
 UP BND u_2_308 1e0
 LO BND u_2_309 2e-1
 UP BND u_2_309 1e0
 LO BND u_2_310 2e-1
 UP BND u_2_310 1e0
 LO BND u_2_311 2e-1
 UP BND u_2_311 1e0
 LO BND u_2_312 2e-1
 UP BND u_2_312 1e0
 LO BND u_2_313 2e-1
 UP BND u_2_313 1e0
 LO BND u_2_314 2e-1
 UP BND u_2_314 1e0
 LO BND u_2_315 2e-1
 UP BND u_2_315 1e0
 LO BND u_2_316 2e-1
 UP BND u_2_316 1e0
 LO BND u_2_317 2e-1
 UP BND u_2_317 1e0
 LO BND u_2_318 2e-1
 UP BND u_2_318 1e0
 LO BND u_2_319 2e-1
 UP BND u_2_319 1e0
 LO BND u_2_320 2e-1
 UP BND u_2_320 1e0
 LO BND u_2_321 2e-1
 UP BND u_2_321 1e0
 LO BND u_2_322 2e-1
 UP BND u_2_322 1e0
 LO BND u_2_323 2e-1
 UP BND u_2_323 1e0
 LO BND u_2_324 2e-1
 UP BND u_2_324 1e0
 LO BND u_2_325 2e-1
 UP BND u_2_325 1e0
 LO BND u_2_326 2e-1
 UP BND u_2_326 1e0
 LO BND u_2_327 2e-1
 UP BND u_2_327 1e0
 LO BND u_2_328 2e-1
 UP BND u_2_328 1e0
 LO BND u_2_329 2e-1
 UP BND u_2_329 1e0
 LO BND u_2_330 2e-1
 UP BND u_2_330 1e0
 LO BND u_2_331 2e-1
 UP BND u_2_331 1e0
 LO BND u_2_332 2e-1
 UP BND u_2_332 1e0
 LO BND u_2_333 2e-1
 UP BND u_2_333 1e0
 LO BND u_2_334 2e-1
 UP BND u_2_334 1e0
 LO BND u_2_335 2e-1
 UP BND u_2_335 1e0
 LO BND u_2_336 2e-1
 UP BND u_2_336 1e0
 LO BND u_2_337 2e-1
 UP BND u_2_337 1e0
 LO BND u_2_338 2e-1
 UP BND u_2_338 1e0
 LO BND u_2_339 2e-1
 UP BND u_2_339 1e0
 LO BND u_2_340 2e-1
 UP BND u_2_340 1e0
 LO BND u_2_341 2e-1
 UP BND u_2_341 1e0
 LO BND u_2_342 2e-1
 UP BND u_2_342 1e0
 LO BND u_2_343 2e-1
 UP BND u_2_343 1e0
 LO BND u_2_344 2e-1
 UP BND u_2_344 1e0
 LO BND u_2_345 2e-1
 UP BND u_2_345 1e0
 LO BND u_2_346 2e-1
 UP BND u_2_346 1e0
 LO BND u_2_347 2e-1
 UP BND u_2_347 1e0
 LO BND u_2_348 2e-1
 UP BND u_2_348 1e0
 LO BND u_2_349 2e-1
 UP BND u_2_349 1e0
 LO BND u_2_350 2e-1
 UP BND u_2_350 1e0
 LO BND u_2_351 2e-1
 UP BND u_2_351 1e0
 LO BND u_2_352 2e-1
 UP BND u_2_352 1e0
 LO BND u_2_353 2e-1
 UP BND u_2_353 1e0
 LO BND u_2_354 2e-1
 UP BND u_2_354 1e0
 LO BND u_2_355 2e-1
 UP BND u_2_355 1e0
 LO BND u_2_356 2e-1
 UP BND u_2_356 1e0
 LO BND u_2_357 2e-1
 UP BND u_2_357 1e0
 LO BND u_2_358 2e-1
 UP BND u_2_358 1e0
 LO BND u_2_359 2e-1
 UP BND u_2_359 1e0
 LO BND u_2_360 2e-1
 UP BND u_2_360 1e0
 LO BND u_2_361 2e-1
 UP BND u_2_361 1e0
 LO BND u_2_362 2e-1
 UP BND u_2_362 1e0
 LO BND u_2_363 2e-1
 UP BND u_2_363 1e0
 LO BND u_2_364 2e-1
 UP BND u_2_364 1e0
 LO BND u_2_365 2e-1
 UP BND u_2_365 1e0
 LO BND u_2_366 2e-1
 UP BND u_2_366 1e0
 LO BND u_2_367 2e-1
 UP BND u_2_367 1e0
 LO BND u_2_368 2e-1
 UP BND u_2_368 1e0
 LO BND u_2_369 2e-1
 UP BND u_2_369 1e0
 LO BND u_2_370 2e-1
 UP BND u_2_370 1e0
 LO BND u_2_371 2e-1
 UP BND u_2_371 1e0
 LO BND u_2_372 2e-1
 UP BND u_2_372 1e0
 LO BND u_2_373 2e-1
 UP BND u_2_373 1e0
 LO BND u_2_374 2e-1
 UP BND u_2_374 1e0
 LO BND u_2_375 2e-1
 UP BND u_2_375 1e0
 LO BND u_2_376 2e-1
 UP BND u_2_376 1e0
 LO BND u_2_377 2e-1
 UP BND u_2_377 1e0
 LO BND u_2_378 2e-1
 UP BND u_2_378 1e0
 LO BND u_2_379 2e-1
 UP BND u_2_379 1e0
 LO BND u_2_380 2e-1
 UP BND u_2_380 1e0
 LO BND u_2_381 2e-1
 UP BND u_2_381 1e0
 LO BND u_2_382 2e-1
 UP BND u_2_382 1e0
 LO BND u_2_383 2e-1
 UP BND u_2_383 1e0
 LO BND u_2_384 2e-1
 UP BND u_2_384 1e0
 LO BND u_2_385 2e-1
 UP BND u_2_385 1e0
 LO BND u_2_386 2e-1
 UP BND u_2_386 1e0
 LO BND u_2_387 2e-1
 UP BND u_2_387 1e0
 LO BND u_2_388 2e-1
 UP BND u_2_388 1e0
 LO BND u_2_389 2e-1
 UP BND u_2_389 1e0
 LO BND u_2_390 2e-1
 UP BND u_2_390 1e0
 LO BND u_2_391 2e-1
 UP BND u_2_391 1e0
 LO BND u_2_392 2e-1
 UP BND u_2_392 1e0
 LO BND u_2_393 2e-1
 UP BND u_2_393 1e0
 LO BND u_2_394 2e-1
 UP BND u_2_394 1e0
 LO BND u_2_395 2e-1
 UP BND u_2_395 1e0
 LO BND u_2_396 2e-1
 UP BND u_2_396 1e0
 LO BND u_2_397 2e-1
 UP BND u_2_397 1e0
 LO BND u_2_398 2e-1
 UP BND u_2_398 1e0
 LO BND u_2_399 2e-1
 UP BND u_2_399 1e0
 LO BND u_2_400 2e-1
 UP BND u_2_400 1e0
 LO BND u_2_401 2e-1
 UP BND u_2_401 1e0
 LO BND u_2_402 2e-1
 UP BND u_2_402 1e0
 LO BND u_2_403 2e-1
 UP BND u_2_403 1e0
 LO BND u_2_404 2e-1
 UP BND u_2_404 1e0
 LO BND u_2_405 2e-1
 UP BND u_2_405 1e0
 LO BND u_2_406 2e-1
 UP BND u_2_406 1e0
 LO BND u_2_407 2e-1
 UP BND u_2_407 1e0
 LO BND u_2_408 2e-1
 UP BND u_2_408 1e0
 LO BND u_2_409 2e-1
 UP BND u_2_409 1e0
 LO BND u_2_410 2e-1
 UP BND u_2_410 1e0
 LO BND u_2_411 2e-1
 UP BND u_2_411 1e0
 LO BND u_2_412 2e-1
 UP BND u_2_412 1e0
 LO BND u_2_413 2e-1
 UP BND u_2_413 1e0
 LO BND u_2_414 2e-1
 UP BND u_2_414 1e0
 LO BND u_2_415 2e-1
 UP BND u_2_415 1e0
 LO BND u_2_416 2e-1
 UP BND u_2_416 1e0
 LO BND u_2_417 2e-1
 UP BND u_2_417 1e0
 LO BND u_2_418 2e-1
 UP BND u_2_418 1e0
 LO BND u_2_419 2e-1
 UP BND u_2_419 1e0
 LO BND u_2_420 2e-1
 UP BND u_2_420 1e0
 LO BND u_2_421 2e-1
 UP BND u_2_421 1e0
 LO BND u_2_422 2e-1
 UP BND u_2_422 1e0
 LO BND u_2_423 2e-1
 UP BND u_2_423 1e0
 LO BND u_2_424 2e-1
 UP BND u_2_424 1e0
 LO BND u_2_425 2e-1
 UP BND u_2_425 1e0
 LO BND u_2_426 2e-1
 UP BND u_2_426 1e0
 LO BND u_2_427 2e-1
 UP BND u_2_427 1e0
 LO BND u_2_428 2e-1
 UP BND u_2_428 1e0
 LO BND u_2_429 2e-1
 UP BND u_2_429 1e0
 LO BND u_2_430 2e-1
 UP BND u_2_430 1e0
 LO BND u_2_431 2e-1
 UP BND u_2_431 1e0
 LO BND u_2_432 2e-1
 UP BND u_2_432 1e0
 LO BND u_2_433 2e-1
 UP BND u_2_433 1e0
 LO BND u_2_434 2e-1
 UP BND u_2_434 1e0
 LO BND u_2_435 2e-1
 UP BND u_2_435 1e0
 LO BND u_2_436 2e-1
 UP BND u_2_436 1e0
 LO BND u_2_437 2e-1
 UP BND u_2_437 1e0
 LO BND u_2_438 2e-1
 UP BND u_2_438 1e0
 LO BND u_2_439 2e-1
 UP BND u_2_439 1e0
 LO BND u_2_440 2e-1
 UP BND u_2_440 1e0
 LO BND u_2_441 2e-1
 UP BND u_2_441 1e0
 LO BND u_2_442 2e-1
 UP BND u_2_442 1e0
 LO BND u_2_443 2e-1
 UP BND u_2_443 1e0
 LO BND u_2_444 2e-1
 UP BND u_2_444 1e0
 LO BND u_2_445 2e-1
 UP BND u_2_445 1e0
 LO BND u_2_446 2e-1
 UP BND u_2_446 1e0
 LO BND u_2_447 2e-1
 UP BND u_2_447 1e0
 LO BND u_2_448 2e-1
 UP BND u_2_448 1e0
 LO BND u_2_449 2e-1
 UP BND u_2_449 1e0
 LO BND u_2_450 2e-1
 UP BND u_2_450 1e0
 LO BND u_2_451 2e-1
 UP BND u_2_451 1e0
 LO BND u_2_452 2e-1
 UP BND u_2_452 1e0
 LO BND u_2_453 2e-1
 UP BND u_2_453 1e0
 LO BND u_2_454 2e-1
 UP BND u_2_454 1e0
 LO BND u_2_455 2e-1
 UP BND u_2_455 1e0
 LO BND u_2_456 2e-1
 UP BND u_2_456 1e0
 LO BND u_2_457 2e-1
 UP BND u_2_457 1e0
 LO BND u_2_458 2e-1
 UP BND u_2_458 1e0
 LO BND u_2_459 2e-1
 UP BND u_2_459 1e0
 LO BND u_2_460 2e-1
 UP BND u_2_460 1e0
 LO BND u_2_461 2e-1
 UP BND u_2_461 1e0
 LO BND u_2_462 2e-1
 UP BND u_2_462 1e0
 LO BND u_2_463 2e-1
 UP BND u_2_463 1e0
 LO BND u_2_464 2e-1
 UP BND u_2_464 1e0
 LO BND u_2_465 2e-1
 UP BND u_2_465 1e0
 LO BND u_2_466 2e-1
 UP BND u_2_466 1e0
 LO BND u_2_467 2e-1
 UP BND u_2_467 1e0
 LO BND u_2_468 2e-1
 UP BND u_2_468 1e0
 LO BND u_2_469 2e-1
 UP BND u_2_469 1e0
 LO BND u_2_470 2e-1
 UP BND u_2_470 1e0
 LO BND u_2_471 2e-1
 UP BND u_2_471 1e0
 LO BND u_2_472 2e-1
 UP BND u_2_472 1e0
 LO BND u_2_473 2e-1
 UP BND u_2_473 1e0
 LO BND u_2_474 2e-1
 UP BND u_2_474 1e0
 LO BND u_2_475 2e-1
 UP BND u_2_475 1e0
 LO BND u_2_476 2e-1
 UP BND u_2_476 1e0
 LO BND u_2_477 2e-1
 UP BND u_2_477 1e0
 LO BND u_2_478 2e-1
 UP BND u_2_478 1e0
 LO BND u_2_479 2e-1
 UP BND u_2_479 1e0
 LO BND u_2_480 2e-1
 UP BND u_2_480 1e0
 LO BND u_2_481 2e-1
 UP BND u_2_481 1e0
 LO BND u_2_482 2e-1
 UP BND u_2_482 1e0
 LO BND u_2_483 2e-1
 UP BND u_2_483 1e0
 LO BND u_2_484 2e-1
 UP BND u_2_484 1e0
 LO BND u_2_485 2e-1
 UP BND u_2_485 1e0
 LO BND u_2_486 2e-1
 UP BND u_2_486 1e0
 LO BND u_2_487 2e-1
 UP BND u_2_487 1e0
 LO BND u_2_488 2e-1
 UP BND u_2_488 1e0
 LO BND u_2_489 2e-1
 UP BND u_2_489 1e0
 LO BND u_2_490 2e-1
 UP BND u_2_490 1e0
 LO BND u_2_491 2e-1
 UP BND u_2_491 1e0
 LO BND u_2_492 2e-1
 UP BND u_2_492 1e0
 LO BND u_2_493 2e-1
 UP BND u_2_493 1e0
 LO BND u_2_494 2e-1
 UP BND u_2_494 1e0
 LO BND u_2_495 2e-1
 UP BND u_2_495 1e0
 LO BND u_2_496 2e-1
 UP BND u_2_496 1e0
 LO BND u_2_497 2e-1
 UP BND u_2_497 1e0
 LO BND u_2_498 2e-1
 UP BND u_2_498 1e0
 LO BND u_2_499 2e-1
 UP BND u_2_499 1e0
 LO BND u_2_500 2e-1
 UP BND u_2_500 1e0
 LO BND u_2_501 2e-1
 UP BND u_2_501 1e0
 LO BND u_2_502 2e-1
 UP BND u_2_502 1e0
 LO BND u_2_503 2e-1
 UP BND u_2_503 1e0
 LO BND u_2_504 2e-1
 UP BND u_2_504 1e0
 LO BND u_2_505 2e-1
 UP BND u_2_505 1e0
 LO BND u_2_506 2e-1
 UP BND u_2_506 1e0
 LO BND u_2_507 2e-1
 UP BND u_2_507 1e0
 LO BND u_2_508 2e-1
 UP BND u_2_508 1e0
 LO BND u_2_509 2e-1
 UP BND u_2_509 1e0
 LO BND u_2_510 2e-1
 UP BND u_2_510 1e0
 LO BND u_2_511 2e-1
 UP BND u_2_511 1e0
 LO BND u_2_512 2e-1
 UP BND u_2_512 1e0
 LO BND u_2_513 2e-1
 UP BND u_2_513 1e0
 LO BND u_2_514 2e-1
 UP BND u_2_514 1e0
 LO BND u_2_515 2e-1
 UP BND u_2_515 1e0
 LO BND u_2_516 2e-1
 UP BND u_2_516 1e0
 LO BND u_2_517 2e-1
 UP BND u_2_517 1e0
 LO BND u_2_518 2e-1
 UP BND u_2_518 1e0
 LO BND u_2_519 2e-1
 UP BND u_2_519 1e0
 LO BND u_2_520 2e-1
 UP BND u_2_520 1e0
 LO BND u_2_521 2e-1
 UP BND u_2_521 1e0
 LO BND u_2_522 2e-1
 UP BND u_2_522 1e0
 LO BND u_2_523 2e-1
 UP BND u_2_523 1e0
 LO BND u_2_524 2e-1
 UP BND u_2_524 1e0
 LO BND u_2_525 2e-1
 UP BND u_2_525 1e0
 LO BND u_2_526 2e-1
 UP BND u_2_526 1e0
 LO BND u_2_527 2e-1
 UP BND u_2_527 1e0
 LO BND u_2_528 2e-1
 UP BND u_2_528 1e0
 LO BND u_2_529 2e-1
 UP BND u_2_529 1e0
 LO BND u_2_530 2e-1
 UP BND u_2_530 1e0
 LO BND u_2_531 2e-1
 UP BND u_2_531 1e0
 LO BND u_2_532 2e-1
 UP BND u_2_532 1e0
 LO BND u_2_533 2e-1
 UP BND u_2_533 1e0
 LO BND u_2_534 2e-1
 UP BND u_2_534 1e0
 LO BND u_2_535 2e-1
 UP BND u_2_535 1e0
 LO BND u_2_536 2e-1
 UP BND u_2_536 1e0
 LO BND u_2_537 2e-1
 UP BND u_2_537 1e0
 LO BND u_2_538 2e-1
 UP BND u_2_538 1e0
 LO BND u_2_539 2e-1
 UP BND u_2_539 1e0
 LO BND u_2_540 2e-1
 UP BND u_2_540 1e0
 LO BND u_2_541 2e-1
 UP BND u_2_541 1e0
 LO BND u_2_542 2e-1
 UP BND u_2_542 1e0
 LO BND u_2_543 2e-1
 UP BND u_2_543 1e0
 LO BND u_2_544 2e-1
 UP BND u_2_544 1e0
 LO BND u_2_545 2e-1
 UP BND u_2_545 1e0
 LO BND u_2_546 2e-1
 UP BND u_2_546 1e0
 LO BND u_2_547 2e-1
 UP BND u_2_547 1e0
 LO BND u_2_548 2e-1
 UP BND u_2_548 1e0
 LO BND u_2_549 2e-1
 UP BND u_2_549 1e0
 LO BND u_2_550 2e-1
 UP BND u_2_550 1e0
 LO BND u_2_551 2e-1
 UP BND u_2_551 1e0
 LO BND u_2_552 2e-1
 UP BND u_2_552 1e0
 LO BND u_2_553 2e-1
 UP BND u_2_553 1e0
 LO BND u_2_554 2e-1
 UP BND u_2_554 1e0
 LO BND u_2_555 2e-1
 UP BND u_2_555 1e0
 LO BND u_2_556 2e-1
 UP BND u_2_556 1e0
 LO BND u_2_557 2e-1
 UP BND u_2_557 1e0
 LO BND u_2_558 2e-1
 UP BND u_2_558 1e0
 LO BND u_2_559 2e-1
 UP BND u_2_559 1e0
 LO BND u_2_560 2e-1
 UP BND u_2_560 1e0
 LO BND u_2_561 2e-1
 UP BND u_2_561 1e0
 LO BND u_2_562 2e-1
 UP BND u_2_562 1e0
 LO BND u_2_563 2e-1
 UP BND u_2_563 1e0
 LO BND u_2_564 2e-1
 UP BND u_2_564 1e0
 LO BND u_2_565 2e-1
 UP BND u_2_565 1e0
 LO BND u_2_566 2e-1
 UP BND u_2_566 1e0
 LO BND u_2_567 2e-1
 UP BND u_2_567 1e0
 LO BND u_2_568 2e-1
 UP BND u_2_568 1e0
 LO BND u_2_569 2e-1
 UP BND u_2_569 1e0
 LO BND u_2_570 2e-1
 UP BND u_2_570 1e0
 LO BND u_2_571 2e-1
 UP BND u_2_571 1e0
 LO BND u_2_572 2e-1
 UP BND u_2_572 1e0
 LO BND u_2_573 2e-1
 UP BND u_2_573 1e0
 LO BND u_2_574 2e-1
 UP BND u_2_574 1e0
 LO BND u_2_575 2e-1
 UP BND u_2_575 1e0
 LO BND u_2_576 2e-1
 UP BND u_2_576 1e0
 LO BND u_2_577 2e-1
 UP BND u_2_577 1e0
 LO BND u_2_578 2e-1
 UP BND u_2_578 1e0
 LO BND u_2_579 2e-1
 UP BND u_2_579 1e0
 LO BND u_2_580 2e-1
 UP BND u_2_580 1e0
 LO BND u_2_581 2e-1
 UP BND u_2_581 1e0
 LO BND u_2_582 2e-1
 UP BND u_2_582 1e0
 LO BND u_2_583 2e-1
 UP BND u_2_583 1e0
 LO BND u_2_584 2e-1
 UP BND u_2_584 1e0
 LO BND u_2_585 2e-1
 UP BND u_2_585 1e0
 LO BND u_2_586 2e-1
 UP BND u_2_586 1e0
 LO BND u_2_587 2e-1
 UP BND u_2_587 1e0
 LO BND u_2_588 2e-1
 UP BND u_2_588 1e0
 LO BND u_2_589 2e-1
 UP BND u_2_589 1e0
 LO BND u_2_590 2e-1
 UP BND u_2_590 1e0
 LO BND u_2_591 2e-1
 UP BND u_2_591 1e0
 LO BND u_2_592 2e-1
 UP BND u_2_592 1e0
 LO BND u_2_593 2e-1
 UP BND u_2_593 1e0
 LO BND u_2_594 2e-1
 UP BND u_2_594 1e0
 LO BND u_2_595 2e-1
 UP BND u_2_595 1e0
 LO BND u_2_596 2e-1
 UP BND u_2_596 1e0
 LO BND u_2_597 2e-1
 UP BND u_2_597 1e0
 LO BND u_2_598 2e-1
 UP BND u_2_598 1e0
 LO BND u_2_599 2e-1
 UP BND u_2_599 1e0
 LO BND u_2_600 2e-1
 UP BND u_2_600 1e0
 LO BND u_2_601 2e-1
 UP BND u_2_601 1e0
 LO BND u_2_602 2e-1
 UP BND u_2_602 1e0
 LO BND u_2_603 2e-1
 UP BND u_2_603 1e0
 LO BND u_2_604 2e-1
 UP BND u_2_604 1e0
 LO BND u_2_605 2e-1
 UP BND u_2_605 1e0
 LO BND u_2_606 2e-1
 UP BND u_2_606 1e0
 LO BND u_2_607 2e-1
 UP BND u_2_607 1e0
 LO BND u_2_608 2e-1
 UP BND u_2_608 1e0
 LO BND u_2_609 2e-1
 UP BND u_2_609 1e0
 LO BND u_2_610 2e-1
 UP BND u_2_610 1e0
 LO BND u_2_611 2e-1
 UP BND u_2_611 1e0
 LO BND u_2_612 2e-1
 UP BND u_2_612 1e0
 LO BND u_2_613 2e-1
 UP BND u_2_613 1e0
 LO BND u_2_614 2e-1
 UP BND u_2_614 1e0
 LO BND u_2_615 2e-1
 UP BND u_2_615 1e0
 LO BND u_2_616 2e-1
 UP BND u_2_616 1e0
 LO BND u_2_617 2e-1
 UP BND u_2_617 1e0
 LO BND u_2_618 2e-1
 UP BND u_2_618 1e0
 LO BND u_2_619 2e-1
 UP BND u_2_619 1e0
 LO BND u_2_620 2e-1
 UP BND u_2_620 1e0
 LO BND u_2_621 2e-1
 UP BND u_2_621 1e0
 LO BND u_2_622 2e-1
 UP BND u_2_622 1e0
 LO BND u_2_623 2e-1
 UP BND u_2_623 1e0
 LO BND u_2_624 2e-1
 UP BND u_2_624 1e0
 LO BND u_2_625 2e-1
 UP BND u_2_625 1e0
 LO BND u_2_626 2e-1
 UP BND u_2_626 1e0
 LO BND u_2_627 2e-1
 UP BND u_2_627 1e0
 LO BND u_2_628 2e-1
 UP BND u_2_628 1e0
 LO BND u_2_629 2e-1
 UP BND u_2_629 1e0
 LO BND u_2_630 2e-1
 UP BND u_2_630 1e0
 LO BND u_2_631 2e-1
 UP BND u_2_631 1e0
 LO BND u_2_632 2e-1
 UP BND u_2_632 1e0
 LO BND u_2_633 2e-1
 UP BND u_2_633 1e0
 LO BND u_2_634 2e-1
 UP BND u_2_634 1e0
 LO BND u_2_635 2e-1
 UP BND u_2_635 1e0
 LO BND u_2_636 2e-1
 UP BND u_2_636 1e0
 LO BND u_2_637 2e-1
 UP BND u_2_637 1e0
 LO BND u_2_638 2e-1
 UP BND u_2_638 1e0
 LO BND u_2_639 2e-1
 UP BND u_2_639 1e0
 LO BND u_2_640 2e-1
 UP BND u_2_640 1e0
 LO BND u_2_641 2e-1
 UP BND u_2_641 1e0
 LO BND u_2_642 2e-1
 UP BND u_2_642 1e0
 LO BND u_2_643 2e-1
 UP BND u_2_643 1e0
 LO BND u_2_644 2e-1
 UP BND u_2_644 1e0
 LO BND u_2_645 2e-1
 UP BND u_2_645 1e0
 LO BND u_2_646 2e-1
 UP BND u_2_646 1e0
 LO BND u_2_647 2e-1
 UP BND u_2_647 1e0
 LO BND u_2_648 2e-1
 UP BND u_2_648 1e0
 LO BND u_2_649 2e-1
 UP BND u_2_649 1e0
 LO BND u_2_650 2e-1
 UP BND u_2_650 1e0
 LO BND u_2_651 2e-1
 UP BND u_2_651 1e0
 LO BND u_2_652 2e-1
 UP BND u_2_652 1e0
 LO BND u_2_653 2e-1
 UP BND u_2_653 1e0
 LO BND u_2_654 2e-1
 UP BND u_2_654 1e0
 LO BND u_2_655 2e-1
 UP BND u_2_655 1e0
 LO BND u_2_656 2e-1
 UP BND u_2_656 1e0
 LO BND u_2_657 2e-1
 UP BND u_2_657 1e0
 LO BND u_2_658 2e-1
 UP BND u_2_658 1e0
 LO BND u_2_659 2e-1
 UP BND u_2_659 1e0
 LO BND u_2_660 2e-1
 UP BND u_2_660 1e0
 LO BND u_2_661 2e-1
 UP BND u_2_661 1e0
 LO BND u_2_662 2e-1
 UP BND u_2_662 1e0
 LO BND u_2_663 2e-1
 UP BND u_2_663 1e0
 LO BND u_2_664 2e-1
 UP BND u_2_664 1e0
 LO BND u_2_665 2e-1
 UP BND u_2_665 1e0
 LO BND u_2_666 2e-1
 UP BND u_2_666 1e0
 LO BND u_2_667 2e-1
 UP BND u_2_667 1e0
 LO BND u_2_668 2e-1
 UP BND u_2_668 1e0
 LO BND u_2_669 2e-1
 UP BND u_2_669 1e0
 LO BND u_2_670 2e-1
 UP BND u_2_670 1e0
 LO BND u_2_671 2e-1
 UP BND u_2_671 1e0
 LO BND u_2_672 2e-1
 UP BND u_2_672 1e0
 LO BND u_2_673 2e-1
 UP BND u_2_673 1e0
 LO BND u_2_674 2e-1
 UP BND u_2_674 1e0
 LO BND u_2_675 2e-1
 UP BND u_2_675 1e0
 LO BND u_2_676 2e-1
 UP BND u_2_676 1e0
 LO BND u_2_677 2e-1
 UP BND u_2_677 1e0
 LO BND u_2_678 2e-1
 UP BND u_2_678 1e0
 LO BND u_2_679 2e-1
 UP BND u_2_679 1e0
 LO BND u_2_680 2e-1
 UP BND u_2_680 1e0
 LO BND u_2_681 2e-1
 UP BND u_2_681 1e0
 LO BND u_2_682 2e-1
 UP BND u_2_682 1e0
 LO BND u_2_683 2e-1
 UP BND u_2_683 1e0
 LO BND u_2_684 2e-1
 UP BND u_2_684 1e0
 LO BND u_2_685 2e-1
 UP BND u_2_685 1e0
 LO BND u_2_686 2e-1
 UP BND u_2_686 1e0
 LO BND u_2_687 2e-1
 UP BND u_2_687 1e0
 LO BND u_2_688 2e-1
 UP BND u_2_688 1e0
 LO BND u_2_689 2e-1
 UP BND u_2_689 1e0
 LO BND u_2_690 2e-1
 UP BND u_2_690 1e0
 LO BND u_2_691 2e-1
 UP BND u_2_691 1e0
 LO BND u_2_692 2e-1
 UP BND u_2_692 1e0
 LO BND u_2_693 2e-1
 UP BND u_2_693 1e0
 LO BND u_2_694 2e-1
 UP BND u_2_694 1e0
 LO BND u_2_695 2e-1
 UP BND u_2_695 1e0
 LO BND u_2_696 2e-1
 UP BND u_2_696 1e0
 LO BND u_2_697 2e-1
 UP BND u_2_697 1e0
 LO BND u_2_698 2e-1
 UP BND u_2_698 1e0
 LO BND u_2_699 2e-1
 UP BND u_2_699 1e0
 LO BND u_3_1 2e-1
 UP BND u_3_1 1e0
 LO BND u_3_2 2e-1
 UP BND u_3_2 1e0
 LO BND u_3_3 2e-1
 UP BND u_3_3 1e0
 LO BND u_3_4 2e-1
 UP BND u_3_4 1e0
 LO BND u_3_5 2e-1
 UP BND u_3_5 1e0
 LO BND u_3_6 2e-1
 UP BND u_3_6 1e0
 LO BND u_3_7 2e-1
 UP BND u_3_7 1e0
 LO BND u_3_8 2e-1
 UP BND u_3_8 1e0
 LO BND u_3_9 2e-1
 UP BND u_3_9 1e0
 LO BND u_3_10 2e-1
 UP BND u_3_10 1e0
 LO BND u_3_11 2e-1
 UP BND u_3_11 1e0
 LO BND u_3_12 2e-1
 UP BND u_3_12 1e0
 LO BND u_3_13 2e-1
 UP BND u_3_13 1e0
 LO BND u_3_14 2e-1
 UP BND u_3_14 1e0
 LO BND u_3_15 2e-1
 UP BND u_3_15 1e0
 LO BND u_3_16 2e-1
 UP BND u_3_16 1e0
 LO BND u_3_17 2e-1
 UP BND u_3_17 1e0
 LO BND u_3_18 2e-1
 UP BND u_3_18 1e0
 LO BND u_3_19 2e-1
 UP BND u_3_19 1e0
 LO BND u_3_20 2e-1
 UP BND u_3_20 1e0
 LO BND u_3_21 2e-1
 UP BND u_3_21 1e0
 LO BND u_3_22 2e-1
 UP BND u_3_22 1e0
 LO BND u_3_23 2e-1
 UP BND u_3_23 1e0
 LO BND u_3_24 2e-1
 UP BND u_3_24 1e0
 LO BND u_3_25 2e-1
 UP BND u_3_25 1e0
 LO BND u_3_26 2e-1
 UP BND u_3_26 1e0
 LO BND u_3_27 2e-1
 UP BND u_3_27 1e0
 LO BND u_3_28 2e-1
 UP BND u_3_28 1e0
 LO BND u_3_29 2e-1
 UP BND u_3_29 1e0
 LO BND u_3_30 2e-1
 UP BND u_3_30 1e0
 LO BND u_3_31 2e-1
 UP BND u_3_31 1e0
 LO BND u_3_32 2e-1
 UP BND u_3_32 1e0
 LO BND u_3_33 2e-1
 UP BND u_3_33 1e0
 LO BND u_3_34 2e-1
 UP BND u_3_34 1e0
 LO BND u_3_35 2e-1
 UP BND u_3_35 1e0
 LO BND u_3_36 2e-1
 UP BND u_3_36 1e0
 LO BND u_3_37 2e-1
 UP BND u_3_37 1e0
 LO BND u_3_38 2e-1
 UP BND u_3_38 1e0
 LO BND u_3_39 2e-1
 UP BND u_3_39 1e0
 LO BND u_3_40 2e-1
 UP BND u_3_40 1e0
 LO BND u_3_41 2e-1
 UP BND u_3_41 1e0
 LO BND u_3_42 2e-1
 UP BND u_3_42 1e0
 LO BND u_3_43 2e-1
 UP BND u_3_43 1e0
 LO BND u_3_44 2e-1
 UP BND u_3_44 1e0
 LO BND u_3_45 2e-1
 UP BND u_3_45 1e0
 LO BND u_3_46 2e-1
 UP BND u_3_46 1e0
 LO BND u_3_47 2e-1
 UP BND u_3_47 1e0
 LO BND u_3_48 2e-1
 UP BND u_3_48 1e0
 LO BND u_3_49 2e-1
 UP BND u_3_49 1e0
 LO BND u_3_50 2e-1
 UP BND u_3_50 1e0
 LO BND u_3_51 2e-1
 UP BND u_3_51 1e0
 LO BND u_3_52 2e-1
 UP BND u_3_52 1e0
 LO BND u_3_53 2e-1
 UP BND u_3_53 1e0
 LO BND u_3_54 2e-1
 UP BND u_3_54 1e0
 LO BND u_3_55 2e-1
 UP BND u_3_55 1e0
 LO BND u_3_56 2e-1
 UP BND u_3_56 1e0
 LO BND u_3_57 2e-1
 UP BND u_3_57 1e0
 LO BND u_3_58 2e-1
 UP BND u_3_58 1e0
 LO BND u_3_59 2e-1
 UP BND u_3_59 1e0
 LO BND u_3_60 2e-1
 UP BND u_3_60 1e0
 LO BND u_3_61 2e-1
 UP BND u_3_61 1e0
 LO BND u_3_62 2e-1
 UP BND u_3_62 1e0
 LO BND u_3_63 2e-1
 UP BND u_3_63 1e0
 LO BND u_3_64 2e-1
 UP BND u_3_64 1e0
 LO BND u_3_65 2e-1
 UP BND u_3_65 1e0
 LO BND u_3_66 2e-1
 UP BND u_3_66 1e0
 LO BND u_3_67 2e-1
 UP BND u_3_67 1e0
 LO BND u_3_68 2e-1
 UP BND u_3_68 1e0
 LO BND u_3_69 2e-1
 UP BND u_3_69 1e0
 LO BND u_3_70 2e-1
 UP BND u_3_70 1e0
 LO BND u_3_71 2e-1
 UP BND u_3_71 1e0
 LO BND u_3_72 2e-1
 UP BND u_3_72 1e0
 LO BND u_3_73 2e-1
 UP BND u_3_73 1e0
 LO BND u_3_74 2e-1
 UP BND u_3_74 1e0
 LO BND u_3_75 2e-1
 UP BND u_3_75 1e0
 LO BND u_3_76 2e-1
 UP BND u_3_76 1e0
 LO BND u_3_77 2e-1
 UP BND u_3_77 1e0
 LO BND u_3_78 2e-1
 UP BND u_3_78 1e0
 LO BND u_3_79 2e-1
 UP BND u_3_79 1e0
 LO BND u_3_80 2e-1
 UP BND u_3_80 1e0
 LO BND u_3_81 2e-1
 UP BND u_3_81 1e0
 LO BND u_3_82 2e-1
 UP BND u_3_82 1e0
 LO BND u_3_83 2e-1
 UP BND u_3_83 1e0
 LO BND u_3_84 2e-1
 UP BND u_3_84 1e0
 LO BND u_3_85 2e-1
 UP BND u_3_85 1e0
 LO BND u_3_86 2e-1
 UP BND u_3_86 1e0
 LO BND u_3_87 2e-1
 UP BND u_3_87 1e0
 LO BND u_3_88 2e-1
 UP BND u_3_88 1e0
 LO BND u_3_89 2e-1
 UP BND u_3_89 1e0
 LO BND u_3_90 2e-1
 UP BND u_3_90 1e0
 LO BND u_3_91 2e-1
 UP BND u_3_91 1e0
 LO BND u_3_92 2e-1
 UP BND u_3_92 1e0
 LO BND u_3_93 2e-1
 UP BND u_3_93 1e0
 LO BND u_3_94 2e-1
 UP BND u_3_94 1e0
 LO BND u_3_95 2e-1
 UP BND u_3_95 1e0
 LO BND u_3_96 2e-1
 UP BND u_3_96 1e0
 LO BND u_3_97 2e-1
 UP BND u_3_97 1e0
 LO BND u_3_98 2e-1
 UP BND u_3_98 1e0
 LO BND u_3_99 2e-1
 UP BND u_3_99 1e0
 LO BND u_3_100 2e-1
 UP BND u_3_100 1e0
 LO BND u_3_101 2e-1
 UP BND u_3_101 1e0
 LO BND u_3_102 2e-1
 UP BND u_3_102 1e0
 LO BND u_3_103 2e-1
 UP BND u_3_103 1e0
 LO BND u_3_104 2e-1
 UP BND u_3_104 1e0
 LO BND u_3_105 2e-1
 UP BND u_3_105 1e0
 LO BND u_3_106 2e-1
 UP BND u_3_106 1e0
 LO BND u_3_107 2e-1
 UP BND u_3_107 1e0
 LO BND u_3_108 2e-1
 UP BND u_3_108 1e0
 LO BND u_3_109 2e-1
 UP BND u_3_109 1e0
 LO BND u_3_110 2e-1
 UP BND u_3_110 1e0
 LO BND u_3_111 2e-1
 UP BND u_3_111 1e0
 LO BND u_3_112 2e-1
 UP BND u_3_112 1e0
 LO BND u_3_113 2e-1
 UP BND u_3_113 1e0
 LO BND u_3_114 2e-1
 UP BND u_3_114 1e0
 LO BND u_3_115 2e-1
 UP BND u_3_115 1e0
 LO BND u_3_116 2e-1
 UP BND u_3_116 1e0
 LO BND u_3_117 2e-1
 UP BND u_3_117 1e0
 LO BND u_3_118 2e-1
 UP BND u_3_118 1e0
 LO BND u_3_119 2e-1
 UP BND u_3_119 1e0
 LO BND u_3_120 2e-1
 UP BND u_3_120 1e0
 LO BND u_3_121 2e-1
 UP BND u_3_121 1e0
 LO BND u_3_122 2e-1
 UP BND u_3_122 1e0
 LO BND u_3_123 2e-1
 UP BND u_3_123 1e0
 LO BND u_3_124 2e-1
 UP BND u_3_124 1e0
 LO BND u_3_125 2e-1
 UP BND u_3_125 1e0
 LO BND u_3_126 2e-1
 UP BND u_3_126 1e0
 LO BND u_3_127 2e-1
 UP BND u_3_127 1e0
 LO BND u_3_128 2e-1
 UP BND u_3_128 1e0
 LO BND u_3_129 2e-1
 UP BND u_3_129 1e0
 LO BND u_3_130 2e-1
 UP BND u_3_130 1e0
 LO BND u_3_131 2e-1
 UP BND u_3_131 1e0
 LO BND u_3_132 2e-1
 UP BND u_3_132 1e0
 LO BND u_3_133 2e-1
 UP BND u_3_133 1e0
 LO BND u_3_134 2e-1
 UP BND u_3_134 1e0
 LO BND u_3_135 2e-1
 UP BND u_3_135 1e0
 LO BND u_3_136 2e-1
 UP BND u_3_136 1e0
 LO BND u_3_137 2e-1
 UP BND u_3_137 1e0
 LO BND u_3_138 2e-1
 UP BND u_3_138 1e0
 LO BND u_3_139 2e-1
 UP BND u_3_139 1e0
 LO BND u_3_140 2e-1
 UP BND u_3_140 1e0
 LO BND u_3_141 2e-1
 UP BND u_3_141 1e0
 LO BND u_3_142 2e-1
 UP BND u_3_142 1e0
 LO BND u_3_143 2e-1
 UP BND u_3_143 1e0
 LO BND u_3_144 2e-1
 UP BND u_3_144 1e0
 LO BND u_3_145 2e-1
 UP BND u_3_145 1e0
 LO BND u_3_146 2e-1
 UP BND u_3_146 1e0
 LO BND u_3_147 2e-1
 UP BND u_3_147 1e0
 LO BND u_3_148 2e-1
 UP BND u_3_148 1e0
 LO BND u_3_149 2e-1
 UP BND u_3_149 1e0
 LO BND u_3_150 2e-1
 UP BND u_3_150 1e0
 LO BND u_3_151 2e-1
 UP BND u_3_151 1e0
 LO BND u_3_152 2e-1
 UP BND u_3_152 1e0
 LO BND u_3_153 2e-1
 UP BND u_3_153 1e0
 LO BND u_3_154 2e-1
 UP BND u_3_154 1e0
 LO BND u_3_155 2e-1
 UP BND u_3_155 1e0
 LO BND u_3_156 2e-1
 UP BND u_3_156 1e0
 LO BND u_3_157 2e-1
 UP BND u_3_157 1e0
 LO BND u_3_158 2e-1
 UP BND u_3_158 1e0
 LO BND u_3_159 2e-1
 UP BND u_3_159 1e0
 LO BND u_3_160 2e-1
 UP BND u_3_160 1e0
 LO BND u_3_161 2e-1
 UP BND u_3_161 1e0
 LO BND u_3_162 2e-1
 UP BND u_3_162 1e0
 LO BND u_3_163 2e-1
 UP BND u_3_163 1e0
 LO BND u_3_164 2e-1
 UP BND u_3_164 1e0
 LO BND u_3_165 2e-1
 UP BND u_3_165 1e0
 LO BND u_3_166 2e-1
 UP BND u_3_166 1e0
 LO BND u_3_167 2e-1
 UP BND u_3_167 1e0
 LO BND u_3_168 2e-1
 UP BND u_3_168 1e0
 LO BND u_3_169 2e-1
 UP BND u_3_169 1e0
 LO BND u_3_170 2e-1
 UP BND u_3_170 1e0
 LO BND u_3_171 2e-1
 UP BND u_3_171 1e0
 LO BND u_3_172 2e-1
 UP BND u_3_172 1e0
 LO BND u_3_173 2e-1
 UP BND u_3_173 1e0
 LO BND u_3_174 2e-1
 UP BND u_3_174 1e0
 LO BND u_3_175 2e-1
 UP BND u_3_175 1e0
 LO BND u_3_176 2e-1
 UP BND u_3_176 1e0
 LO BND u_3_177 2e-1
 UP BND u_3_177 1e0
 LO BND u_3_178 2e-1
 UP BND u_3_178 1e0
 LO BND u_3_179 2e-1
 UP BND u_3_179 1e0
 LO BND u_3_180 2e-1
 UP BND u_3_180 1e0
 LO BND u_3_181 2e-1
 UP BND u_3_181 1e0
 LO BND u_3_182 2e-1
 UP BND u_3_182 1e0
 LO BND u_3_183 2e-1
 UP BND u_3_183 1e0
 LO BND u_3_184 2e-1
 UP BND u_3_184 1e0
 LO BND u_3_185 2e-1
 UP BND u_3_185 1e0
 LO BND u_3_186 2e-1
 UP BND u_3_186 1e0
 LO BND u_3_187 2e-1
 UP BND u_3_187 1e0
 LO BND u_3_188 2e-1
 UP BND u_3_188 1e0
 LO BND u_3_189 2e-1
 UP BND u_3_189 1e0
 LO BND u_3_190 2e-1
 UP BND u_3_190 1e0
 LO BND u_3_191 2e-1
 UP BND u_3_191 1e0
 LO BND u_3_192 2e-1
 UP BND u_3_192 1e0
 LO BND u_3_193 2e-1
 UP BND u_3_193 1e0
 LO BND u_3_194 2e-1
 UP BND u_3_194 1e0
 LO BND u_3_195 2e-1
 UP BND u_3_195 1e0
 LO BND u_3_196 2e-1
 UP BND u_3_196 1e0
 LO BND u_3_197 2e-1
 UP BND u_3_197 1e0
 LO BND u_3_198 2e-1
 UP BND u_3_198 1e0
 LO BND u_3_199 2e-1
 UP BND u_3_199 1e0
 LO BND u_3_200 2e-1
 UP BND u_3_200 1e0
 LO BND u_3_201 2e-1
 UP BND u_3_201 1e0
 LO BND u_3_202 2e-1
 UP BND u_3_202 1e0
 LO BND u_3_203 2e-1
 UP BND u_3_203 1e0
 LO BND u_3_204 2e-1
 UP BND u_3_204 1e0
 LO BND u_3_205 2e-1
 UP BND u_3_205 1e0
 LO BND u_3_206 2e-1
 UP BND u_3_206 1e0
 LO BND u_3_207 2e-1
 UP BND u_3_207 1e0
 LO BND u_3_208 2e-1
 UP BND u_3_208 1e0
 LO BND u_3_209 2e-1
 UP BND u_3_209 1e0
 LO BND u_3_210 2e-1
 UP BND u_3_210 1e0
 LO BND u_3_211 2e-1
 UP BND u_3_211 1e0
 LO BND u_3_212 2e-1
 UP BND u_3_212 1e0
 LO BND u_3_213 2e-1
 UP BND u_3_213 1e0
 LO BND u_3_214 2e-1
 UP BND u_3_214 1e0
 LO BND u_3_215 2e-1
 UP BND u_3_215 1e0
 LO BND u_3_216 2e-1
 UP BND u_3_216 1e0
 LO BND u_3_217 2e-1
 UP BND u_3_217 1e0
 LO BND u_3_218 2e-1
 UP BND u_3_218 1e0
 LO BND u_3_219 2e-1
 UP BND u_3_219 1e0
 LO BND u_3_220 2e-1
 UP BND u_3_220 1e0
 LO BND u_3_221 2e-1
 UP BND u_3_221 1e0
 LO BND u_3_222 2e-1
 UP BND u_3_222 1e0
 LO BND u_3_223 2e-1
 UP BND u_3_223 1e0
 LO BND u_3_224 2e-1
 UP BND u_3_224 1e0
 LO BND u_3_225 2e-1
 UP BND u_3_225 1e0
 LO BND u_3_226 2e-1
 UP BND u_3_226 1e0
 LO BND u_3_227 2e-1
 UP BND u_3_227 1e0
 LO BND u_3_228 2e-1
 UP BND u_3_228 1e0
 LO BND u_3_229 2e-1
 UP BND u_3_229 1e0
 LO BND u_3_230 2e-1
 UP BND u_3_230 1e0
 LO BND u_3_231 2e-1
 UP BND u_3_231 1e0
 LO BND u_3_232 2e-1
 UP BND u_3_232 1e0
 LO BND u_3_233 2e-1
 UP BND u_3_233 1e0
 LO BND u_3_234 2e-1
 UP BND u_3_234 1e0
 LO BND u_3_235 2e-1
 UP BND u_3_235 1e0
 LO BND u_3_236 2e-1
 UP BND u_3_236 1e0
 LO BND u_3_237 2e-1
 UP BND u_3_237 1e0
 LO BND u_3_238 2e-1
 UP BND u_3_238 1e0
 LO BND u_3_239 2e-1
 UP BND u_3_239 1e0
 LO BND u_3_240 2e-1
 UP BND u_3_240 1e0
 LO BND u_3_241 2e-1
 UP BND u_3_241 1e0
 LO BND u_3_242 2e-1
 UP BND u_3_242 1e0
 LO BND u_3_243 2e-1
 UP BND u_3_243 1e0
 LO BND u_3_244 2e-1
 UP BND u_3_244 1e0
 LO BND u_3_245 2e-1
 UP BND u_3_245 1e0
 LO BND u_3_246 2e-1
 UP BND u_3_246 1e0
 LO BND u_3_247 2e-1
 UP BND u_3_247 1e0
 LO BND u_3_248 2e-1
 UP BND u_3_248 1e0
 LO BND u_3_249 2e-1
 UP BND u_3_249 1e0
 LO BND u_3_250 2e-1
 UP BND u_3_250 1e0
 LO BND u_3_251 2e-1
 UP BND u_3_251 1e0
 LO BND u_3_252 2e-1
 UP BND u_3_252 1e0
 LO BND u_3_253 2e-1
 UP BND u_3_253 1e0
 LO BND u_3_254 2e-1
 UP BND u_3_254 1e0
 LO BND u_3_255 2e-1
 UP BND u_3_255 1e0
 LO BND u_3_256 2e-1
 UP BND u_3_256 1e0
 LO BND u_3_257 2e-1
 UP BND u_3_257 1e0
 LO BND u_3_258 2e-1
 UP BND u_3_258 1e0
 LO BND u_3_259 2e-1
 UP BND u_3_259 1e0
 LO BND u_3_260 2e-1
 UP BND u_3_260 1e0
 LO BND u_3_261 2e-1
 UP BND u_3_261 1e0
 LO BND u_3_262 2e-1
 UP BND u_3_262 1e0
 LO BND u_3_263 2e-1
 UP BND u_3_263 1e0
 LO BND u_3_264 2e-1
 UP BND u_3_264 1e0
 LO BND u_3_265 2e-1
 UP BND u_3_265 1e0
 LO BND u_3_266 2e-1
 UP BND u_3_266 1e0
 LO BND u_3_267 2e-1
 UP BND u_3_267 1e0
 LO BND u_3_268 2e-1
 UP BND u_3_268 1e0
 LO BND u_3_269 2e-1
 UP BND u_3_269 1e0
 LO BND u_3_270 2e-1
 UP BND u_3_270 1e0
 LO BND u_3_271 2e-1
 UP BND u_3_271 1e0
 LO BND u_3_272 2e-1
 UP BND u_3_272 1e0
 LO BND u_3_273 2e-1
 UP BND u_3_273 1e0
 LO BND u_3_274 2e-1
 UP BND u_3_274 1e0
 LO BND u_3_275 2e-1
 UP BND u_3_275 1e0
 LO BND u_3_276 2e-1
 UP BND u_3_276 1e0
 LO BND u_3_277 2e-1
 UP BND u_3_277 1e0
 LO BND u_3_278 2e-1
 UP BND u_3_278 1e0
 LO BND u_3_279 2e-1
 UP BND u_3_279 1e0
 LO BND u_3_280 2e-1
 UP BND u_3_280 1e0
 LO BND u_3_281 2e-1
 UP BND u_3_281 1e0
 LO BND u_3_282 2e-1
 UP BND u_3_282 1e0
 LO BND u_3_283 2e-1
 UP BND u_3_283 1e0
 LO BND u_3_284 2e-1
 UP BND u_3_284 1e0
 LO BND u_3_285 2e-1
 UP BND u_3_285 1e0
 LO BND u_3_286 2e-1
 UP BND u_3_286 1e0
 LO BND u_3_287 2e-1
 UP BND u_3_287 1e0
 LO BND u_3_288 2e-1
 UP BND u_3_288 1e0
 LO BND u_3_289 2e-1
 UP BND u_3_289 1e0
 LO BND u_3_290 2e-1
 UP BND u_3_290 1e0
 LO BND u_3_291 2e-1
 UP BND u_3_291 1e0
 LO BND u_3_292 2e-1
 UP BND u_3_292 1e0
 LO BND u_3_293 2e-1
 UP BND u_3_293 1e0
 LO BND u_3_294 2e-1
 UP BND u_3_294 1e0
 LO BND u_3_295 2e-1
 UP BND u_3_295 1e0
 LO BND u_3_296 2e-1
 UP BND u_3_296 1e0
 LO BND u_3_297 2e-1
 UP BND u_3_297 1e0
 LO BND u_3_298 2e-1
 UP BND u_3_298 1e0
 LO BND u_3_299 2e-1
 UP BND u_3_299 1e0
 LO BND u_3_300 2e-1
 UP BND u_3_300 1e0
 LO BND u_3_301 2e-1
 UP BND u_3_301 1e0
 LO BND u_3_302 2e-1
 UP BND u_3_302 1e0
 LO BND u_3_303 2e-1
 UP BND u_3_303 1e0
 LO BND u_3_304 2e-1
 UP BND u_3_304 1e0
 LO BND u_3_305 2e-1
 UP BND u_3_305 1e0
 LO BND u_3_306 2e-1
 UP BND u_3_306 1e0
 LO BND u_3_307 2e-1
 UP BND u_3_307 1e0
 LO BND u_3_308 2e-1
 UP BND u_3_308 1e0
 LO BND u_3_309 2e-1
 UP BND u_3_309 1e0
 LO BND u_3_310 2e-1
 UP BND u_3_310 1e0
 LO BND u_3_311 2e-1
 UP BND u_3_311 1e0
 LO BND u_3_312 2e-1
 UP BND u_3_312 1e0
 LO BND u_3_313 2e-1
 UP BND u_3_313 1e0
 LO BND u_3_314 2e-1
 UP BND u_3_314 1e0
 LO BND u_3_315 2e-1
 UP BND u_3_315 1e0
 LO BND u_3_316 2e-1
 UP BND u_3_316 1e0
 LO BND u_3_317 2e-1
 UP BND u_3_317 1e0
 LO BND u_3_318 2e-1
 UP BND u_3_318 1e0
 LO BND u_3_319 2e-1
 UP BND u_3_319 1e0
 LO BND u_3_320 2e-1
 UP BND u_3_320 1e0
 LO BND u_3_321 2e-1
 UP BND u_3_321 1e0
 LO BND u_3_322 2e-1
 UP BND u_3_322 1e0
 LO BND u_3_323 2e-1
 UP BND u_3_323 1e0
 LO BND u_3_324 2e-1
 UP BND u_3_324 1e0
 LO BND u_3_325 2e-1
 UP BND u_3_325 1e0
 LO BND u_3_326 2e-1
 UP BND u_3_326 1e0
 LO BND u_3_327 2e-1
 UP BND u_3_327 1e0
 LO BND u_3_328 2e-1
 UP BND u_3_328 1e0
 LO BND u_3_329 2e-1
 UP BND u_3_329 1e0
 LO BND u_3_330 2e-1
 UP BND u_3_330 1e0
 LO BND u_3_331 2e-1
 UP BND u_3_331 1e0
 LO BND u_3_332 2e-1
 UP BND u_3_332 1e0
 LO BND u_3_333 2e-1
 UP BND u_3_333 1e0
 LO BND u_3_334 2e-1
 UP BND u_3_334 1e0
 LO BND u_3_335 2e-1
 UP BND u_3_335 1e0
 LO BND u_3_336 2e-1
 UP BND u_3_336 1e0
 LO BND u_3_337 2e-1
 UP BND u_3_337 1e0
 LO BND u_3_338 2e-1
 UP BND u_3_338 1e0
 LO BND u_3_339 2e-1
 UP BND u_3_339 1e0
 LO BND u_3_340 2e-1
 UP BND u_3_340 1e0
 LO BND u_3_341 2e-1
 UP BND u_3_341 1e0
 LO BND u_3_342 2e-1
 UP BND u_3_342 1e0
 LO BND u_3_343 2e-1
 UP BND u_3_343 1e0
 LO BND u_3_344 2e-1
 UP BND u_3_344 1e0
 LO BND u_3_345 2e-1
 UP BND u_3_345 1e0
 LO BND u_3_346 2e-1
 UP BND u_3_346 1e0
 LO BND u_3_347 2e-1
 UP BND u_3_347 1e0
 LO BND u_3_348 2e-1
 UP BND u_3_348 1e0
 LO BND u_3_349 2e-1
 UP BND u_3_349 1e0
 LO BND u_3_350 2e-1
 UP BND u_3_350 1e0
 LO BND u_3_351 2e-1
 UP BND u_3_351 1e0
 LO BND u_3_352 2e-1
 UP BND u_3_352 1e0
 LO BND u_3_353 2e-1
 UP BND u_3_353 1e0
 LO BND u_3_354 2e-1
 UP BND u_3_354 1e0
 LO BND u_3_355 2e-1
 UP BND u_3_355 1e0
 LO BND u_3_356 2e-1
 UP BND u_3_356 1e0
 LO BND u_3_357 2e-1
 UP BND u_3_357 1e0
 LO BND u_3_358 2e-1
 UP BND u_3_358 1e0
 LO BND u_3_359 2e-1
 UP BND u_3_359 1e0
 LO BND u_3_360 2e-1
 UP BND u_3_360 1e0
 LO BND u_3_361 2e-1
 UP BND u_3_361 1e0
 LO BND u_3_362 2e-1
 UP BND u_3_362 1e0
 LO BND u_3_363 2e-1
 UP BND u_3_363 1e0
 LO BND u_3_364 2e-1
 UP BND u_3_364 1e0
 LO BND u_3_365 2e-1
 UP BND u_3_365 1e0
 LO BND u_3_366 2e-1
 UP BND u_3_366 1e0
 LO BND u_3_367 2e-1
 UP BND u_3_367 1e0
 LO BND u_3_368 2e-1
 UP BND u_3_368 1e0
 LO BND u_3_369 2e-1
 UP BND u_3_369 1e0
 LO BND u_3_370 2e-1
 UP BND u_3_370 1e0
 LO BND u_3_371 2e-1
 UP BND u_3_371 1e0
 LO BND u_3_372 2e-1
 UP BND u_3_372 1e0
 LO BND u_3_373 2e-1
 UP BND u_3_373 1e0
 LO BND u_3_374 2e-1
 UP BND u_3_374 1e0
 LO BND u_3_375 2e-1
 UP BND u_3_375 1e0
 LO BND u_3_376 2e-1
 UP BND u_3_376 1e0
 LO BND u_3_377 2e-1
 UP BND u_3_377 1e0
 LO BND u_3_378 2e-1
 UP BND u_3_378 1e0
 LO BND u_3_379 2e-1
 UP BND u_3_379 1e0
 LO BND u_3_380 2e-1
 UP BND u_3_380 1e0
 LO BND u_3_381 2e-1
 UP BND u_3_381 1e0
 LO BND u_3_382 2e-1
 UP BND u_3_382 1e0
 LO BND u_3_383 2e-1
 UP BND u_3_383 1e0
 LO BND u_3_384 2e-1
 UP BND u_3_384 1e0
 LO BND u_3_385 2e-1
 UP BND u_3_385 1e0
 LO BND u_3_386 2e-1
 UP BND u_3_386 1e0
 LO BND u_3_387 2e-1
 UP BND u_3_387 1e0
 LO BND u_3_388 2e-1
 UP BND u_3_388 1e0
 LO BND u_3_389 2e-1
 UP BND u_3_389 1e0
 LO BND u_3_390 2e-1
 UP BND u_3_390 1e0
 LO BND u_3_391 2e-1
 UP BND u_3_391 1e0
 LO BND u_3_392 2e-1
 UP BND u_3_392 1e0
 LO BND u_3_393 2e-1
 UP BND u_3_393 1e0
 LO BND u_3_394 2e-1
 UP BND u_3_394 1e0
 LO BND u_3_395 2e-1
 UP BND u_3_395 1e0
 LO BND u_3_396 2e-1
 UP BND u_3_396 1e0
 LO BND u_3_397 2e-1
 UP BND u_3_397 1e0
 LO BND u_3_398 2e-1
 UP BND u_3_398 1e0
 LO BND u_3_399 2e-1
 UP BND u_3_399 1e0
 LO BND u_3_400 2e-1
 UP BND u_3_400 1e0
 LO BND u_3_401 2e-1
 UP BND u_3_401 1e0
 LO BND u_3_402 2e-1
 UP BND u_3_402 1e0
 LO BND u_3_403 2e-1
 UP BND u_3_403 1e0
 LO BND u_3_404 2e-1
 UP BND u_3_404 1e0
 LO BND u_3_405 2e-1
 UP BND u_3_405 1e0
 LO BND u_3_406 2e-1
 UP BND u_3_406 1e0
 LO BND u_3_407 2e-1
 UP BND u_3_407 1e0
 LO BND u_3_408 2e-1
 UP BND u_3_408 1e0
 LO BND u_3_409 2e-1
 UP BND u_3_409 1e0
 LO BND u_3_410 2e-1
 UP BND u_3_410 1e0
 LO BND u_3_411 2e-1
 UP BND u_3_411 1e0
 LO BND u_3_412 2e-1
 UP BND u_3_412 1e0
 LO BND u_3_413 2e-1
 UP BND u_3_413 1e0
 LO BND u_3_414 2e-1
 UP BND u_3_414 1e0
 LO BND u_3_415 2e-1
 UP BND u_3_415 1e0
 LO BND u_3_416 2e-1
 UP BND u_3_416 1e0
 LO BND u_3_417 2e-1
 UP BND u_3_417 1e0
 LO BND u_3_418 2e-1
 UP BND u_3_418 1e0
 LO BND u_3_419 2e-1
 UP BND u_3_419 1e0
 LO BND u_3_420 2e-1
 UP BND u_3_420 1e0
 LO BND u_3_421 2e-1
 UP BND u_3_421 1e0
 LO BND u_3_422 2e-1
 UP BND u_3_422 1e0
 LO BND u_3_423 2e-1
 UP BND u_3_423 1e0
 LO BND u_3_424 2e-1
 UP BND u_3_424 1e0
 LO BND u_3_425 2e-1
 UP BND u_3_425 1e0
 LO BND u_3_426 2e-1
 UP BND u_3_426 1e0
 LO BND u_3_427 2e-1
 UP BND u_3_427 1e0
 LO BND u_3_428 2e-1
 UP BND u_3_428 1e0
 LO BND u_3_429 2e-1
 UP BND u_3_429 1e0
 LO BND u_3_430 2e-1
 UP BND u_3_430 1e0
 LO BND u_3_431 2e-1
 UP BND u_3_431 1e0
 LO BND u_3_432 2e-1
 UP BND u_3_432 1e0
 LO BND u_3_433 2e-1
 UP BND u_3_433 1e0
 LO BND u_3_434 2e-1
 UP BND u_3_434 1e0
 LO BND u_3_435 2e-1
 UP BND u_3_435 1e0
 LO BND u_3_436 2e-1
 UP BND u_3_436 1e0
 LO BND u_3_437 2e-1
 UP BND u_3_437 1e0
 LO BND u_3_438 2e-1
 UP BND u_3_438 1e0
 LO BND u_3_439 2e-1
 UP BND u_3_439 1e0
 LO BND u_3_440 2e-1
 UP BND u_3_440 1e0
 LO BND u_3_441 2e-1
 UP BND u_3_441 1e0
 LO BND u_3_442 2e-1
 UP BND u_3_442 1e0
 LO BND u_3_443 2e-1
 UP BND u_3_443 1e0
 LO BND u_3_444 2e-1
 UP BND u_3_444 1e0
 LO BND u_3_445 2e-1
 UP BND u_3_445 1e0
 LO BND u_3_446 2e-1
 UP BND u_3_446 1e0
 LO BND u_3_447 2e-1
 UP BND u_3_447 1e0
 LO BND u_3_448 2e-1
 UP BND u_3_448 1e0
 LO BND u_3_449 2e-1
 UP BND u_3_449 1e0
 LO BND u_3_450 2e-1
 UP BND u_3_450 1e0
 LO BND u_3_451 2e-1
 UP BND u_3_451 1e0
 LO BND u_3_452 2e-1
 UP BND u_3_452 1e0
 LO BND u_3_453 2e-1
 UP BND u_3_453 1e0
 LO BND u_3_454 2e-1
 UP BND u_3_454 1e0
 LO BND u_3_455 2e-1
 UP BND u_3_455 1e0
 LO BND u_3_456 2e-1
 UP BND u_3_456 1e0
 LO BND u_3_457 2e-1
 UP BND u_3_457 1e0
 LO BND u_3_458 2e-1
 UP BND u_3_458 1e0
 LO BND u_3_459 2e-1
 UP BND u_3_459 1e0
 LO BND u_3_460 2e-1
 UP BND u_3_460 1e0
 LO BND u_3_461 2e-1
 UP BND u_3_461 1e0
 LO BND u_3_462 2e-1
 UP BND u_3_462 1e0
 LO BND u_3_463 2e-1
 UP BND u_3_463 1e0
 LO BND u_3_464 2e-1
 UP BND u_3_464 1e0
 LO BND u_3_465 2e-1
 UP BND u_3_465 1e0
 LO BND u_3_466 2e-1
 UP BND u_3_466 1e0
 LO BND u_3_467 2e-1
 UP BND u_3_467 1e0
 LO BND u_3_468 2e-1
 UP BND u_3_468 1e0
 LO BND u_3_469 2e-1
 UP BND u_3_469 1e0
 LO BND u_3_470 2e-1
 UP BND u_3_470 1e0
 LO BND u_3_471 2e-1
 UP BND u_3_471 1e0
 LO BND u_3_472 2e-1
 UP BND u_3_472 1e0
 LO BND u_3_473 2e-1
 UP BND u_3_473 1e0
 LO BND u_3_474 2e-1
 UP BND u_3_474 1e0
 LO BND u_3_475 2e-1
 UP BND u_3_475 1e0
 LO BND u_3_476 2e-1
 UP BND u_3_476 1e0
 LO BND u_3_477 2e-1
 UP BND u_3_477 1e0
 LO BND u_3_478 2e-1
 UP BND u_3_478 1e0
 LO BND u_3_479 2e-1
 UP BND u_3_479 1e0
 LO BND u_3_480 2e-1
 UP BND u_3_480 1e0
 LO BND u_3_481 2e-1
 UP BND u_3_481 1e0
 LO BND u_3_482 2e-1
 UP BND u_3_482 1e0
 LO BND u_3_483 2e-1
 UP BND u_3_483 1e0
 LO BND u_3_484 2e-1
 UP BND u_3_484 1e0
 LO BND u_3_485 2e-1
 UP BND u_3_485 1e0
 LO BND u_3_486 2e-1
 UP BND u_3_486 1e0
 LO BND u_3_487 2e-1
 UP BND u_3_487 1e0
 LO BND u_3_488 2e-1
 UP BND u_3_488 1e0
 LO BND u_3_489 2e-1
 UP BND u_3_489 1e0
 LO BND u_3_490 2e-1
 UP BND u_3_490 1e0
 LO BND u_3_491 2e-1
 UP BND u_3_491 1e0
 LO BND u_3_492 2e-1
 UP BND u_3_492 1e0
 LO BND u_3_493 2e-1
 UP BND u_3_493 1e0
 LO BND u_3_494 2e-1
 UP BND u_3_494 1e0
 LO BND u_3_495 2e-1
 UP BND u_3_495 1e0
 LO BND u_3_496 2e-1
 UP BND u_3_496 1e0
 LO BND u_3_497 2e-1
 UP BND u_3_497 1e0
 LO BND u_3_498 2e-1
 UP BND u_3_498 1e0
 LO BND u_3_499 2e-1
 UP BND u_3_499 1e0
 LO BND u_3_500 2e-1
 UP BND u_3_500 1e0
 LO BND u_3_501 2e-1
 UP BND u_3_501 1e0
 LO BND u_3_502 2e-1
 UP BND u_3_502 1e0
 LO BND u_3_503 2e-1
 UP BND u_3_503 1e0
 LO BND u_3_504 2e-1
 UP BND u_3_504 1e0
 LO BND u_3_505 2e-1
 UP BND u_3_505 1e0
 LO BND u_3_506 2e-1
 UP BND u_3_506 1e0
 LO BND u_3_507 2e-1
 UP BND u_3_507 1e0
 LO BND u_3_508 2e-1
 UP BND u_3_508 1e0
 LO BND u_3_509 2e-1
 UP BND u_3_509 1e0
 LO BND u_3_510 2e-1
 UP BND u_3_510 1e0
 LO BND u_3_511 2e-1
 UP BND u_3_511 1e0
 LO BND u_3_512 2e-1
 UP BND u_3_512 1e0
 LO BND u_3_513 2e-1
 UP BND u_3_513 1e0
 LO BND u_3_514 2e-1
 UP BND u_3_514 1e0
 LO BND u_3_515 2e-1
 UP BND u_3_515 1e0
 LO BND u_3_516 2e-1
 UP BND u_3_516 1e0
 LO BND u_3_517 2e-1
 UP BND u_3_517 1e0
 LO BND u_3_518 2e-1
 UP BND u_3_518 1e0
 LO BND u_3_519 2e-1
 UP BND u_3_519 1e0
 LO BND u_3_520 2e-1
 UP BND u_3_520 1e0
 LO BND u_3_521 2e-1
 UP BND u_3_521 1e0
 LO BND u_3_522 2e-1
 UP BND u_3_522 1e0
 LO BND u_3_523 2e-1
 UP BND u_3_523 1e0
 LO BND u_3_524 2e-1
 UP BND u_3_524 1e0
 LO BND u_3_525 2e-1
 UP BND u_3_525 1e0
 LO BND u_3_526 2e-1
 UP BND u_3_526 1e0
 LO BND u_3_527 2e-1
 UP BND u_3_527 1e0
 LO BND u_3_528 2e-1
 UP BND u_3_528 1e0
 LO BND u_3_529 2e-1
 UP BND u_3_529 1e0
 LO BND u_3_530 2e-1
 UP BND u_3_530 1e0
 LO BND u_3_531 2e-1
 UP BND u_3_531 1e0
 LO BND u_3_532 2e-1
 UP BND u_3_532 1e0
 LO BND u_3_533 2e-1
 UP BND u_3_533 1e0
 LO BND u_3_534 2e-1
 UP BND u_3_534 1e0
 LO BND u_3_535 2e-1
 UP BND u_3_535 1e0
 LO BND u_3_536 2e-1
 UP BND u_3_536 1e0
 LO BND u_3_537 2e-1
 UP BND u_3_537 1e0
 LO BND u_3_538 2e-1
 UP BND u_3_538 1e0
 LO BND u_3_539 2e-1
 UP BND u_3_539 1e0
 LO BND u_3_540 2e-1
 UP BND u_3_540 1e0
 LO BND u_3_541 2e-1
 UP BND u_3_541 1e0
 LO BND u_3_542 2e-1
 UP BND u_3_542 1e0
 LO BND u_3_543 2e-1
 UP BND u_3_543 1e0
 LO BND u_3_544 2e-1
 UP BND u_3_544 1e0
 LO BND u_3_545 2e-1
 UP BND u_3_545 1e0
 LO BND u_3_546 2e-1
 UP BND u_3_546 1e0
 LO BND u_3_547 2e-1
 UP BND u_3_547 1e0
 LO BND u_3_548 2e-1
 UP BND u_3_548 1e0
 LO BND u_3_549 2e-1
 UP BND u_3_549 1e0
 LO BND u_3_550 2e-1
 UP BND u_3_550 1e0
 LO BND u_3_551 2e-1
 UP BND u_3_551 1e0
 LO BND u_3_552 2e-1
 UP BND u_3_552 1e0
 LO BND u_3_553 2e-1
 UP BND u_3_553 1e0
 LO BND u_3_554 2e-1
 UP BND u_3_554 1e0
 LO BND u_3_555 2e-1
 UP BND u_3_555 1e0
 LO BND u_3_556 2e-1
 UP BND u_3_556 1e0
 LO BND u_3_557 2e-1
 UP BND u_3_557 1e0
 LO BND u_3_558 2e-1
 UP BND u_3_558 1e0
 LO BND u_3_559 2e-1
 UP BND u_3_559 1e0
 LO BND u_3_560 2e-1
 UP BND u_3_560 1e0
 LO BND u_3_561 2e-1
 UP BND u_3_561 1e0
 LO BND u_3_562 2e-1
 UP BND u_3_562 1e0
 LO BND u_3_563 2e-1
 UP BND u_3_563 1e0
 LO BND u_3_564 2e-1
 UP BND u_3_564 1e0
 LO BND u_3_565 2e-1
 UP BND u_3_565 1e0
 LO BND u_3_566 2e-1
 UP BND u_3_566 1e0
 LO BND u_3_567 2e-1
 UP BND u_3_567 1e0
 LO BND u_3_568 2e-1
 UP BND u_3_568 1e0
 LO BND u_3_569 2e-1
 UP BND u_3_569 1e0
 LO BND u_3_570 2e-1
 UP BND u_3_570 1e0
 LO BND u_3_571 2e-1
 UP BND u_3_571 1e0
 LO BND u_3_572 2e-1
 UP BND u_3_572 1e0
 LO BND u_3_573 2e-1
 UP BND u_3_573 1e0
 LO BND u_3_574 2e-1
 UP BND u_3_574 1e0
 LO BND u_3_575 2e-1
 UP BND u_3_575 1e0
 LO BND u_3_576 2e-1
 UP BND u_3_576 1e0
 LO BND u_3_577 2e-1
 UP BND u_3_577 1e0
 LO BND u_3_578 2e-1
 UP BND u_3_578 1e0
 LO BND u_3_579 2e-1
 UP BND u_3_579 1e0
 LO BND u_3_580 2e-1
 UP BND u_3_580 1e0
 LO BND u_3_581 2e-1
 UP BND u_3_581 1e0
 LO BND u_3_582 2e-1
 UP BND u_3_582 1e0
 LO BND u_3_583 2e-1
 UP BND u_3_583 1e0
 LO BND u_3_584 2e-1
 UP BND u_3_584 1e0
 LO BND u_3_585 2e-1
 UP BND u_3_585 1e0
 LO BND u_3_586 2e-1
 UP BND u_3_586 1e0
 LO BND u_3_587 2e-1
 UP BND u_3_587 1e0
 LO BND u_3_588 2e-1
 UP BND u_3_588 1e0
 LO BND u_3_589 2e-1
 UP BND u_3_589 1e0
 LO BND u_3_590 2e-1
 UP BND u_3_590 1e0
 LO BND u_3_591 2e-1
 UP BND u_3_591 1e0
 LO BND u_3_592 2e-1
 UP BND u_3_592 1e0
 LO BND u_3_593 2e-1
 UP BND u_3_593 1e0
 LO BND u_3_594 2e-1
 UP BND u_3_594 1e0
 LO BND u_3_595 2e-1
 UP BND u_3_595 1e0
 LO BND u_3_596 2e-1
 UP BND u_3_596 1e0
 LO BND u_3_597 2e-1
 UP BND u_3_597 1e0
 LO BND u_3_598 2e-1
 UP BND u_3_598 1e0
 LO BND u_3_599 2e-1
 UP BND u_3_599 1e0
 LO BND u_3_600 2e-1
 UP BND u_3_600 1e0
 LO BND u_3_601 2e-1
 UP BND u_3_601 1e0
 LO BND u_3_602 2e-1
 UP BND u_3_602 1e0
 LO BND u_3_603 2e-1
 UP BND u_3_603 1e0
 LO BND u_3_604 2e-1
 UP BND u_3_604 1e0
 LO BND u_3_605 2e-1
 UP BND u_3_605 1e0
 LO BND u_3_606 2e-1
 UP BND u_3_606 1e0
 LO BND u_3_607 2e-1
 UP BND u_3_607 1e0
 LO BND u_3_608 2e-1
 UP BND u_3_608 1e0
 LO BND u_3_609 2e-1
 UP BND u_3_609 1e0
 LO BND u_3_610 2e-1
 UP BND u_3_610 1e0
 LO BND u_3_611 2e-1
 UP BND u_3_611 1e0
 LO BND u_3_612 2e-1
 UP BND u_3_612 1e0
 LO BND u_3_613 2e-1
 UP BND u_3_613 1e0
 LO BND u_3_614 2e-1
 UP BND u_3_614 1e0
 LO BND u_3_615 2e-1
 UP BND u_3_615 1e0
 LO BND u_3_616 2e-1
 UP BND u_3_616 1e0
 LO BND u_3_617 2e-1
 UP BND u_3_617 1e0
 LO BND u_3_618 2e-1
 UP BND u_3_618 1e0
 LO BND u_3_619 2e-1
 UP BND u_3_619 1e0
 LO BND u_3_620 2e-1
 UP BND u_3_620 1e0
 LO BND u_3_621 2e-1
 UP BND u_3_621 1e0
 LO BND u_3_622 2e-1
 UP BND u_3_622 1e0
 LO BND u_3_623 2e-1
 UP BND u_3_623 1e0
 LO BND u_3_624 2e-1
 UP BND u_3_624 1e0
 LO BND u_3_625 2e-1
 UP BND u_3_625 1e0
 LO BND u_3_626 2e-1
 UP BND u_3_626 1e0
 LO BND u_3_627 2e-1
 UP BND u_3_627 1e0
 LO BND u_3_628 2e-1
 UP BND u_3_628 1e0
 LO BND u_3_629 2e-1
 UP BND u_3_629 1e0
 LO BND u_3_630 2e-1
 UP BND u_3_630 1e0
 LO BND u_3_631 2e-1
 UP BND u_3_631 1e0
 LO BND u_3_632 2e-1
 UP BND u_3_632 1e0
 LO BND u_3_633 2e-1
 UP BND u_3_633 1e0
 LO BND u_3_634 2e-1
 UP BND u_3_634 1e0
 LO BND u_3_635 2e-1
 UP BND u_3_635 1e0
 LO BND u_3_636 2e-1
 UP BND u_3_636 1e0
 LO BND u_3_637 2e-1
 UP BND u_3_637 1e0
 LO BND u_3_638 2e-1
 UP BND u_3_638 1e0
 LO BND u_3_639 2e-1
 UP BND u_3_639 1e0
 LO BND u_3_640 2e-1
 UP BND u_3_640 1e0
 LO BND u_3_641 2e-1
 UP BND u_3_641 1e0
 LO BND u_3_642 2e-1
 UP BND u_3_642 1e0
 LO BND u_3_643 2e-1
 UP BND u_3_643 1e0
 LO BND u_3_644 2e-1
 UP BND u_3_644 1e0
 LO BND u_3_645 2e-1
 UP BND u_3_645 1e0
 LO BND u_3_646 2e-1
 UP BND u_3_646 1e0
 LO BND u_3_647 2e-1
 UP BND u_3_647 1e0
 LO BND u_3_648 2e-1
 UP BND u_3_648 1e0
 LO BND u_3_649 2e-1
 UP BND u_3_649 1e0
 LO BND u_3_650 2e-1
 UP BND u_3_650 1e0
 LO BND u_3_651 2e-1
 UP BND u_3_651 1e0
 LO BND u_3_652 2e-1
 UP BND u_3_652 1e0
 LO BND u_3_653 2e-1
 UP BND u_3_653 1e0
 LO BND u_3_654 2e-1
 UP BND u_3_654 1e0
 LO BND u_3_655 2e-1
 UP BND u_3_655 1e0
 LO BND u_3_656 2e-1
 UP BND u_3_656 1e0
 LO BND u_3_657 2e-1
 UP BND u_3_657 1e0
 LO BND u_3_658 2e-1
 UP BND u_3_658 1e0
 LO BND u_3_659 2e-1
 UP BND u_3_659 1e0
 LO BND u_3_660 2e-1
 UP BND u_3_660 1e0
 LO BND u_3_661 2e-1
 UP BND u_3_661 1e0
 LO BND u_3_662 2e-1
 UP BND u_3_662 1e0
 LO BND u_3_663 2e-1
 UP BND u_3_663 1e0
 LO BND u_3_664 2e-1
 UP BND u_3_664 1e0
 LO BND u_3_665 2e-1
 UP BND u_3_665 1e0
 LO BND u_3_666 2e-1
 UP BND u_3_666 1e0
 LO BND u_3_667 2e-1
 UP BND u_3_667 1e0
 LO BND u_3_668 2e-1
 UP BND u_3_668 1e0
 LO BND u_3_669 2e-1
 UP BND u_3_669 1e0
 LO BND u_3_670 2e-1
 UP BND u_3_670 1e0
 LO BND u_3_671 2e-1
 UP BND u_3_671 1e0
 LO BND u_3_672 2e-1
 UP BND u_3_672 1e0
 LO BND u_3_673 2e-1
 UP BND u_3_673 1e0
 LO BND u_3_674 2e-1
 UP BND u_3_674 1e0
 LO BND u_3_675 2e-1
 UP BND u_3_675 1e0
 LO BND u_3_676 2e-1
 UP BND u_3_676 1e0
 LO BND u_3_677 2e-1
 UP BND u_3_677 1e0
 LO BND u_3_678 2e-1
 UP BND u_3_678 1e0
 LO BND u_3_679 2e-1
 UP BND u_3_679 1e0
 LO BND u_3_680 2e-1
 UP BND u_3_680 1e0
 LO BND u_3_681 2e-1
 UP BND u_3_681 1e0
 LO BND u_3_682 2e-1
 UP BND u_3_682 1e0
 LO BND u_3_683 2e-1
 UP BND u_3_683 1e0
 LO BND u_3_684 2e-1
 UP BND u_3_684 1e0
 LO BND u_3_685 2e-1
 UP BND u_3_685 1e0
 LO BND u_3_686 2e-1
 UP BND u_3_686 1e0
 LO BND u_3_687 2e-1
 UP BND u_3_687 1e0
 LO BND u_3_688 2e-1
 UP BND u_3_688 1e0
 LO BND u_3_689 2e-1
 UP BND u_3_689 1e0
 LO BND u_3_690 2e-1
 UP BND u_3_690 1e0
 LO BND u_3_691 2e-1
 UP BND u_3_691 1e0
 LO BND u_3_692 2e-1
 UP BND u_3_692 1e0
 LO BND u_3_693 2e-1
 UP BND u_3_693 1e0
 LO BND u_3_694 2e-1
 UP BND u_3_694 1e0
 LO BND u_3_695 2e-1
 UP BND u_3_695 1e0
 LO BND u_3_696 2e-1
 UP BND u_3_696 1e0
 LO BND u_3_697 2e-1
 UP BND u_3_697 1e0
 LO BND u_3_698 2e-1
 UP BND u_3_698 1e0
 LO BND u_3_699 2e-1
 UP BND u_3_699 1e0
 FR BND th_2_2
 LO BND da_2_2 -5e3
 UP BND da_2_2 5e3
 FR BND t_2_2
 FR BND th_2_3
 LO BND da_2_3 -5e3
 UP BND da_2_3 5e3
 FR BND t_2_3
 FR BND th_2_4
 LO BND da_2_4 -5e3
 UP BND da_2_4 5e3
 FR BND t_2_4
 FR BND th_2_5
 LO BND da_2_5 -5e3
 UP BND da_2_5 5e3
 FR BND t_2_5
 FR BND th_2_6
 LO BND da_2_6 -5e3
 UP BND da_2_6 5e3
 FR BND t_2_6
 FR BND th_2_7
 LO BND da_2_7 -5e3
 UP BND da_2_7 5e3
 FR BND t_2_7
 FR BND th_2_8
 LO BND da_2_8 -5e3
 UP BND da_2_8 5e3
 FR BND t_2_8
 FR BND th_2_9
 LO BND da_2_9 -5e3
 UP BND da_2_9 5e3
 FR BND t_2_9
 FR BND th_2_10
 LO BND da_2_10 -5e3
 UP BND da_2_10 5e3
 FR BND t_2_10
 FR BND th_2_11
 LO BND da_2_11 -5e3
 UP BND da_2_11 5e3
 FR BND t_2_11
 FR BND th_2_12
 LO BND da_2_12 -5e3
 UP BND da_2_12 5e3
 FR BND t_2_12
 FR BND th_2_13
 LO BND da_2_13 -5e3
 UP BND da_2_13 5e3
 FR BND t_2_13
 FR BND th_2_14
 LO BND da_2_14 -5e3
 UP BND da_2_14 5e3
 FR BND t_2_14
 FR BND th_2_15
 LO BND da_2_15 -5e3
 UP BND da_2_15 5e3
 FR BND t_2_15
 FR BND th_2_16
 LO BND da_2_16 -5e3
 UP BND da_2_16 5e3
 FR BND t_2_16
 FR BND th_2_17
 LO BND da_2_17 -5e3
 UP BND da_2_17 5e3
 FR BND t_2_17
 FR BND th_2_18
 LO BND da_2_18 -5e3
 UP BND da_2_18 5e3
 FR BND t_2_18
 FR BND th_2_19
 LO BND da_2_19 -5e3
 UP BND da_2_19 5e3
 FR BND t_2_19
 FR BND th_2_20
 LO BND da_2_20 -5e3
 UP BND da_2_20 5e3
 FR BND t_2_20
 FR BND th_2_21
 LO BND da_2_21 -5e3
 UP BND da_2_21 5e3
 FR BND t_2_21
 FR BND th_2_22
 LO BND da_2_22 -5e3
 UP BND da_2_22 5e3
 FR BND t_2_22
 FR BND th_2_23
 LO BND da_2_23 -5e3
 UP BND da_2_23 5e3
 FR BND t_2_23
 FR BND th_2_24
 LO BND da_2_24 -5e3
 UP BND da_2_24 5e3
 FR BND t_2_24
 FR BND th_2_25
 LO BND da_2_25 -5e3
 UP BND da_2_25 5e3
 FR BND t_2_25
 FR BND th_2_26
 LO BND da_2_26 -5e3
 UP BND da_2_26 5e3
 FR BND t_2_26
 FR BND th_2_27
 LO BND da_2_27 -5e3
 UP BND da_2_27 5e3
 FR BND t_2_27
 FR BND th_2_28
 LO BND da_2_28 -5e3
 UP BND da_2_28 5e3
 FR BND t_2_28
 FR BND th_2_29
 LO BND da_2_29 -5e3
 UP BND da_2_29 5e3
 FR BND t_2_29
 FR BND th_2_30
 LO BND da_2_30 -5e3
 UP BND da_2_30 5e3
 FR BND t_2_30
 FR BND th_2_31
 LO BND da_2_31 -5e3
 UP BND da_2_31 5e3
 FR BND t_2_31
 FR BND th_2_32
 LO BND da_2_32 -5e3
 UP BND da_2_32 5e3
 FR BND t_2_32
 FR BND th_2_33
 LO BND da_2_33 -5e3
 UP BND da_2_33 5e3
 FR BND t_2_33
 FR BND th_2_34
 LO BND da_2_34 -5e3
 UP BND da_2_34 5e3
 FR BND t_2_34
 FR BND th_2_35
 LO BND da_2_35 -5e3
 UP BND da_2_35 5e3
 FR BND t_2_35
 FR BND th_2_36
 LO BND da_2_36 -5e3
 UP BND da_2_36 5e3
 FR BND t_2_36
 FR BND th_2_37
 LO BND da_2_37 -5e3
 UP BND da_2_37 5e3
 FR BND t_2_37
 FR BND th_2_38
 LO BND da_2_38 -5e3
 UP BND da_2_38 5e3
 FR BND t_2_38
 FR BND th_2_39
 LO BND da_2_39 -5e3
 UP BND da_2_39 5e3
 FR BND t_2_39
 FR BND th_2_40
 LO BND da_2_40 -5e3
 UP BND da_2_40 5e3
 FR BND t_2_40
 FR BND th_2_41
 LO BND da_2_41 -5e3
 UP BND da_2_41 5e3
 FR BND t_2_41
 FR BND th_2_42
 LO BND da_2_42 -5e3
 UP BND da_2_42 5e3
 FR BND t_2_42
 FR BND th_2_43
 LO BND da_2_43 -5e3
 UP BND da_2_43 5e3
 FR BND t_2_43
 FR BND th_2_44
 LO BND da_2_44 -5e3
 UP BND da_2_44 5e3
 FR BND t_2_44
 FR BND th_2_45
 LO BND da_2_45 -5e3
 UP BND da_2_45 5e3
 FR BND t_2_45
 FR BND th_2_46
 LO BND da_2_46 -5e3
 UP BND da_2_46 5e3
 FR BND t_2_46
 FR BND th_2_47
 LO BND da_2_47 -5e3
 UP BND da_2_47 5e3
 FR BND t_2_47
 FR BND th_2_48
 LO BND da_2_48 -5e3
 UP BND da_2_48 5e3
 FR BND t_2_48
 FR BND th_2_49
 LO BND da_2_49 -5e3
 UP BND da_2_49 5e3
 FR BND t_2_49
 FR BND th_2_50
 LO BND da_2_50 -5e3
 UP BND da_2_50 5e3
 FR BND t_2_50
 FR BND th_2_51
 LO BND da_2_51 -5e3
 UP BND da_2_51 5e3
 FR BND t_2_51
 FR BND th_2_52
 LO BND da_2_52 -5e3
 UP BND da_2_52 5e3
 FR BND t_2_52
 FR BND th_2_53
 LO BND da_2_53 -5e3
 UP BND da_2_53 5e3
 FR BND t_2_53
 FR BND th_2_54
 LO BND da_2_54 -5e3
 UP BND da_2_54 5e3
 FR BND t_2_54
 FR BND th_2_55
 LO BND da_2_55 -5e3
 UP BND da_2_55 5e3
 FR BND t_2_55
 FR BND th_2_56
 LO BND da_2_56 -5e3
 UP BND da_2_56 5e3
 FR BND t_2_56
 FR BND th_2_57
 LO BND da_2_57 -5e3
 UP BND da_2_57 5e3
 FR BND t_2_57
 FR BND th_2_58
 LO BND da_2_58 -5e3
 UP BND da_2_58 5e3
 FR BND t_2_58
 FR BND th_2_59
 LO BND da_2_59 -5e3
 UP BND da_2_59 5e3
 FR BND t_2_59
 FR BND th_2_60
 LO BND da_2_60 -5e3
 UP BND da_2_60 5e3
 FR BND t_2_60
 FR BND th_2_61
 LO BND da_2_61 -5e3
 UP BND da_2_61 5e3
 FR BND t_2_61
 FR BND th_2_62
 LO BND da_2_62 -5e3
 UP BND da_2_62 5e3
 FR BND t_2_62
 FR BND th_2_63
 LO BND da_2_63 -5e3
 UP BND da_2_63 5e3
 FR BND t_2_63
 FR BND th_2_64
 LO BND da_2_64 -5e3
 UP BND da_2_64 5e3
 FR BND t_2_64
 FR BND th_2_65
 LO BND da_2_65 -5e3
 UP BND da_2_65 5e3
 FR BND t_2_65
 FR BND th_2_66
 LO BND da_2_66 -5e3
 UP BND da_2_66 5e3
 FR BND t_2_66
 FR BND th_2_67
 LO BND da_2_67 -5e3
 UP BND da_2_67 5e3
 FR BND t_2_67
 FR BND th_2_68
 LO BND da_2_68 -5e3
 UP BND da_2_68 5e3
 FR BND t_2_68
 FR BND th_2_69
 LO BND da_2_69 -5e3
 UP BND da_2_69 5e3
 FR BND t_2_69
 FR BND th_2_70
 LO BND da_2_70 -5e3
 UP BND da_2_70 5e3
 FR BND t_2_70
 FR BND th_2_71
 LO BND da_2_71 -5e3
 UP BND da_2_71 5e3
 FR BND t_2_71
 FR BND th_2_72
 LO BND da_2_72 -5e3
 UP BND da_2_72 5e3
 FR BND t_2_72
 FR BND th_2_73
 LO BND da_2_73 -5e3
 UP BND da_2_73 5e3
 FR BND t_2_73
 FR BND th_2_74
 LO BND da_2_74 -5e3
 UP BND da_2_74 5e3
 FR BND t_2_74
 FR BND th_2_75
 LO BND da_2_75 -5e3
 UP BND da_2_75 5e3
 FR BND t_2_75
 FR BND th_2_76
 LO BND da_2_76 -5e3
 UP BND da_2_76 5e3
 FR BND t_2_76
 FR BND th_2_77
 LO BND da_2_77 -5e3
 UP BND da_2_77 5e3
 FR BND t_2_77
 FR BND th_2_78
 LO BND da_2_78 -5e3
 UP BND da_2_78 5e3
 FR BND t_2_78
 FR BND th_2_79
 LO BND da_2_79 -5e3
 UP BND da_2_79 5e3
 FR BND t_2_79
 FR BND th_2_80
 LO BND da_2_80 -5e3
 UP BND da_2_80 5e3
 FR BND t_2_80
 FR BND th_2_81
 LO BND da_2_81 -5e3
 UP BND da_2_81 5e3
 FR BND t_2_81
 FR BND th_2_82
 LO BND da_2_82 -5e3
 UP BND da_2_82 5e3
 FR BND t_2_82
 FR BND th_2_83
 LO BND da_2_83 -5e3
 UP BND da_2_83 5e3
 FR BND t_2_83
 FR BND th_2_84
 LO BND da_2_84 -5e3
 UP BND da_2_84 5e3
 FR BND t_2_84
 FR BND th_2_85
 LO BND da_2_85 -5e3
 UP BND da_2_85 5e3
 FR BND t_2_85
 FR BND th_2_86
 LO BND da_2_86 -5e3
 UP BND da_2_86 5e3
 FR BND t_2_86
 FR BND th_2_87
 LO BND da_2_87 -5e3
 UP BND da_2_87 5e3
 FR BND t_2_87
 FR BND th_2_88
 LO BND da_2_88 -5e3
 UP BND da_2_88 5e3
 FR BND t_2_88
 FR BND th_2_89
 LO BND da_2_89 -5e3
 UP BND da_2_89 5e3
 FR BND t_2_89
 FR BND th_2_90
 LO BND da_2_90 -5e3
 UP BND da_2_90 5e3
 FR BND t_2_90
 FR BND th_2_91
 LO BND da_2_91 -5e3
 UP BND da_2_91 5e3
 FR BND t_2_91
 FR BND th_2_92
 LO BND da_2_92 -5e3
 UP BND da_2_92 5e3
 FR BND t_2_92
 FR BND th_2_93
 LO BND da_2_93 -5e3
 UP BND da_2_93 5e3
 FR BND t_2_93
 FR BND th_2_94
 LO BND da_2_94 -5e3
 UP BND da_2_94 5e3
 FR BND t_2_94
 FR BND th_2_95
 LO BND da_2_95 -5e3
 UP BND da_2_95 5e3
 FR BND t_2_95
 FR BND th_2_96
 LO BND da_2_96 -5e3
 UP BND da_2_96 5e3
 FR BND t_2_96
 FR BND th_2_97
 LO BND da_2_97 -5e3
 UP BND da_2_97 5e3
 FR BND t_2_97
 FR BND th_2_98
 LO BND da_2_98 -5e3
 UP BND da_2_98 5e3
 FR BND t_2_98
 FR BND th_2_99
 LO BND da_2_99 -5e3
 UP BND da_2_99 5e3
 FR BND t_2_99
 FR BND th_2_100
 LO BND da_2_100 -5e3
 UP BND da_2_100 5e3
 FR BND t_2_100
 FR BND th_2_101
 LO BND da_2_101 -5e3
 UP BND da_2_101 5e3
 FR BND t_2_101
 FR BND th_2_102
 LO BND da_2_102 -5e3
 UP BND da_2_102 5e3
 FR BND t_2_102
 FR BND th_2_103
 LO BND da_2_103 -5e3
 UP BND da_2_103 5e3
 FR BND t_2_103
 FR BND th_2_104
 LO BND da_2_104 -5e3
 UP BND da_2_104 5e3
 FR BND t_2_104
 FR BND th_2_105
 LO BND da_2_105 -5e3
 UP BND da_2_105 5e3
 FR BND t_2_105
 FR BND th_2_106
 LO BND da_2_106 -5e3
 UP BND da_2_106 5e3
 FR BND t_2_106
 FR BND th_2_107
 LO BND da_2_107 -5e3
 UP BND da_2_107 5e3
 FR BND t_2_107
 FR BND th_2_108
 LO BND da_2_108 -5e3
 UP BND da_2_108 5e3
 FR BND t_2_108
 FR BND th_2_109
 LO BND da_2_109 -5e3
 UP BND da_2_109 5e3
 FR BND t_2_109
 FR BND th_2_110
 LO BND da_2_110 -5e3
 UP BND da_2_110 5e3
 FR BND t_2_110
 FR BND th_2_111
 LO BND da_2_111 -5e3
 UP BND da_2_111 5e3
 FR BND t_2_111
 FR BND th_2_112
 LO BND da_2_112 -5e3
 UP BND da_2_112 5e3
 FR BND t_2_112
 FR BND th_2_113
 LO BND da_2_113 -5e3
 UP BND da_2_113 5e3
 FR BND t_2_113
 FR BND th_2_114
 LO BND da_2_114 -5e3
 UP BND da_2_114 5e3
 FR BND t_2_114
 FR BND th_2_115
 LO BND da_2_115 -5e3
 UP BND da_2_115 5e3
 FR BND t_2_115
 FR BND th_2_116
 LO BND da_2_116 -5e3
 UP BND da_2_116 5e3
 FR BND t_2_116
 FR BND th_2_117
 LO BND da_2_117 -5e3
 UP BND da_2_117 5e3
 FR BND t_2_117
 FR BND th_2_118
 LO BND da_2_118 -5e3
 UP BND da_2_118 5e3
 FR BND t_2_118
 FR BND th_2_119
 LO BND da_2_119 -5e3
 UP BND da_2_119 5e3
 FR BND t_2_119
 FR BND th_2_120
 LO BND da_2_120 -5e3
 UP BND da_2_120 5e3
 FR BND t_2_120
 FR BND th_2_121
 LO BND da_2_121 -5e3
 UP BND da_2_121 5e3
 FR BND t_2_121
 FR BND th_2_122
 LO BND da_2_122 -5e3
 UP BND da_2_122 5e3
 FR BND t_2_122
 FR BND th_2_123
 LO BND da_2_123 -5e3
 UP BND da_2_123 5e3
 FR BND t_2_123
 FR BND th_2_124
 LO BND da_2_124 -5e3
 UP BND da_2_124 5e3
 FR BND t_2_124
 FR BND th_2_125
 LO BND da_2_125 -5e3
 UP BND da_2_125 5e3
 FR BND t_2_125
 FR BND th_2_126
 LO BND da_2_126 -5e3
 UP BND da_2_126 5e3
 FR BND t_2_126
 FR BND th_2_127
 LO BND da_2_127 -5e3
 UP BND da_2_127 5e3
 FR BND t_2_127
 FR BND th_2_128
 LO BND da_2_128 -5e3
 UP BND da_2_128 5e3
 FR BND t_2_128
 FR BND th_2_129
 LO BND da_2_129 -5e3
 UP BND da_2_129 5e3
 FR BND t_2_129
 FR BND th_2_130
 LO BND da_2_130 -5e3
 UP BND da_2_130 5e3
 FR BND t_2_130
 FR BND th_2_131
 LO BND da_2_131 -5e3
 UP BND da_2_131 5e3
 FR BND t_2_131
 FR BND th_2_132
 LO BND da_2_132 -5e3
 UP BND da_2_132 5e3
 FR BND t_2_132
 FR BND th_2_133
 LO BND da_2_133 -5e3
 UP BND da_2_133 5e3
 FR BND t_2_133
 FR BND th_2_134
 LO BND da_2_134 -5e3
 UP BND da_2_134 5e3
 FR BND t_2_134
 FR BND th_2_135
 LO BND da_2_135 -5e3
 UP BND da_2_135 5e3
 FR BND t_2_135
 FR BND th_2_136
 LO BND da_2_136 -5e3
 UP BND da_2_136 5e3
 FR BND t_2_136
 FR BND th_2_137
 LO BND da_2_137 -5e3
 UP BND da_2_137 5e3
 FR BND t_2_137
 FR BND th_2_138
 LO BND da_2_138 -5e3
 UP BND da_2_138 5e3
 FR BND t_2_138
 FR BND th_2_139
 LO BND da_2_139 -5e3
 UP BND da_2_139 5e3
 FR BND t_2_139
 FR BND th_2_140
 LO BND da_2_140 -5e3
 UP BND da_2_140 5e3
 FR BND t_2_140
 FR BND th_2_141
 LO BND da_2_141 -5e3
 UP BND da_2_141 5e3
 FR BND t_2_141
 FR BND th_2_142
 LO BND da_2_142 -5e3
 UP BND da_2_142 5e3
 FR BND t_2_142
 FR BND th_2_143
 LO BND da_2_143 -5e3
 UP BND da_2_143 5e3
 FR BND t_2_143
 FR BND th_2_144
 LO BND da_2_144 -5e3
 UP BND da_2_144 5e3
 FR BND t_2_144
 FR BND th_2_145
 LO BND da_2_145 -5e3
 UP BND da_2_145 5e3
 FR BND t_2_145
 FR BND th_2_146
 LO BND da_2_146 -5e3
 UP BND da_2_146 5e3
 FR BND t_2_146
 FR BND th_2_147
 LO BND da_2_147 -5e3
 UP BND da_2_147 5e3
 FR BND t_2_147
 FR BND th_2_148
 LO BND da_2_148 -5e3
 UP BND da_2_148 5e3
 FR BND t_2_148
 FR BND th_2_149
 LO BND da_2_149 -5e3
 UP BND da_2_149 5e3
 FR BND t_2_149
 FR BND th_2_150
 LO BND da_2_150 -5e3
 UP BND da_2_150 5e3
 FR BND t_2_150
 FR BND th_2_151
 LO BND da_2_151 -5e3
 UP BND da_2_151 5e3
 FR BND t_2_151
 FR BND th_2_152
 LO BND da_2_152 -5e3
 UP BND da_2_152 5e3
 FR BND t_2_152
 FR BND th_2_153
 LO BND da_2_153 -5e3
 UP BND da_2_153 5e3
 FR BND t_2_153
 FR BND th_2_154
 LO BND da_2_154 -5e3
 UP BND da_2_154 5e3
 FR BND t_2_154
 FR BND th_2_155
 LO BND da_2_155 -5e3
 UP BND da_2_155 5e3
 FR BND t_2_155
 FR BND th_2_156
 LO BND da_2_156 -5e3
 UP BND da_2_156 5e3
 FR BND t_2_156
 FR BND th_2_157
 LO BND da_2_157 -5e3
 UP BND da_2_157 5e3
 FR BND t_2_157
 FR BND th_2_158
 LO BND da_2_158 -5e3
 UP BND da_2_158 5e3
 FR BND t_2_158
 FR BND th_2_159
 LO BND da_2_159 -5e3
 UP BND da_2_159 5e3
 FR BND t_2_159
 FR BND th_2_160
 LO BND da_2_160 -5e3
 UP BND da_2_160 5e3
 FR BND t_2_160
 FR BND th_2_161
 LO BND da_2_161 -5e3
 UP BND da_2_161 5e3
 FR BND t_2_161
 FR BND th_2_162
 LO BND da_2_162 -5e3
 UP BND da_2_162 5e3
 FR BND t_2_162
 FR BND th_2_163
 LO BND da_2_163 -5e3
 UP BND da_2_163 5e3
 FR BND t_2_163
 FR BND th_2_164
 LO BND da_2_164 -5e3
 UP BND da_2_164 5e3
 FR BND t_2_164
 FR BND th_2_165
 LO BND da_2_165 -5e3
 UP BND da_2_165 5e3
 FR BND t_2_165
 FR BND th_2_166
 LO BND da_2_166 -5e3
 UP BND da_2_166 5e3
 FR BND t_2_166
 FR BND th_2_167
 LO BND da_2_167 -5e3
 UP BND da_2_167 5e3
 FR BND t_2_167
 FR BND th_2_168
 LO BND da_2_168 -5e3
 UP BND da_2_168 5e3
 FR BND t_2_168
 FR BND th_2_169
 LO BND da_2_169 -5e3
 UP BND da_2_169 5e3
 FR BND t_2_169
 FR BND th_2_170
 LO BND da_2_170 -5e3
 UP BND da_2_170 5e3
 FR BND t_2_170
 FR BND th_2_171
 LO BND da_2_171 -5e3
 UP BND da_2_171 5e3
 FR BND t_2_171
 FR BND th_2_172
 LO BND da_2_172 -5e3
 UP BND da_2_172 5e3
 FR BND t_2_172
 FR BND th_2_173
 LO BND da_2_173 -5e3
 UP BND da_2_173 5e3
 FR BND t_2_173
 FR BND th_2_174
 LO BND da_2_174 -5e3
 UP BND da_2_174 5e3
 FR BND t_2_174
 FR BND th_2_175
 LO BND da_2_175 -5e3
 UP BND da_2_175 5e3
 FR BND t_2_175
 FR BND th_2_176
 LO BND da_2_176 -5e3
 UP BND da_2_176 5e3
 FR BND t_2_176
 FR BND th_2_177
 LO BND da_2_177 -5e3
 UP BND da_2_177 5e3
 FR BND t_2_177
 FR BND th_2_178
 LO BND da_2_178 -5e3
 UP BND da_2_178 5e3
 FR BND t_2_178
 FR BND th_2_179
 LO BND da_2_179 -5e3
 UP BND da_2_179 5e3
 FR BND t_2_179
 FR BND th_2_180
 LO BND da_2_180 -5e3
 UP BND da_2_180 5e3
 FR BND t_2_180
 FR BND th_2_181
 LO BND da_2_181 -5e3
 UP BND da_2_181 5e3
 FR BND t_2_181
 FR BND th_2_182
 LO BND da_2_182 -5e3
 UP BND da_2_182 5e3
 FR BND t_2_182
 FR BND th_2_183
 LO BND da_2_183 -5e3
 UP BND da_2_183 5e3
 FR BND t_2_183
 FR BND th_2_184
 LO BND da_2_184 -5e3
 UP BND da_2_184 5e3
 FR BND t_2_184
 FR BND th_2_185
 LO BND da_2_185 -5e3
 UP BND da_2_185 5e3
 FR BND t_2_185
 FR BND th_2_186
 LO BND da_2_186 -5e3
 UP BND da_2_186 5e3
 FR BND t_2_186
 FR BND th_2_187
 LO BND da_2_187 -5e3
 UP BND da_2_187 5e3
 FR BND t_2_187
 FR BND th_2_188
 LO BND da_2_188 -5e3
 UP BND da_2_188 5e3
 FR BND t_2_188
 FR BND th_2_189
 LO BND da_2_189 -5e3
 UP BND da_2_189 5e3
 FR BND t_2_189
 FR BND th_2_190
 LO BND da_2_190 -5e3
 UP BND da_2_190 5e3
 FR BND t_2_190
 FR BND th_2_191
 LO BND da_2_191 -5e3
 UP BND da_2_191 5e3
 FR BND t_2_191
 FR BND th_2_192
 LO BND da_2_192 -5e3
 UP BND da_2_192 5e3
 FR BND t_2_192
 FR BND th_2_193
 LO BND da_2_193 -5e3
 UP BND da_2_193 5e3
 FR BND t_2_193
 FR BND th_2_194
 LO BND da_2_194 -5e3
 UP BND da_2_194 5e3
 FR BND t_2_194
 FR BND th_2_195
 LO BND da_2_195 -5e3
 UP BND da_2_195 5e3
 FR BND t_2_195
 FR BND th_2_196
 LO BND da_2_196 -5e3
 UP BND da_2_196 5e3
 FR BND t_2_196
 FR BND th_2_197
 LO BND da_2_197 -5e3
 UP BND da_2_197 5e3
 FR BND t_2_197
 FR BND th_2_198
 LO BND da_2_198 -5e3
 UP BND da_2_198 5e3
 FR BND t_2_198
 FR BND th_2_199
 LO BND da_2_199 -5e3
 UP BND da_2_199 5e3
 FR BND t_2_199
 FR BND th_2_200
 LO BND da_2_200 -5e3
 UP BND da_2_200 5e3
 FR BND t_2_200
 FR BND th_2_201
 LO BND da_2_201 -5e3
 UP BND da_2_201 5e3
 FR BND t_2_201
 FR BND th_2_202
 LO BND da_2_202 -5e3
 UP BND da_2_202 5e3
 FR BND t_2_202
 FR BND th_2_203
 LO BND da_2_203 -5e3
 UP BND da_2_203 5e3
 FR BND t_2_203
 FR BND th_2_204
 LO BND da_2_204 -5e3
 UP BND da_2_204 5e3
 FR BND t_2_204
 FR BND th_2_205
 LO BND da_2_205 -5e3
 UP BND da_2_205 5e3
 FR BND t_2_205
 FR BND th_2_206
 LO BND da_2_206 -5e3
 UP BND da_2_206 5e3
 FR BND t_2_206
 FR BND th_2_207
 LO BND da_2_207 -5e3
 UP BND da_2_207 5e3
 FR BND t_2_207
 FR BND th_2_208
 LO BND da_2_208 -5e3
 UP BND da_2_208 5e3
 FR BND t_2_208
 FR BND th_2_209
 LO BND da_2_209 -5e3
 UP BND da_2_209 5e3
 FR BND t_2_209
 FR BND th_2_210
 LO BND da_2_210 -5e3
 UP BND da_2_210 5e3
 FR BND t_2_210
 FR BND th_2_211
 LO BND da_2_211 -5e3
 UP BND da_2_211 5e3
 FR BND t_2_211
 FR BND th_2_212
 LO BND da_2_212 -5e3
 UP BND da_2_212 5e3
 FR BND t_2_212
 FR BND th_2_213
 LO BND da_2_213 -5e3
 UP BND da_2_213 5e3
 FR BND t_2_213
 FR BND th_2_214
 LO BND da_2_214 -5e3
 UP BND da_2_214 5e3
 FR BND t_2_214
 FR BND th_2_215
 LO BND da_2_215 -5e3
 UP BND da_2_215 5e3
 FR BND t_2_215
 FR BND th_2_216
 LO BND da_2_216 -5e3
 UP BND da_2_216 5e3
 FR BND t_2_216
 FR BND th_2_217
 LO BND da_2_217 -5e3
 UP BND da_2_217 5e3
 FR BND t_2_217
 FR BND th_2_218
 LO BND da_2_218 -5e3
 UP BND da_2_218 5e3
 FR BND t_2_218
 FR BND th_2_219
 LO BND da_2_219 -5e3
 UP BND da_2_219 5e3
 FR BND t_2_219
 FR BND th_2_220
 LO BND da_2_220 -5e3
 UP BND da_2_220 5e3
 FR BND t_2_220
 FR BND th_2_221
 LO BND da_2_221 -5e3
 UP BND da_2_221 5e3
 FR BND t_2_221
 FR BND th_2_222
 LO BND da_2_222 -5e3
 UP BND da_2_222 5e3
 FR BND t_2_222
 FR BND th_2_223
 LO BND da_2_223 -5e3
 UP BND da_2_223 5e3
 FR BND t_2_223
 FR BND th_2_224
 LO BND da_2_224 -5e3
 UP BND da_2_224 5e3
 FR BND t_2_224
 FR BND th_2_225
 LO BND da_2_225 -5e3
 UP BND da_2_225 5e3
 FR BND t_2_225
 FR BND th_2_226
 LO BND da_2_226 -5e3
 UP BND da_2_226 5e3
 FR BND t_2_226
 FR BND th_2_227
 LO BND da_2_227 -5e3
 UP BND da_2_227 5e3
 FR BND t_2_227
 FR BND th_2_228
 LO BND da_2_228 -5e3
 UP BND da_2_228 5e3
 FR BND t_2_228
 FR BND th_2_229
 LO BND da_2_229 -5e3
 UP BND da_2_229 5e3
 FR BND t_2_229
 FR BND th_2_230
 LO BND da_2_230 -5e3
 UP BND da_2_230 5e3
 FR BND t_2_230
 FR BND th_2_231
 LO BND da_2_231 -5e3
 UP BND da_2_231 5e3
 FR BND t_2_231
 FR BND th_2_232
 LO BND da_2_232 -5e3
 UP BND da_2_232 5e3
 FR BND t_2_232
 FR BND th_2_233
 LO BND da_2_233 -5e3
 UP BND da_2_233 5e3
 FR BND t_2_233
 FR BND th_2_234
 LO BND da_2_234 -5e3
 UP BND da_2_234 5e3
 FR BND t_2_234
 FR BND th_2_235
 LO BND da_2_235 -5e3
 UP BND da_2_235 5e3
 FR BND t_2_235
 FR BND th_2_236
 LO BND da_2_236 -5e3
 UP BND da_2_236 5e3
 FR BND t_2_236
 FR BND th_2_237
 LO BND da_2_237 -5e3
 UP BND da_2_237 5e3
 FR BND t_2_237
 FR BND th_2_238
 LO BND da_2_238 -5e3
 UP BND da_2_238 5e3
 FR BND t_2_238
 FR BND th_2_239
 LO BND da_2_239 -5e3
 UP BND da_2_239 5e3
 FR BND t_2_239
 FR BND th_2_240
 LO BND da_2_240 -5e3
 UP BND da_2_240 5e3
 FR BND t_2_240
 FR BND th_2_241
 LO BND da_2_241 -5e3
 UP BND da_2_241 5e3
 FR BND t_2_241
 FR BND th_2_242
 LO BND da_2_242 -5e3
 UP BND da_2_242 5e3
 FR BND t_2_242
 FR BND th_2_243
 LO BND da_2_243 -5e3
 UP BND da_2_243 5e3
 FR BND t_2_243
 FR BND th_2_244
 LO BND da_2_244 -5e3
 UP BND da_2_244 5e3
 FR BND t_2_244
 FR BND th_2_245
 LO BND da_2_245 -5e3
 UP BND da_2_245 5e3
 FR BND t_2_245
 FR BND th_2_246
 LO BND da_2_246 -5e3
 UP BND da_2_246 5e3
 FR BND t_2_246
 FR BND th_2_247
 LO BND da_2_247 -5e3
 UP BND da_2_247 5e3
 FR BND t_2_247
 FR BND th_2_248
 LO BND da_2_248 -5e3
 UP BND da_2_248 5e3
 FR BND t_2_248
 FR BND th_2_249
 LO BND da_2_249 -5e3
 UP BND da_2_249 5e3
 FR BND t_2_249
 FR BND th_2_250
 LO BND da_2_250 -5e3
 UP BND da_2_250 5e3
 FR BND t_2_250
 FR BND th_2_251
 LO BND da_2_251 -5e3
 UP BND da_2_251 5e3
 FR BND t_2_251
 FR BND th_2_252
 LO BND da_2_252 -5e3
 UP BND da_2_252 5e3
 FR BND t_2_252
 FR BND th_2_253
 LO BND da_2_253 -5e3
 UP BND da_2_253 5e3
 FR BND t_2_253
 FR BND th_2_254
 LO BND da_2_254 -5e3
 UP BND da_2_254 5e3
 FR BND t_2_254
 FR BND th_2_255
 LO BND da_2_255 -5e3
 UP BND da_2_255 5e3
 FR BND t_2_255
 FR BND th_2_256
 LO BND da_2_256 -5e3
 UP BND da_2_256 5e3
 FR BND t_2_256
 FR BND th_2_257
 LO BND da_2_257 -5e3
 UP BND da_2_257 5e3
 FR BND t_2_257
 FR BND th_2_258
 LO BND da_2_258 -5e3
 UP BND da_2_258 5e3
 FR BND t_2_258
 FR BND th_2_259
 LO BND da_2_259 -5e3
 UP BND da_2_259 5e3
 FR BND t_2_259
 FR BND th_2_260
 LO BND da_2_260 -5e3
 UP BND da_2_260 5e3
 FR BND t_2_260
 FR BND th_2_261
 LO BND da_2_261 -5e3
 UP BND da_2_261 5e3
 FR BND t_2_261
 FR BND th_2_262
 LO BND da_2_262 -5e3
 UP BND da_2_262 5e3
 FR BND t_2_262
 FR BND th_2_263
 LO BND da_2_263 -5e3
 UP BND da_2_263 5e3
 FR BND t_2_263
 FR BND th_2_264
 LO BND da_2_264 -5e3
 UP BND da_2_264 5e3
 FR BND t_2_264
 FR BND th_2_265
 LO BND da_2_265 -5e3
 UP BND da_2_265 5e3
 FR BND t_2_265
 FR BND th_2_266
 LO BND da_2_266 -5e3
 UP BND da_2_266 5e3
 FR BND t_2_266
 FR BND th_2_267
 LO BND da_2_267 -5e3
 UP BND da_2_267 5e3
 FR BND t_2_267
 FR BND th_2_268
 LO BND da_2_268 -5e3
 UP BND da_2_268 5e3
 FR BND t_2_268
 FR BND th_2_269
 LO BND da_2_269 -5e3
 UP BND da_2_269 5e3
 FR BND t_2_269
 FR BND th_2_270
 LO BND da_2_270 -5e3
 UP BND da_2_270 5e3
 FR BND t_2_270
 FR BND th_2_271
 LO BND da_2_271 -5e3
 UP BND da_2_271 5e3
 FR BND t_2_271
 FR BND th_2_272
 LO BND da_2_272 -5e3
 UP BND da_2_272 5e3
 FR BND t_2_272
 FR BND th_2_273
 LO BND da_2_273 -5e3
 UP BND da_2_273 5e3
 FR BND t_2_273
 FR BND th_2_274
 LO BND da_2_274 -5e3
 UP BND da_2_274 5e3
 FR BND t_2_274
 FR BND th_2_275
 LO BND da_2_275 -5e3
 UP BND da_2_275 5e3
 FR BND t_2_275
 FR BND th_2_276
 LO BND da_2_276 -5e3
 UP BND da_2_276 5e3
 FR BND t_2_276
 FR BND th_2_277
 LO BND da_2_277 -5e3
 UP BND da_2_277 5e3
 FR BND t_2_277
 FR BND th_2_278
 LO BND da_2_278 -5e3
 UP BND da_2_278 5e3
 FR BND t_2_278
 FR BND th_2_279
 LO BND da_2_279 -5e3
 UP BND da_2_279 5e3
 FR BND t_2_279
 FR BND th_2_280
 LO BND da_2_280 -5e3
 UP BND da_2_280 5e3
 FR BND t_2_280
 FR BND th_2_281
 LO BND da_2_281 -5e3
 UP BND da_2_281 5e3
 FR BND t_2_281
 FR BND th_2_282
 LO BND da_2_282 -5e3
 UP BND da_2_282 5e3
 FR BND t_2_282
 FR BND th_2_283
 LO BND da_2_283 -5e3
 UP BND da_2_283 5e3
 FR BND t_2_283
 FR BND th_2_284
 LO BND da_2_284 -5e3
 UP BND da_2_284 5e3
 FR BND t_2_284
 FR BND th_2_285
 LO BND da_2_285 -5e3
 UP BND da_2_285 5e3
 FR BND t_2_285
 FR BND th_2_286
 LO BND da_2_286 -5e3
 UP BND da_2_286 5e3
 FR BND t_2_286
 FR BND th_2_287
 LO BND da_2_287 -5e3
 UP BND da_2_287 5e3
 FR BND t_2_287
 FR BND th_2_288
 LO BND da_2_288 -5e3
 UP BND da_2_288 5e3
 FR BND t_2_288
 FR BND th_2_289
 LO BND da_2_289 -5e3
 UP BND da_2_289 5e3
 FR BND t_2_289
 FR BND th_2_290
 LO BND da_2_290 -5e3
 UP BND da_2_290 5e3
 FR BND t_2_290
 FR BND th_2_291
 LO BND da_2_291 -5e3
 UP BND da_2_291 5e3
 FR BND t_2_291
 FR BND th_2_292
 LO BND da_2_292 -5e3
 UP BND da_2_292 5e3
 FR BND t_2_292
 FR BND th_2_293
 LO BND da_2_293 -5e3
 UP BND da_2_293 5e3
 FR BND t_2_293
 FR BND th_2_294
 LO BND da_2_294 -5e3
 UP BND da_2_294 5e3
 FR BND t_2_294
 FR BND th_2_295
 LO BND da_2_295 -5e3
 UP BND da_2_295 5e3
 FR BND t_2_295
 FR BND th_2_296
 LO BND da_2_296 -5e3
 UP BND da_2_296 5e3
 FR BND t_2_296
 FR BND th_2_297
 LO BND da_2_297 -5e3
 UP BND da_2_297 5e3
 FR BND t_2_297
 FR BND th_2_298
 LO BND da_2_298 -5e3
 UP BND da_2_298 5e3
 FR BND t_2_298
 FR BND th_2_299
 LO BND da_2_299 -5e3
 UP BND da_2_299 5e3
 FR BND t_2_299
 FR BND th_2_300
 LO BND da_2_300 -5e3
 UP BND da_2_300 5e3
 FR BND t_2_300
 FR BND th_2_301
 LO BND da_2_301 -5e3
 UP BND da_2_301 5e3
 FR BND t_2_301
 FR BND th_2_302
 LO BND da_2_302 -5e3
 UP BND da_2_302 5e3
 FR BND t_2_302
 FR BND th_2_303
 LO BND da_2_303 -5e3
 UP BND da_2_303 5e3
 FR BND t_2_303
 FR BND th_2_304
 LO BND da_2_304 -5e3
 UP BND da_2_304 5e3
 FR BND t_2_304
 FR BND th_2_305
 LO BND da_2_305 -5e3
 UP BND da_2_305 5e3
 FR BND t_2_305
 FR BND th_2_306
 LO BND da_2_306 -5e3
 UP BND da_2_306 5e3
 FR BND t_2_306
 FR BND th_2_307
 LO BND da_2_307 -5e3
 UP BND da_2_307 5e3
 FR BND t_2_307
 FR BND th_2_308
 LO BND da_2_308 -5e3
 UP BND da_2_308 5e3
 FR BND t_2_308
 FR BND th_2_309
 LO BND da_2_309 -5e3
 UP BND da_2_309 5e3
 FR BND t_2_309
 FR BND th_2_310
 LO BND da_2_310 -5e3
 UP BND da_2_310 5e3
 FR BND t_2_310
 FR BND th_2_311
 LO BND da_2_311 -5e3
 UP BND da_2_311 5e3
 FR BND t_2_311
 FR BND th_2_312
 LO BND da_2_312 -5e3
 UP BND da_2_312 5e3
 FR BND t_2_312
 FR BND th_2_313
 LO BND da_2_313 -5e3
 UP BND da_2_313 5e3
 FR BND t_2_313
 FR BND th_2_314
 LO BND da_2_314 -5e3
 UP BND da_2_314 5e3
 FR BND t_2_314
 FR BND th_2_315
 LO BND da_2_315 -5e3
 UP BND da_2_315 5e3
 FR BND t_2_315
 FR BND th_2_316
 LO BND da_2_316 -5e3
 UP BND da_2_316 5e3
 FR BND t_2_316
 FR BND th_2_317
 LO BND da_2_317 -5e3
 UP BND da_2_317 5e3
 FR BND t_2_317
 FR BND th_2_318
 LO BND da_2_318 -5e3
 UP BND da_2_318 5e3
 FR BND t_2_318
 FR BND th_2_319
 LO BND da_2_319 -5e3
 UP BND da_2_319 5e3
 FR BND t_2_319
 FR BND th_2_320
 LO BND da_2_320 -5e3
 UP BND da_2_320 5e3
 FR BND t_2_320
 FR BND th_2_321
 LO BND da_2_321 -5e3
 UP BND da_2_321 5e3
 FR BND t_2_321
 FR BND th_2_322
 LO BND da_2_322 -5e3
 UP BND da_2_322 5e3
 FR BND t_2_322
 FR BND th_2_323
 LO BND da_2_323 -5e3
 UP BND da_2_323 5e3
 FR BND t_2_323
 FR BND th_2_324
 LO BND da_2_324 -5e3
 UP BND da_2_324 5e3
 FR BND t_2_324
 FR BND th_2_325
 LO BND da_2_325 -5e3
 UP BND da_2_325 5e3
 FR BND t_2_325
 FR BND th_2_326
 LO BND da_2_326 -5e3
 UP BND da_2_326 5e3
 FR BND t_2_326
 FR BND th_2_327
 LO BND da_2_327 -5e3
 UP BND da_2_327 5e3
 FR BND t_2_327
 FR BND th_2_328
 LO BND da_2_328 -5e3
 UP BND da_2_328 5e3
 FR BND t_2_328
 FR BND th_2_329
 LO BND da_2_329 -5e3
 UP BND da_2_329 5e3
 FR BND t_2_329
 FR BND th_2_330
 LO BND da_2_330 -5e3
 UP BND da_2_330 5e3
 FR BND t_2_330
 FR BND th_2_331
 LO BND da_2_331 -5e3
 UP BND da_2_331 5e3
 FR BND t_2_331
 FR BND th_2_332
 LO BND da_2_332 -5e3
 UP BND da_2_332 5e3
 FR BND t_2_332
 FR BND th_2_333
 LO BND da_2_333 -5e3
 UP BND da_2_333 5e3
 FR BND t_2_333
 FR BND th_2_334
 LO BND da_2_334 -5e3
 UP BND da_2_334 5e3
 FR BND t_2_334
 FR BND th_2_335
 LO BND da_2_335 -5e3
 UP BND da_2_335 5e3
 FR BND t_2_335
 FR BND th_2_336
 LO BND da_2_336 -5e3
 UP BND da_2_336 5e3
 FR BND t_2_336
 FR BND th_2_337
 LO BND da_2_337 -5e3
 UP BND da_2_337 5e3
 FR BND t_2_337
 FR BND th_2_338
 LO BND da_2_338 -5e3
 UP BND da_2_338 5e3
 FR BND t_2_338
 FR BND th_2_339
 LO BND da_2_339 -5e3
 UP BND da_2_339 5e3
 FR BND t_2_339
 FR BND th_2_340
 LO BND da_2_340 -5e3
 UP BND da_2_340 5e3
 FR BND t_2_340
 FR BND th_2_341
 LO BND da_2_341 -5e3
 UP BND da_2_341 5e3
 FR BND t_2_341
 FR BND th_2_342
 LO BND da_2_342 -5e3
 UP BND da_2_342 5e3
 FR BND t_2_342
 FR BND th_2_343
 LO BND da_2_343 -5e3
 UP BND da_2_343 5e3
 FR BND t_2_343
 FR BND th_2_344
 LO BND da_2_344 -5e3
 UP BND da_2_344 5e3
 FR BND t_2_344
 FR BND th_2_345
 LO BND da_2_345 -5e3
 UP BND da_2_345 5e3
 FR BND t_2_345
 FR BND th_2_346
 LO BND da_2_346 -5e3
 UP BND da_2_346 5e3
 FR BND t_2_346
 FR BND th_2_347
 LO BND da_2_347 -5e3
 UP BND da_2_347 5e3
 FR BND t_2_347
 FR BND th_2_348
 LO BND da_2_348 -5e3
 UP BND da_2_348 5e3
 FR BND t_2_348
 FR BND th_2_349
 LO BND da_2_349 -5e3
 UP BND da_2_349 5e3
 FR BND t_2_349
 FR BND th_2_350
 LO BND da_2_350 -5e3
 UP BND da_2_350 5e3
 FR BND t_2_350
 FR BND th_2_351
 LO BND da_2_351 -5e3
 UP BND da_2_351 5e3
 FR BND t_2_351
 FR BND th_2_352
 LO BND da_2_352 -5e3
 UP BND da_2_352 5e3
 FR BND t_2_352
 FR BND th_2_353
 LO BND da_2_353 -5e3
 UP BND da_2_353 5e3
 FR BND t_2_353
 FR BND th_2_354
 LO BND da_2_354 -5e3
 UP BND da_2_354 5e3
 FR BND t_2_354
 FR BND th_2_355
 LO BND da_2_355 -5e3
 UP BND da_2_355 5e3
 FR BND t_2_355
 FR BND th_2_356
 LO BND da_2_356 -5e3
 UP BND da_2_356 5e3
 FR BND t_2_356
 FR BND th_2_357
 LO BND da_2_357 -5e3
 UP BND da_2_357 5e3
 FR BND t_2_357
 FR BND th_2_358
 LO BND da_2_358 -5e3
 UP BND da_2_358 5e3
 FR BND t_2_358
 FR BND th_2_359
 LO BND da_2_359 -5e3
 UP BND da_2_359 5e3
 FR BND t_2_359
 FR BND th_2_360
 LO BND da_2_360 -5e3
 UP BND da_2_360 5e3
 FR BND t_2_360
 FR BND th_2_361
 LO BND da_2_361 -5e3
 UP BND da_2_361 5e3
 FR BND t_2_361
 FR BND th_2_362
 LO BND da_2_362 -5e3
 UP BND da_2_362 5e3
 FR BND t_2_362
 FR BND th_2_363
 LO BND da_2_363 -5e3
 UP BND da_2_363 5e3
 FR BND t_2_363
 FR BND th_2_364
 LO BND da_2_364 -5e3
 UP BND da_2_364 5e3
 FR BND t_2_364
 FR BND th_2_365
 LO BND da_2_365 -5e3
 UP BND da_2_365 5e3
 FR BND t_2_365
 FR BND th_2_366
 LO BND da_2_366 -5e3
 UP BND da_2_366 5e3
 FR BND t_2_366
 FR BND th_2_367
 LO BND da_2_367 -5e3
 UP BND da_2_367 5e3
 FR BND t_2_367
 FR BND th_2_368
 LO BND da_2_368 -5e3
 UP BND da_2_368 5e3
 FR BND t_2_368
 FR BND th_2_369
 LO BND da_2_369 -5e3
 UP BND da_2_369 5e3
 FR BND t_2_369
 FR BND th_2_370
 LO BND da_2_370 -5e3
 UP BND da_2_370 5e3
 FR BND t_2_370
 FR BND th_2_371
 LO BND da_2_371 -5e3
 UP BND da_2_371 5e3
 FR BND t_2_371
 FR BND th_2_372
 LO BND da_2_372 -5e3
 UP BND da_2_372 5e3
 FR BND t_2_372
 FR BND th_2_373
 LO BND da_2_373 -5e3
 UP BND da_2_373 5e3
 FR BND t_2_373
 FR BND th_2_374
 LO BND da_2_374 -5e3
 UP BND da_2_374 5e3
 FR BND t_2_374
 FR BND th_2_375
 LO BND da_2_375 -5e3
 UP BND da_2_375 5e3
 FR BND t_2_375
 FR BND th_2_376
 LO BND da_2_376 -5e3
 UP BND da_2_376 5e3
 FR BND t_2_376
 FR BND th_2_377
 LO BND da_2_377 -5e3
 UP BND da_2_377 5e3
 FR BND t_2_377
 FR BND th_2_378
 LO BND da_2_378 -5e3
 UP BND da_2_378 5e3
 FR BND t_2_378
 FR BND th_2_379
 LO BND da_2_379 -5e3
 UP BND da_2_379 5e3
 FR BND t_2_379
 FR BND th_2_380
 LO BND da_2_380 -5e3
 UP BND da_2_380 5e3
 FR BND t_2_380
 FR BND th_2_381
 LO BND da_2_381 -5e3
 UP BND da_2_381 5e3
 FR BND t_2_381
 FR BND th_2_382
 LO BND da_2_382 -5e3
 UP BND da_2_382 5e3
 FR BND t_2_382
 FR BND th_2_383
 LO BND da_2_383 -5e3
 UP BND da_2_383 5e3
 FR BND t_2_383
 FR BND th_2_384
 LO BND da_2_384 -5e3
 UP BND da_2_384 5e3
 FR BND t_2_384
 FR BND th_2_385
 LO BND da_2_385 -5e3
 UP BND da_2_385 5e3
 FR BND t_2_385
 FR BND th_2_386
 LO BND da_2_386 -5e3
 UP BND da_2_386 5e3
 FR BND t_2_386
 FR BND th_2_387
 LO BND da_2_387 -5e3
 UP BND da_2_387 5e3
 FR BND t_2_387
 FR BND th_2_388
 LO BND da_2_388 -5e3
 UP BND da_2_388 5e3
 FR BND t_2_388
 FR BND th_2_389
 LO BND da_2_389 -5e3
 UP BND da_2_389 5e3
 FR BND t_2_389
 FR BND th_2_390
 LO BND da_2_390 -5e3
 UP BND da_2_390 5e3
 FR BND t_2_390
 FR BND th_2_391
 LO BND da_2_391 -5e3
 UP BND da_2_391 5e3
 FR BND t_2_391
 FR BND th_2_392
 LO BND da_2_392 -5e3
 UP BND da_2_392 5e3
 FR BND t_2_392
 FR BND th_2_393
 LO BND da_2_393 -5e3
 UP BND da_2_393 5e3
 FR BND t_2_393
 FR BND th_2_394
 LO BND da_2_394 -5e3
 UP BND da_2_394 5e3
 FR BND t_2_394
 FR BND th_2_395
 LO BND da_2_395 -5e3
 UP BND da_2_395 5e3
 FR BND t_2_395
 FR BND th_2_396
 LO BND da_2_396 -5e3
 UP BND da_2_396 5e3
 FR BND t_2_396
 FR BND th_2_397
 LO BND da_2_397 -5e3
 UP BND da_2_397 5e3
 FR BND t_2_397
 FR BND th_2_398
 LO BND da_2_398 -5e3
 UP BND da_2_398 5e3
 FR BND t_2_398
 FR BND th_2_399
 LO BND da_2_399 -5e3
 UP BND da_2_399 5e3
 FR BND t_2_399
 FR BND th_2_400
 LO BND da_2_400 -5e3
 UP BND da_2_400 5e3
 FR BND t_2_400
 FR BND th_2_401
 LO BND da_2_401 -5e3
 UP BND da_2_401 5e3
 FR BND t_2_401
 FR BND th_2_402
 LO BND da_2_402 -5e3
 UP BND da_2_402 5e3
 FR BND t_2_402
 FR BND th_2_403
 LO BND da_2_403 -5e3
 UP BND da_2_403 5e3
 FR BND t_2_403
 FR BND th_2_404
 LO BND da_2_404 -5e3
 UP BND da_2_404 5e3
 FR BND t_2_404
 FR BND th_2_405
 LO BND da_2_405 -5e3
 UP BND da_2_405 5e3
 FR BND t_2_405
 FR BND th_2_406
 LO BND da_2_406 -5e3
 UP BND da_2_406 5e3
 FR BND t_2_406
 FR BND th_2_407
 LO BND da_2_407 -5e3
 UP BND da_2_407 5e3
 FR BND t_2_407
 FR BND th_2_408
 LO BND da_2_408 -5e3
 UP BND da_2_408 5e3
 FR BND t_2_408
 FR BND th_2_409
 LO BND da_2_409 -5e3
 UP BND da_2_409 5e3
 FR BND t_2_409
 FR BND th_2_410
 LO BND da_2_410 -5e3
 UP BND da_2_410 5e3
 FR BND t_2_410
 FR BND th_2_411
 LO BND da_2_411 -5e3
 UP BND da_2_411 5e3
 FR BND t_2_411
 FR BND th_2_412
 LO BND da_2_412 -5e3
 UP BND da_2_412 5e3
 FR BND t_2_412
 FR BND th_2_413
 LO BND da_2_413 -5e3
 UP BND da_2_413 5e3
 FR BND t_2_413
 FR BND th_2_414
 LO BND da_2_414 -5e3
 UP BND da_2_414 5e3
 FR BND t_2_414
 FR BND th_2_415
 LO BND da_2_415 -5e3
 UP BND da_2_415 5e3
 FR BND t_2_415
 FR BND th_2_416
 LO BND da_2_416 -5e3
 UP BND da_2_416 5e3
 FR BND t_2_416
 FR BND th_2_417
 LO BND da_2_417 -5e3
 UP BND da_2_417 5e3
 FR BND t_2_417
 FR BND th_2_418
 LO BND da_2_418 -5e3
 UP BND da_2_418 5e3
 FR BND t_2_418
 FR BND th_2_419
 LO BND da_2_419 -5e3
 UP BND da_2_419 5e3
 FR BND t_2_419
 FR BND th_2_420
 LO BND da_2_420 -5e3
 UP BND da_2_420 5e3
 FR BND t_2_420
 FR BND th_2_421
 LO BND da_2_421 -5e3
 UP BND da_2_421 5e3
 FR BND t_2_421
 FR BND th_2_422
 LO BND da_2_422 -5e3
 UP BND da_2_422 5e3
 FR BND t_2_422
 FR BND th_2_423
 LO BND da_2_423 -5e3
 UP BND da_2_423 5e3
 FR BND t_2_423
 FR BND th_2_424
 LO BND da_2_424 -5e3
 UP BND da_2_424 5e3
 FR BND t_2_424
 FR BND th_2_425
 LO BND da_2_425 -5e3
 UP BND da_2_425 5e3
 FR BND t_2_425
 FR BND th_2_426
 LO BND da_2_426 -5e3
 UP BND da_2_426 5e3
 FR BND t_2_426
 FR BND th_2_427
 LO BND da_2_427 -5e3
 UP BND da_2_427 5e3
 FR BND t_2_427
 FR BND th_2_428
 LO BND da_2_428 -5e3
 UP BND da_2_428 5e3
 FR BND t_2_428
 FR BND th_2_429
 LO BND da_2_429 -5e3
 UP BND da_2_429 5e3
 FR BND t_2_429
 FR BND th_2_430
 LO BND da_2_430 -5e3
 UP BND da_2_430 5e3
 FR BND t_2_430
 FR BND th_2_431
 LO BND da_2_431 -5e3
 UP BND da_2_431 5e3
 FR BND t_2_431
 FR BND th_2_432
 LO BND da_2_432 -5e3
 UP BND da_2_432 5e3
 FR BND t_2_432
 FR BND th_2_433
 LO BND da_2_433 -5e3
 UP BND da_2_433 5e3
 FR BND t_2_433
 FR BND th_2_434
 LO BND da_2_434 -5e3
 UP BND da_2_434 5e3
 FR BND t_2_434
 FR BND th_2_435
 LO BND da_2_435 -5e3
 UP BND da_2_435 5e3
 FR BND t_2_435
 FR BND th_2_436
 LO BND da_2_436 -5e3
 UP BND da_2_436 5e3
 FR BND t_2_436
 FR BND th_2_437
 LO BND da_2_437 -5e3
 UP BND da_2_437 5e3
 FR BND t_2_437
 FR BND th_2_438
 LO BND da_2_438 -5e3
 UP BND da_2_438 5e3
 FR BND t_2_438
 FR BND th_2_439
 LO BND da_2_439 -5e3
 UP BND da_2_439 5e3
 FR BND t_2_439
 FR BND th_2_440
 LO BND da_2_440 -5e3
 UP BND da_2_440 5e3
 FR BND t_2_440
 FR BND th_2_441
 LO BND da_2_441 -5e3
 UP BND da_2_441 5e3
 FR BND t_2_441
 FR BND th_2_442
 LO BND da_2_442 -5e3
 UP BND da_2_442 5e3
 FR BND t_2_442
 FR BND th_2_443
 LO BND da_2_443 -5e3
 UP BND da_2_443 5e3
 FR BND t_2_443
 FR BND th_2_444
 LO BND da_2_444 -5e3
 UP BND da_2_444 5e3
 FR BND t_2_444
 FR BND th_2_445
 LO BND da_2_445 -5e3
 UP BND da_2_445 5e3
 FR BND t_2_445
 FR BND th_2_446
 LO BND da_2_446 -5e3
 UP BND da_2_446 5e3
 FR BND t_2_446
 FR BND th_2_447
 LO BND da_2_447 -5e3
 UP BND da_2_447 5e3
 FR BND t_2_447
 FR BND th_2_448
 LO BND da_2_448 -5e3
 UP BND da_2_448 5e3
 FR BND t_2_448
 FR BND th_2_449
 LO BND da_2_449 -5e3
 UP BND da_2_449 5e3
 FR BND t_2_449
 FR BND th_2_450
 LO BND da_2_450 -5e3
 UP BND da_2_450 5e3
 FR BND t_2_450
 FR BND th_2_451
 LO BND da_2_451 -5e3
 UP BND da_2_451 5e3
 FR BND t_2_451
 FR BND th_2_452
 LO BND da_2_452 -5e3
 UP BND da_2_452 5e3
 FR BND t_2_452
 FR BND th_2_453
 LO BND da_2_453 -5e3
 UP BND da_2_453 5e3
 FR BND t_2_453
 FR BND th_2_454
 LO BND da_2_454 -5e3
 UP BND da_2_454 5e3
 FR BND t_2_454
 FR BND th_2_455
 LO BND da_2_455 -5e3
 UP BND da_2_455 5e3
 FR BND t_2_455
 FR BND th_2_456
 LO BND da_2_456 -5e3
 UP BND da_2_456 5e3
 FR BND t_2_456
 FR BND th_2_457
 LO BND da_2_457 -5e3
 UP BND da_2_457 5e3
 FR BND t_2_457
 FR BND th_2_458
 LO BND da_2_458 -5e3
 UP BND da_2_458 5e3
 FR BND t_2_458
 FR BND th_2_459
 LO BND da_2_459 -5e3
 UP BND da_2_459 5e3
 FR BND t_2_459
 FR BND th_2_460
 LO BND da_2_460 -5e3
 UP BND da_2_460 5e3
 FR BND t_2_460
 FR BND th_2_461
 LO BND da_2_461 -5e3
 UP BND da_2_461 5e3
 FR BND t_2_461
 FR BND th_2_462
 LO BND da_2_462 -5e3
 UP BND da_2_462 5e3
 FR BND t_2_462
 FR BND th_2_463
 LO BND da_2_463 -5e3
 UP BND da_2_463 5e3
 FR BND t_2_463
 FR BND th_2_464
 LO BND da_2_464 -5e3
 UP BND da_2_464 5e3
 FR BND t_2_464
 FR BND th_2_465
 LO BND da_2_465 -5e3
 UP BND da_2_465 5e3
 FR BND t_2_465
 FR BND th_2_466
 LO BND da_2_466 -5e3
 UP BND da_2_466 5e3
 FR BND t_2_466
 FR BND th_2_467
 LO BND da_2_467 -5e3
 UP BND da_2_467 5e3
 FR BND t_2_467
 FR BND th_2_468
 LO BND da_2_468 -5e3
 UP BND da_2_468 5e3
 FR BND t_2_468
 FR BND th_2_469
 LO BND da_2_469 -5e3
 UP BND da_2_469 5e3
 FR BND t_2_469
 FR BND th_2_470
 LO BND da_2_470 -5e3
 UP BND da_2_470 5e3
 FR BND t_2_470
 FR BND th_2_471
 LO BND da_2_471 -5e3
 UP BND da_2_471 5e3
 FR BND t_2_471
 FR BND th_2_472
 LO BND da_2_472 -5e3
 UP BND da_2_472 5e3
 FR BND t_2_472
 FR BND th_2_473
 LO BND da_2_473 -5e3
 UP BND da_2_473 5e3
 FR BND t_2_473
 FR BND th_2_474
 LO BND da_2_474 -5e3
 UP BND da_2_474 5e3
 FR BND t_2_474
 FR BND th_2_475
 LO BND da_2_475 -5e3
 UP BND da_2_475 5e3
 FR BND t_2_475
 FR BND th_2_476
 LO BND da_2_476 -5e3
 UP BND da_2_476 5e3
 FR BND t_2_476
 FR BND th_2_477
 LO BND da_2_477 -5e3
 UP BND da_2_477 5e3
 FR BND t_2_477
 FR BND th_2_478
 LO BND da_2_478 -5e3
 UP BND da_2_478 5e3
 FR BND t_2_478
 FR BND th_2_479
 LO BND da_2_479 -5e3
 UP BND da_2_479 5e3
 FR BND t_2_479
 FR BND th_2_480
 LO BND da_2_480 -5e3
 UP BND da_2_480 5e3
 FR BND t_2_480
 FR BND th_2_481
 LO BND da_2_481 -5e3
 UP BND da_2_481 5e3
 FR BND t_2_481
 FR BND th_2_482
 LO BND da_2_482 -5e3
 UP BND da_2_482 5e3
 FR BND t_2_482
 FR BND th_2_483
 LO BND da_2_483 -5e3
 UP BND da_2_483 5e3
 FR BND t_2_483
 FR BND th_2_484
 LO BND da_2_484 -5e3
 UP BND da_2_484 5e3
 FR BND t_2_484
 FR BND th_2_485
 LO BND da_2_485 -5e3
 UP BND da_2_485 5e3
 FR BND t_2_485
 FR BND th_2_486
 LO BND da_2_486 -5e3
 UP BND da_2_486 5e3
 FR BND t_2_486
 FR BND th_2_487
 LO BND da_2_487 -5e3
 UP BND da_2_487 5e3
 FR BND t_2_487
 FR BND th_2_488
 LO BND da_2_488 -5e3
 UP BND da_2_488 5e3
 FR BND t_2_488
 FR BND th_2_489
 LO BND da_2_489 -5e3
 UP BND da_2_489 5e3
 FR BND t_2_489
 FR BND th_2_490
 LO BND da_2_490 -5e3
 UP BND da_2_490 5e3
 FR BND t_2_490
 FR BND th_2_491
 LO BND da_2_491 -5e3
 UP BND da_2_491 5e3
 FR BND t_2_491
 FR BND th_2_492
 LO BND da_2_492 -5e3
 UP BND da_2_492 5e3
 FR BND t_2_492
 FR BND th_2_493
 LO BND da_2_493 -5e3
 UP BND da_2_493 5e3
 FR BND t_2_493
 FR BND th_2_494
 LO BND da_2_494 -5e3
 UP BND da_2_494 5e3
 FR BND t_2_494
 FR BND th_2_495
 LO BND da_2_495 -5e3
 UP BND da_2_495 5e3
 FR BND t_2_495
 FR BND th_2_496
 LO BND da_2_496 -5e3
 UP BND da_2_496 5e3
 FR BND t_2_496
 FR BND th_2_497
 LO BND da_2_497 -5e3
 UP BND da_2_497 5e3
 FR BND t_2_497
 FR BND th_2_498
 LO BND da_2_498 -5e3
 UP BND da_2_498 5e3
 FR BND t_2_498
 FR BND th_2_499
 LO BND da_2_499 -5e3
 UP BND da_2_499 5e3
 FR BND t_2_499
 FR BND th_2_500
 LO BND da_2_500 -5e3
 UP BND da_2_500 5e3
 FR BND t_2_500
 FR BND th_2_501
 LO BND da_2_501 -5e3
 UP BND da_2_501 5e3
 FR BND t_2_501
 FR BND th_2_502
 LO BND da_2_502 -5e3
 UP BND da_2_502 5e3
 FR BND t_2_502
 FR BND th_2_503
 LO BND da_2_503 -5e3
 UP BND da_2_503 5e3
 FR BND t_2_503
 FR BND th_2_504
 LO BND da_2_504 -5e3
 UP BND da_2_504 5e3
 FR BND t_2_504
 FR BND th_2_505
 LO BND da_2_505 -5e3
 UP BND da_2_505 5e3
 FR BND t_2_505
 FR BND th_2_506
 LO BND da_2_506 -5e3
 UP BND da_2_506 5e3
 FR BND t_2_506
 FR BND th_2_507
 LO BND da_2_507 -5e3
 UP BND da_2_507 5e3
 FR BND t_2_507
 FR BND th_2_508
 LO BND da_2_508 -5e3
 UP BND da_2_508 5e3
 FR BND t_2_508
 FR BND th_2_509
 LO BND da_2_509 -5e3
 UP BND da_2_509 5e3
 FR BND t_2_509
 FR BND th_2_510
 LO BND da_2_510 -5e3
 UP BND da_2_510 5e3
 FR BND t_2_510
 FR BND th_2_511
 LO BND da_2_511 -5e3
 UP BND da_2_511 5e3
 FR BND t_2_511
 FR BND th_2_512
 LO BND da_2_512 -5e3
 UP BND da_2_512 5e3
 FR BND t_2_512
 FR BND th_2_513
 LO BND da_2_513 -5e3
 UP BND da_2_513 5e3
 FR BND t_2_513
 FR BND th_2_514
 LO BND da_2_514 -5e3
 UP BND da_2_514 5e3
 FR BND t_2_514
 FR BND th_2_515
 LO BND da_2_515 -5e3
 UP BND da_2_515 5e3
 FR BND t_2_515
 FR BND th_2_516
 LO BND da_2_516 -5e3
 UP BND da_2_516 5e3
 FR BND t_2_516
 FR BND th_2_517
 LO BND da_2_517 -5e3
 UP BND da_2_517 5e3
 FR BND t_2_517
 FR BND th_2_518
 LO BND da_2_518 -5e3
 UP BND da_2_518 5e3
 FR BND t_2_518
 FR BND th_2_519
 LO BND da_2_519 -5e3
 UP BND da_2_519 5e3
 FR BND t_2_519
 FR BND th_2_520
 LO BND da_2_520 -5e3
 UP BND da_2_520 5e3
 FR BND t_2_520
 FR BND th_2_521
 LO BND da_2_521 -5e3
 UP BND da_2_521 5e3
 FR BND t_2_521
 FR BND th_2_522
 LO BND da_2_522 -5e3
 UP BND da_2_522 5e3
 FR BND t_2_522
 FR BND th_2_523
 LO BND da_2_523 -5e3
 UP BND da_2_523 5e3
 FR BND t_2_523
 FR BND th_2_524
 LO BND da_2_524 -5e3
 UP BND da_2_524 5e3
 FR BND t_2_524
 FR BND th_2_525
 LO BND da_2_525 -5e3
 UP BND da_2_525 5e3
 FR BND t_2_525
 FR BND th_2_526
 LO BND da_2_526 -5e3
 UP BND da_2_526 5e3
 FR BND t_2_526
 FR BND th_2_527
 LO BND da_2_527 -5e3
 UP BND da_2_527 5e3
 FR BND t_2_527
 FR BND th_2_528
 LO BND da_2_528 -5e3
 UP BND da_2_528 5e3
 FR BND t_2_528
 FR BND th_2_529
 LO BND da_2_529 -5e3
 UP BND da_2_529 5e3
 FR BND t_2_529
 FR BND th_2_530
 LO BND da_2_530 -5e3
 UP BND da_2_530 5e3
 FR BND t_2_530
 FR BND th_2_531
 LO BND da_2_531 -5e3
 UP BND da_2_531 5e3
 FR BND t_2_531
 FR BND th_2_532
 LO BND da_2_532 -5e3
 UP BND da_2_532 5e3
 FR BND t_2_532
 FR BND th_2_533
 LO BND da_2_533 -5e3
 UP BND da_2_533 5e3
 FR BND t_2_533
 FR BND th_2_534
 LO BND da_2_534 -5e3
 UP BND da_2_534 5e3
 FR BND t_2_534
 FR BND th_2_535
 LO BND da_2_535 -5e3
 UP BND da_2_535 5e3
 FR BND t_2_535
 FR BND th_2_536
 LO BND da_2_536 -5e3
 UP BND da_2_536 5e3
 FR BND t_2_536
 FR BND th_2_537
 LO BND da_2_537 -5e3
 UP BND da_2_537 5e3
 FR BND t_2_537
 FR BND th_2_538
 LO BND da_2_538 -5e3
 UP BND da_2_538 5e3
 FR BND t_2_538
 FR BND th_2_539
 LO BND da_2_539 -5e3
 UP BND da_2_539 5e3
 FR BND t_2_539
 FR BND th_2_540
 LO BND da_2_540 -5e3
 UP BND da_2_540 5e3
 FR BND t_2_540
 FR BND th_2_541
 LO BND da_2_541 -5e3
 UP BND da_2_541 5e3
 FR BND t_2_541
 FR BND th_2_542
 LO BND da_2_542 -5e3
 UP BND da_2_542 5e3
 FR BND t_2_542
 FR BND th_2_543
 LO BND da_2_543 -5e3
 UP BND da_2_543 5e3
 FR BND t_2_543
 FR BND th_2_544
 LO BND da_2_544 -5e3
 UP BND da_2_544 5e3
 FR BND t_2_544
 FR BND th_2_545
 LO BND da_2_545 -5e3
 UP BND da_2_545 5e3
 FR BND t_2_545
 FR BND th_2_546
 LO BND da_2_546 -5e3
 UP BND da_2_546 5e3
 FR BND t_2_546
 FR BND th_2_547
 LO BND da_2_547 -5e3
 UP BND da_2_547 5e3
 FR BND t_2_547
 FR BND th_2_548
 LO BND da_2_548 -5e3
 UP BND da_2_548 5e3
 FR BND t_2_548
 FR BND th_2_549
 LO BND da_2_549 -5e3
 UP BND da_2_549 5e3
 FR BND t_2_549
 FR BND th_2_550
 LO BND da_2_550 -5e3
 UP BND da_2_550 5e3
 FR BND t_2_550
 FR BND th_2_551
 LO BND da_2_551 -5e3
 UP BND da_2_551 5e3
 FR BND t_2_551
 FR BND th_2_552
 LO BND da_2_552 -5e3
 UP BND da_2_552 5e3
 FR BND t_2_552
 FR BND th_2_553
 LO BND da_2_553 -5e3
 UP BND da_2_553 5e3
 FR BND t_2_553
 FR BND th_2_554
 LO BND da_2_554 -5e3
 UP BND da_2_554 5e3
 FR BND t_2_554
 FR BND th_2_555
 LO BND da_2_555 -5e3
 UP BND da_2_555 5e3
 FR BND t_2_555
 FR BND th_2_556
 LO BND da_2_556 -5e3
 UP BND da_2_556 5e3
 FR BND t_2_556
 FR BND th_2_557
 LO BND da_2_557 -5e3
 UP BND da_2_557 5e3
 FR BND t_2_557
 FR BND th_2_558
 LO BND da_2_558 -5e3
 UP BND da_2_558 5e3
 FR BND t_2_558
 FR BND th_2_559
 LO BND da_2_559 -5e3
 UP BND da_2_559 5e3
 FR BND t_2_559
 FR BND th_2_560
 LO BND da_2_560 -5e3
 UP BND da_2_560 5e3
 FR BND t_2_560
 FR BND th_2_561
 LO BND da_2_561 -5e3
 UP BND da_2_561 5e3
 FR BND t_2_561
 FR BND th_2_562
 LO BND da_2_562 -5e3
 UP BND da_2_562 5e3
 FR BND t_2_562
 FR BND th_2_563
 LO BND da_2_563 -5e3
 UP BND da_2_563 5e3
 FR BND t_2_563
 FR BND th_2_564
 LO BND da_2_564 -5e3
 UP BND da_2_564 5e3
 FR BND t_2_564
 FR BND th_2_565
 LO BND da_2_565 -5e3
 UP BND da_2_565 5e3
 FR BND t_2_565
 FR BND th_2_566
 LO BND da_2_566 -5e3
 UP BND da_2_566 5e3
 FR BND t_2_566
 FR BND th_2_567
 LO BND da_2_567 -5e3
 UP BND da_2_567 5e3
 FR BND t_2_567
 FR BND th_2_568
 LO BND da_2_568 -5e3
 UP BND da_2_568 5e3
 FR BND t_2_568
 FR BND th_2_569
 LO BND da_2_569 -5e3
 UP BND da_2_569 5e3
 FR BND t_2_569
 FR BND th_2_570
 LO BND da_2_570 -5e3
 UP BND da_2_570 5e3
 FR BND t_2_570
 FR BND th_2_571
 LO BND da_2_571 -5e3
 UP BND da_2_571 5e3
 FR BND t_2_571
 FR BND th_2_572
 LO BND da_2_572 -5e3
 UP BND da_2_572 5e3
 FR BND t_2_572
 FR BND th_2_573
 LO BND da_2_573 -5e3
 UP BND da_2_573 5e3
 FR BND t_2_573
 FR BND th_2_574
 LO BND da_2_574 -5e3
 UP BND da_2_574 5e3
 FR BND t_2_574
 FR BND th_2_575
 LO BND da_2_575 -5e3
 UP BND da_2_575 5e3
 FR BND t_2_575
 FR BND th_2_576
 LO BND da_2_576 -5e3
 UP BND da_2_576 5e3
 FR BND t_2_576
 FR BND th_2_577
 LO BND da_2_577 -5e3
 UP BND da_2_577 5e3
 FR BND t_2_577
 FR BND th_2_578
 LO BND da_2_578 -5e3
 UP BND da_2_578 5e3
 FR BND t_2_578
 FR BND th_2_579
 LO BND da_2_579 -5e3
 UP BND da_2_579 5e3
 FR BND t_2_579
 FR BND th_2_580
 LO BND da_2_580 -5e3
 UP BND da_2_580 5e3
 FR BND t_2_580
 FR BND th_2_581
 LO BND da_2_581 -5e3
 UP BND da_2_581 5e3
 FR BND t_2_581
 FR BND th_2_582
 LO BND da_2_582 -5e3
 UP BND da_2_582 5e3
 FR BND t_2_582
 FR BND th_2_583
 LO BND da_2_583 -5e3
 UP BND da_2_583 5e3
 FR BND t_2_583
 FR BND th_2_584
 LO BND da_2_584 -5e3
 UP BND da_2_584 5e3
 FR BND t_2_584
 FR BND th_2_585
 LO BND da_2_585 -5e3
 UP BND da_2_585 5e3
 FR BND t_2_585
 FR BND th_2_586
 LO BND da_2_586 -5e3
 UP BND da_2_586 5e3
 FR BND t_2_586
 FR BND th_2_587
 LO BND da_2_587 -5e3
 UP BND da_2_587 5e3
 FR BND t_2_587
 FR BND th_2_588
 LO BND da_2_588 -5e3
 UP BND da_2_588 5e3
 FR BND t_2_588
 FR BND th_2_589
 LO BND da_2_589 -5e3
 UP BND da_2_589 5e3
 FR BND t_2_589
 FR BND th_2_590
 LO BND da_2_590 -5e3
 UP BND da_2_590 5e3
 FR BND t_2_590
 FR BND th_2_591
 LO BND da_2_591 -5e3
 UP BND da_2_591 5e3
 FR BND t_2_591
 FR BND th_2_592
 LO BND da_2_592 -5e3
 UP BND da_2_592 5e3
 FR BND t_2_592
 FR BND th_2_593
 LO BND da_2_593 -5e3
 UP BND da_2_593 5e3
 FR BND t_2_593
 FR BND th_2_594
 LO BND da_2_594 -5e3
 UP BND da_2_594 5e3
 FR BND t_2_594
 FR BND th_2_595
 LO BND da_2_595 -5e3
 UP BND da_2_595 5e3
 FR BND t_2_595
 FR BND th_2_596
 LO BND da_2_596 -5e3
 UP BND da_2_596 5e3
 FR BND t_2_596
 FR BND th_2_597
 LO BND da_2_597 -5e3
 UP BND da_2_597 5e3
 FR BND t_2_597
 FR BND th_2_598
 LO BND da_2_598 -5e3
 UP BND da_2_598 5e3
 FR BND t_2_598
 FR BND th_2_599
 LO BND da_2_599 -5e3
 UP BND da_2_599 5e3
 FR BND t_2_599
 FR BND th_2_600
 LO BND da_2_600 -5e3
 UP BND da_2_600 5e3
 FR BND t_2_600
 FR BND th_2_601
 LO BND da_2_601 -5e3
 UP BND da_2_601 5e3
 FR BND t_2_601
 FR BND th_2_602
 LO BND da_2_602 -5e3
 UP BND da_2_602 5e3
 FR BND t_2_602
 FR BND th_2_603
 LO BND da_2_603 -5e3
 UP BND da_2_603 5e3
 FR BND t_2_603
 FR BND th_2_604
 LO BND da_2_604 -5e3
 UP BND da_2_604 5e3
 FR BND t_2_604
 FR BND th_2_605
 LO BND da_2_605 -5e3
 UP BND da_2_605 5e3
 FR BND t_2_605
 FR BND th_2_606
 LO BND da_2_606 -5e3
 UP BND da_2_606 5e3
 FR BND t_2_606
 FR BND th_2_607
 LO BND da_2_607 -5e3
 UP BND da_2_607 5e3
 FR BND t_2_607
 FR BND th_2_608
 LO BND da_2_608 -5e3
 UP BND da_2_608 5e3
 FR BND t_2_608
 FR BND th_2_609
 LO BND da_2_609 -5e3
 UP BND da_2_609 5e3
 FR BND t_2_609
 FR BND th_2_610
 LO BND da_2_610 -5e3
 UP BND da_2_610 5e3
 FR BND t_2_610
 FR BND th_2_611
 LO BND da_2_611 -5e3
 UP BND da_2_611 5e3
 FR BND t_2_611
 FR BND th_2_612
 LO BND da_2_612 -5e3
 UP BND da_2_612 5e3
 FR BND t_2_612
 FR BND th_2_613
 LO BND da_2_613 -5e3
 UP BND da_2_613 5e3
 FR BND t_2_613
 FR BND th_2_614
 LO BND da_2_614 -5e3
 UP BND da_2_614 5e3
 FR BND t_2_614
 FR BND th_2_615
 LO BND da_2_615 -5e3
 UP BND da_2_615 5e3
 FR BND t_2_615
 FR BND th_2_616
 LO BND da_2_616 -5e3
 UP BND da_2_616 5e3
 FR BND t_2_616
 FR BND th_2_617
 LO BND da_2_617 -5e3
 UP BND da_2_617 5e3
 FR BND t_2_617
 FR BND th_2_618
 LO BND da_2_618 -5e3
 UP BND da_2_618 5e3
 FR BND t_2_618
 FR BND th_2_619
 LO BND da_2_619 -5e3
 UP BND da_2_619 5e3
 FR BND t_2_619
 FR BND th_2_620
 LO BND da_2_620 -5e3
 UP BND da_2_620 5e3
 FR BND t_2_620
 FR BND th_2_621
 LO BND da_2_621 -5e3
 UP BND da_2_621 5e3
 FR BND t_2_621
 FR BND th_2_622
 LO BND da_2_622 -5e3
 UP BND da_2_622 5e3
 FR BND t_2_622
 FR BND th_2_623
 LO BND da_2_623 -5e3
 UP BND da_2_623 5e3
 FR BND t_2_623
 FR BND th_2_624
 LO BND da_2_624 -5e3
 UP BND da_2_624 5e3
 FR BND t_2_624
 FR BND th_2_625
 LO BND da_2_625 -5e3
 UP BND da_2_625 5e3
 FR BND t_2_625
 FR BND th_2_626
 LO BND da_2_626 -5e3
 UP BND da_2_626 5e3
 FR BND t_2_626
 FR BND th_2_627
 LO BND da_2_627 -5e3
 UP BND da_2_627 5e3
 FR BND t_2_627
 FR BND th_2_628
 LO BND da_2_628 -5e3
 UP BND da_2_628 5e3
 FR BND t_2_628
 FR BND th_2_629
 LO BND da_2_629 -5e3
 UP BND da_2_629 5e3
 FR BND t_2_629
 FR BND th_2_630
 LO BND da_2_630 -5e3
 UP BND da_2_630 5e3
 FR BND t_2_630
 FR BND th_2_631
 LO BND da_2_631 -5e3
 UP BND da_2_631 5e3
 FR BND t_2_631
 FR BND th_2_632
 LO BND da_2_632 -5e3
 UP BND da_2_632 5e3
 FR BND t_2_632
 FR BND th_2_633
 LO BND da_2_633 -5e3
 UP BND da_2_633 5e3
 FR BND t_2_633
 FR BND th_2_634
 LO BND da_2_634 -5e3
 UP BND da_2_634 5e3
 FR BND t_2_634
 FR BND th_2_635
 LO BND da_2_635 -5e3
 UP BND da_2_635 5e3
 FR BND t_2_635
 FR BND th_2_636
 LO BND da_2_636 -5e3
 UP BND da_2_636 5e3
 FR BND t_2_636
 FR BND th_2_637
 LO BND da_2_637 -5e3
 UP BND da_2_637 5e3
 FR BND t_2_637
 FR BND th_2_638
 LO BND da_2_638 -5e3
 UP BND da_2_638 5e3
 FR BND t_2_638
 FR BND th_2_639
 LO BND da_2_639 -5e3
 UP BND da_2_639 5e3
 FR BND t_2_639
 FR BND th_2_640
 LO BND da_2_640 -5e3
 UP BND da_2_640 5e3
 FR BND t_2_640
 FR BND th_2_641
 LO BND da_2_641 -5e3
 UP BND da_2_641 5e3
 FR BND t_2_641
 FR BND th_2_642
 LO BND da_2_642 -5e3
 UP BND da_2_642 5e3
 FR BND t_2_642
 FR BND th_2_643
 LO BND da_2_643 -5e3
 UP BND da_2_643 5e3
 FR BND t_2_643
 FR BND th_2_644
 LO BND da_2_644 -5e3
 UP BND da_2_644 5e3
 FR BND t_2_644
 FR BND th_2_645
 LO BND da_2_645 -5e3
 UP BND da_2_645 5e3
 FR BND t_2_645
 FR BND th_2_646
 LO BND da_2_646 -5e3
 UP BND da_2_646 5e3
 FR BND t_2_646
 FR BND th_2_647
 LO BND da_2_647 -5e3
 UP BND da_2_647 5e3
 FR BND t_2_647
 FR BND th_2_648
 LO BND da_2_648 -5e3
 UP BND da_2_648 5e3
 FR BND t_2_648
 FR BND th_2_649
 LO BND da_2_649 -5e3
 UP BND da_2_649 5e3
 FR BND t_2_649
 FR BND th_2_650
 LO BND da_2_650 -5e3
 UP BND da_2_650 5e3
 FR BND t_2_650
 FR BND th_2_651
 LO BND da_2_651 -5e3
 UP BND da_2_651 5e3
 FR BND t_2_651
 FR BND th_2_652
 LO BND da_2_652 -5e3
 UP BND da_2_652 5e3
 FR BND t_2_652
 FR BND th_2_653
 LO BND da_2_653 -5e3
 UP BND da_2_653 5e3
 FR BND t_2_653
 FR BND th_2_654
 LO BND da_2_654 -5e3
 UP BND da_2_654 5e3
 FR BND t_2_654
 FR BND th_2_655
 LO BND da_2_655 -5e3
 UP BND da_2_655 5e3
 FR BND t_2_655
 FR BND th_2_656
 LO BND da_2_656 -5e3
 UP BND da_2_656 5e3
 FR BND t_2_656
 FR BND th_2_657
 LO BND da_2_657 -5e3
 UP BND da_2_657 5e3
 FR BND t_2_657
 FR BND th_2_658
 LO BND da_2_658 -5e3
 UP BND da_2_658 5e3
 FR BND t_2_658
 FR BND th_2_659
 LO BND da_2_659 -5e3
 UP BND da_2_659 5e3
 FR BND t_2_659
 FR BND th_2_660
 LO BND da_2_660 -5e3
 UP BND da_2_660 5e3
 FR BND t_2_660
 FR BND th_2_661
 LO BND da_2_661 -5e3
 UP BND da_2_661 5e3
 FR BND t_2_661
 FR BND th_2_662
 LO BND da_2_662 -5e3
 UP BND da_2_662 5e3
 FR BND t_2_662
 FR BND th_2_663
 LO BND da_2_663 -5e3
 UP BND da_2_663 5e3
 FR BND t_2_663
 FR BND th_2_664
 LO BND da_2_664 -5e3
 UP BND da_2_664 5e3
 FR BND t_2_664
 FR BND th_2_665
 LO BND da_2_665 -5e3
 UP BND da_2_665 5e3
 FR BND t_2_665
 FR BND th_2_666
 LO BND da_2_666 -5e3
 UP BND da_2_666 5e3
 FR BND t_2_666
 FR BND th_2_667
 LO BND da_2_667 -5e3
 UP BND da_2_667 5e3
 FR BND t_2_667
 FR BND th_2_668
 LO BND da_2_668 -5e3
 UP BND da_2_668 5e3
 FR BND t_2_668
 FR BND th_2_669
 LO BND da_2_669 -5e3
 UP BND da_2_669 5e3
 FR BND t_2_669
 FR BND th_2_670
 LO BND da_2_670 -5e3
 UP BND da_2_670 5e3
 FR BND t_2_670
 FR BND th_2_671
 LO BND da_2_671 -5e3
 UP BND da_2_671 5e3
 FR BND t_2_671
 FR BND th_2_672
 LO BND da_2_672 -5e3
 UP BND da_2_672 5e3
 FR BND t_2_672
 FR BND th_2_673
 LO BND da_2_673 -5e3
 UP BND da_2_673 5e3
 FR BND t_2_673
 FR BND th_2_674
 LO BND da_2_674 -5e3
 UP BND da_2_674 5e3
 FR BND t_2_674
 FR BND th_2_675
 LO BND da_2_675 -5e3
 UP BND da_2_675 5e3
 FR BND t_2_675
 FR BND th_2_676
 LO BND da_2_676 -5e3
 UP BND da_2_676 5e3
 FR BND t_2_676
 FR BND th_2_677
 LO BND da_2_677 -5e3
 UP BND da_2_677 5e3
 FR BND t_2_677
 FR BND th_2_678
 LO BND da_2_678 -5e3
 UP BND da_2_678 5e3
 FR BND t_2_678
 FR BND th_2_679
 LO BND da_2_679 -5e3
 UP BND da_2_679 5e3
 FR BND t_2_679
 FR BND th_2_680
 LO BND da_2_680 -5e3
 UP BND da_2_680 5e3
 FR BND t_2_680
 FR BND th_2_681
 LO BND da_2_681 -5e3
 UP BND da_2_681 5e3
 FR BND t_2_681
 FR BND th_2_682
 LO BND da_2_682 -5e3
 UP BND da_2_682 5e3
 FR BND t_2_682
 FR BND th_2_683
 LO BND da_2_683 -5e3
 UP BND da_2_683 5e3
 FR BND t_2_683
 FR BND th_2_684
 LO BND da_2_684 -5e3
 UP BND da_2_684 5e3
 FR BND t_2_684
 FR BND th_2_685
 LO BND da_2_685 -5e3
 UP BND da_2_685 5e3
 FR BND t_2_685
 FR BND th_2_686
 LO BND da_2_686 -5e3
 UP BND da_2_686 5e3
 FR BND t_2_686
 FR BND th_2_687
 LO BND da_2_687 -5e3
 UP BND da_2_687 5e3
 FR BND t_2_687
 FR BND th_2_688
 LO BND da_2_688 -5e3
 UP BND da_2_688 5e3
 FR BND t_2_688
 FR BND th_2_689
 LO BND da_2_689 -5e3
 UP BND da_2_689 5e3
 FR BND t_2_689
 FR BND th_2_690
 LO BND da_2_690 -5e3
 UP BND da_2_690 5e3
 FR BND t_2_690
 FR BND th_2_691
 LO BND da_2_691 -5e3
 UP BND da_2_691 5e3
 FR BND t_2_691
 FR BND th_2_692
 LO BND da_2_692 -5e3
 UP BND da_2_692 5e3
 FR BND t_2_692
 FR BND th_2_693
 LO BND da_2_693 -5e3
 UP BND da_2_693 5e3
 FR BND t_2_693
 FR BND th_2_694
 LO BND da_2_694 -5e3
 UP BND da_2_694 5e3
 FR BND t_2_694
 FR BND th_2_695
 LO BND da_2_695 -5e3
 UP BND da_2_695 5e3
 FR BND t_2_695
 FR BND th_2_696
 LO BND da_2_696 -5e3
 UP BND da_2_696 5e3
 FR BND t_2_696
 FR BND th_2_697
 LO BND da_2_697 -5e3
 UP BND da_2_697 5e3
 FR BND t_2_697
 FR BND th_2_698
 LO BND da_2_698 -5e3
 UP BND da_2_698 5e3
 FR BND t_2_698
 FR BND th_2_699
 LO BND da_2_699 -5e3
 UP BND da_2_699 5e3
 FR BND t_2_699
 FR BND th_2_700
 FX BND da_2_700 0e0
 FR BND t_2_700
 FR BND th_3_2
 LO BND da_3_2 -5e3
 UP BND da_3_2 5e3
 FR BND t_3_2
 FR BND th_3_3
 LO BND da_3_3 -5e3
 UP BND da_3_3 5e3
 FR BND t_3_3
 FR BND th_3_4
 LO BND da_3_4 -5e3
 UP BND da_3_4 5e3
 FR BND t_3_4
 FR BND th_3_5
 LO BND da_3_5 -5e3
 UP BND da_3_5 5e3
 FR BND t_3_5
 FR BND th_3_6
 LO BND da_3_6 -5e3
 UP BND da_3_6 5e3
 FR BND t_3_6
 FR BND th_3_7
 LO BND da_3_7 -5e3
 UP BND da_3_7 5e3
 FR BND t_3_7
 FR BND th_3_8
 LO BND da_3_8 -5e3
 UP BND da_3_8 5e3
 FR BND t_3_8
 FR BND th_3_9
 LO BND da_3_9 -5e3
 UP BND da_3_9 5e3
 FR BND t_3_9
 FR BND th_3_10
 LO BND da_3_10 -5e3
 UP BND da_3_10 5e3
 FR BND t_3_10
 FR BND th_3_11
 LO BND da_3_11 -5e3
 UP BND da_3_11 5e3
 FR BND t_3_11
 FR BND th_3_12
 LO BND da_3_12 -5e3
 UP BND da_3_12 5e3
 FR BND t_3_12
 FR BND th_3_13
 LO BND da_3_13 -5e3
 UP BND da_3_13 5e3
 FR BND t_3_13
 FR BND th_3_14
 LO BND da_3_14 -5e3
 UP BND da_3_14 5e3
 FR BND t_3_14
 FR BND th_3_15
 LO BND da_3_15 -5e3
 UP BND da_3_15 5e3
 FR BND t_3_15
 FR BND th_3_16
 LO BND da_3_16 -5e3
 UP BND da_3_16 5e3
 FR BND t_3_16
 FR BND th_3_17
 LO BND da_3_17 -5e3
 UP BND da_3_17 5e3
 FR BND t_3_17
 FR BND th_3_18
 LO BND da_3_18 -5e3
 UP BND da_3_18 5e3
 FR BND t_3_18
 FR BND th_3_19
 LO BND da_3_19 -5e3
 UP BND da_3_19 5e3
 FR BND t_3_19
 FR BND th_3_20
 LO BND da_3_20 -5e3
 UP BND da_3_20 5e3
 FR BND t_3_20
 FR BND th_3_21
 LO BND da_3_21 -5e3
 UP BND da_3_21 5e3
 FR BND t_3_21
 FR BND th_3_22
 LO BND da_3_22 -5e3
 UP BND da_3_22 5e3
 FR BND t_3_22
 FR BND th_3_23
 LO BND da_3_23 -5e3
 UP BND da_3_23 5e3
 FR BND t_3_23
 FR BND th_3_24
 LO BND da_3_24 -5e3
 UP BND da_3_24 5e3
 FR BND t_3_24
 FR BND th_3_25
 LO BND da_3_25 -5e3
 UP BND da_3_25 5e3
 FR BND t_3_25
 FR BND th_3_26
 LO BND da_3_26 -5e3
 UP BND da_3_26 5e3
 FR BND t_3_26
 FR BND th_3_27
 LO BND da_3_27 -5e3
 UP BND da_3_27 5e3
 FR BND t_3_27
 FR BND th_3_28
 LO BND da_3_28 -5e3
 UP BND da_3_28 5e3
 FR BND t_3_28
 FR BND th_3_29
 LO BND da_3_29 -5e3
 UP BND da_3_29 5e3
 FR BND t_3_29
 FR BND th_3_30
 LO BND da_3_30 -5e3
 UP BND da_3_30 5e3
 FR BND t_3_30
 FR BND th_3_31
 LO BND da_3_31 -5e3
 UP BND da_3_31 5e3
 FR BND t_3_31
 FR BND th_3_32
 LO BND da_3_32 -5e3
 UP BND da_3_32 5e3
 FR BND t_3_32
 FR BND th_3_33
 LO BND da_3_33 -5e3
 UP BND da_3_33 5e3
 FR BND t_3_33
 FR BND th_3_34
 LO BND da_3_34 -5e3
 UP BND da_3_34 5e3
 FR BND t_3_34
 FR BND th_3_35
 LO BND da_3_35 -5e3
 UP BND da_3_35 5e3
 FR BND t_3_35
 FR BND th_3_36
 LO BND da_3_36 -5e3
 UP BND da_3_36 5e3
 FR BND t_3_36
 FR BND th_3_37
 LO BND da_3_37 -5e3
 UP BND da_3_37 5e3
 FR BND t_3_37
 FR BND th_3_38
 LO BND da_3_38 -5e3
 UP BND da_3_38 5e3
 FR BND t_3_38
 FR BND th_3_39
 LO BND da_3_39 -5e3
 UP BND da_3_39 5e3
 FR BND t_3_39
 FR BND th_3_40
 LO BND da_3_40 -5e3
 UP BND da_3_40 5e3
 FR BND t_3_40
 FR BND th_3_41
 LO BND da_3_41 -5e3
 UP BND da_3_41 5e3
 FR BND t_3_41
 FR BND th_3_42
 LO BND da_3_42 -5e3
 UP BND da_3_42 5e3
 FR BND t_3_42
 FR BND th_3_43
 LO BND da_3_43 -5e3
 UP BND da_3_43 5e3
 FR BND t_3_43
 FR BND th_3_44
 LO BND da_3_44 -5e3
 UP BND da_3_44 5e3
 FR BND t_3_44
 FR BND th_3_45
 LO BND da_3_45 -5e3
 UP BND da_3_45 5e3
 FR BND t_3_45
 FR BND th_3_46
 LO BND da_3_46 -5e3
 UP BND da_3_46 5e3
 FR BND t_3_46
 FR BND th_3_47
 LO BND da_3_47 -5e3
 UP BND da_3_47 5e3
 FR BND t_3_47
 FR BND th_3_48
 LO BND da_3_48 -5e3
 UP BND da_3_48 5e3
 FR BND t_3_48
 FR BND th_3_49
 LO BND da_3_49 -5e3
 UP BND da_3_49 5e3
 FR BND t_3_49
 FR BND th_3_50
 LO BND da_3_50 -5e3
 UP BND da_3_50 5e3
 FR BND t_3_50
 FR BND th_3_51
 LO BND da_3_51 -5e3
 UP BND da_3_51 5e3
 FR BND t_3_51
 FR BND th_3_52
 LO BND da_3_52 -5e3
 UP BND da_3_52 5e3
 FR BND t_3_52
 FR BND th_3_53
 LO BND da_3_53 -5e3
 UP BND da_3_53 5e3
 FR BND t_3_53
 FR BND th_3_54
 LO BND da_3_54 -5e3
 UP BND da_3_54 5e3
 FR BND t_3_54
 FR BND th_3_55
 LO BND da_3_55 -5e3
 UP BND da_3_55 5e3
 FR BND t_3_55
 FR BND th_3_56
 LO BND da_3_56 -5e3
 UP BND da_3_56 5e3
 FR BND t_3_56
 FR BND th_3_57
 LO BND da_3_57 -5e3
 UP BND da_3_57 5e3
 FR BND t_3_57
 FR BND th_3_58
 LO BND da_3_58 -5e3
 UP BND da_3_58 5e3
 FR BND t_3_58
 FR BND th_3_59
 LO BND da_3_59 -5e3
 UP BND da_3_59 5e3
 FR BND t_3_59
 FR BND th_3_60
 LO BND da_3_60 -5e3
 UP BND da_3_60 5e3
 FR BND t_3_60
 FR BND th_3_61
 LO BND da_3_61 -5e3
 UP BND da_3_61 5e3
 FR BND t_3_61
 FR BND th_3_62
 LO BND da_3_62 -5e3
 UP BND da_3_62 5e3
 FR BND t_3_62
 FR BND th_3_63
 LO BND da_3_63 -5e3
 UP BND da_3_63 5e3
 FR BND t_3_63
 FR BND th_3_64
 LO BND da_3_64 -5e3
 UP BND da_3_64 5e3
 FR BND t_3_64
 FR BND th_3_65
 LO BND da_3_65 -5e3
 UP BND da_3_65 5e3
 FR BND t_3_65
 FR BND th_3_66
 LO BND da_3_66 -5e3
 UP BND da_3_66 5e3
 FR BND t_3_66
 FR BND th_3_67
 LO BND da_3_67 -5e3
 UP BND da_3_67 5e3
 FR BND t_3_67
 FR BND th_3_68
 LO BND da_3_68 -5e3
 UP BND da_3_68 5e3
 FR BND t_3_68
 FR BND th_3_69
 LO BND da_3_69 -5e3
 UP BND da_3_69 5e3
 FR BND t_3_69
 FR BND th_3_70
 LO BND da_3_70 -5e3
 UP BND da_3_70 5e3
 FR BND t_3_70
 FR BND th_3_71
 LO BND da_3_71 -5e3
 UP BND da_3_71 5e3
 FR BND t_3_71
 FR BND th_3_72
 LO BND da_3_72 -5e3
 UP BND da_3_72 5e3
 FR BND t_3_72
 FR BND th_3_73
 LO BND da_3_73 -5e3
 UP BND da_3_73 5e3
 FR BND t_3_73
 FR BND th_3_74
 LO BND da_3_74 -5e3
 UP BND da_3_74 5e3
 FR BND t_3_74
 FR BND th_3_75
 LO BND da_3_75 -5e3
 UP BND da_3_75 5e3
 FR BND t_3_75
 FR BND th_3_76
 LO BND da_3_76 -5e3
 UP BND da_3_76 5e3
 FR BND t_3_76
 FR BND th_3_77
 LO BND da_3_77 -5e3
 UP BND da_3_77 5e3
 FR BND t_3_77
 FR BND th_3_78
 LO BND da_3_78 -5e3
 UP BND da_3_78 5e3
 FR BND t_3_78
 FR BND th_3_79
 LO BND da_3_79 -5e3
 UP BND da_3_79 5e3
 FR BND t_3_79
 FR BND th_3_80
 LO BND da_3_80 -5e3
 UP BND da_3_80 5e3
 FR BND t_3_80
 FR BND th_3_81
 LO BND da_3_81 -5e3
 UP BND da_3_81 5e3
 FR BND t_3_81
 FR BND th_3_82
 LO BND da_3_82 -5e3
 UP BND da_3_82 5e3
 FR BND t_3_82
 FR BND th_3_83
 LO BND da_3_83 -5e3
 UP BND da_3_83 5e3
 FR BND t_3_83
 FR BND th_3_84
 LO BND da_3_84 -5e3
 UP BND da_3_84 5e3
 FR BND t_3_84
 FR BND th_3_85
 LO BND da_3_85 -5e3
 UP BND da_3_85 5e3
 FR BND t_3_85
 FR BND th_3_86
 LO BND da_3_86 -5e3
 UP BND da_3_86 5e3
 FR BND t_3_86
 FR BND th_3_87
 LO BND da_3_87 -5e3
 UP BND da_3_87 5e3
 FR BND t_3_87
 FR BND th_3_88
 LO BND da_3_88 -5e3
 UP BND da_3_88 5e3
 FR BND t_3_88
 FR BND th_3_89
 LO BND da_3_89 -5e3
 UP BND da_3_89 5e3
 FR BND t_3_89
 FR BND th_3_90
 LO BND da_3_90 -5e3
 UP BND da_3_90 5e3
 FR BND t_3_90
 FR BND th_3_91
 LO BND da_3_91 -5e3
 UP BND da_3_91 5e3
 FR BND t_3_91
 FR BND th_3_92
 LO BND da_3_92 -5e3
 UP BND da_3_92 5e3
 FR BND t_3_92
 FR BND th_3_93
 LO BND da_3_93 -5e3
 UP BND da_3_93 5e3
 FR BND t_3_93
 FR BND th_3_94
 LO BND da_3_94 -5e3
 UP BND da_3_94 5e3
 FR BND t_3_94
 FR BND th_3_95
 LO BND da_3_95 -5e3
 UP BND da_3_95 5e3
 FR BND t_3_95
 FR BND th_3_96
 LO BND da_3_96 -5e3
 UP BND da_3_96 5e3
 FR BND t_3_96
 FR BND th_3_97
 LO BND da_3_97 -5e3
 UP BND da_3_97 5e3
 FR BND t_3_97
 FR BND th_3_98
 LO BND da_3_98 -5e3
 UP BND da_3_98 5e3
 FR BND t_3_98
 FR BND th_3_99
 LO BND da_3_99 -5e3
 UP BND da_3_99 5e3
 FR BND t_3_99
 FR BND th_3_100
 LO BND da_3_100 -5e3
 UP BND da_3_100 5e3
 FR BND t_3_100
 FR BND th_3_101
 LO BND da_3_101 -5e3
 UP BND da_3_101 5e3
 FR BND t_3_101
 FR BND th_3_102
 LO BND da_3_102 -5e3
 UP BND da_3_102 5e3
 FR BND t_3_102
 FR BND th_3_103
 LO BND da_3_103 -5e3
 UP BND da_3_103 5e3
 FR BND t_3_103
 FR BND th_3_104
 LO BND da_3_104 -5e3
 UP BND da_3_104 5e3
 FR BND t_3_104
 FR BND th_3_105
 LO BND da_3_105 -5e3
 UP BND da_3_105 5e3
 FR BND t_3_105
 FR BND th_3_106
 LO BND da_3_106 -5e3
 UP BND da_3_106 5e3
 FR BND t_3_106
 FR BND th_3_107
 LO BND da_3_107 -5e3
 UP BND da_3_107 5e3
 FR BND t_3_107
 FR BND th_3_108
 LO BND da_3_108 -5e3
 UP BND da_3_108 5e3
 FR BND t_3_108
 FR BND th_3_109
 LO BND da_3_109 -5e3
 UP BND da_3_109 5e3
 FR BND t_3_109
 FR BND th_3_110
 LO BND da_3_110 -5e3
 UP BND da_3_110 5e3
 FR BND t_3_110
 FR BND th_3_111
 LO BND da_3_111 -5e3
 UP BND da_3_111 5e3
 FR BND t_3_111
 FR BND th_3_112
 LO BND da_3_112 -5e3
 UP BND da_3_112 5e3
 FR BND t_3_112
 FR BND th_3_113
 LO BND da_3_113 -5e3
 UP BND da_3_113 5e3
 FR BND t_3_113
 FR BND th_3_114
 LO BND da_3_114 -5e3
 UP BND da_3_114 5e3
 FR BND t_3_114
 FR BND th_3_115
 LO BND da_3_115 -5e3
 UP BND da_3_115 5e3
 FR BND t_3_115
 FR BND th_3_116
 LO BND da_3_116 -5e3
 UP BND da_3_116 5e3
 FR BND t_3_116
 FR BND th_3_117
 LO BND da_3_117 -5e3
 UP BND da_3_117 5e3
 FR BND t_3_117
 FR BND th_3_118
 LO BND da_3_118 -5e3
 UP BND da_3_118 5e3
 FR BND t_3_118
 FR BND th_3_119
 LO BND da_3_119 -5e3
 UP BND da_3_119 5e3
 FR BND t_3_119
 FR BND th_3_120
 LO BND da_3_120 -5e3
 UP BND da_3_120 5e3
 FR BND t_3_120
 FR BND th_3_121
 LO BND da_3_121 -5e3
 UP BND da_3_121 5e3
 FR BND t_3_121
 FR BND th_3_122
 LO BND da_3_122 -5e3
 UP BND da_3_122 5e3
 FR BND t_3_122
 FR BND th_3_123
 LO BND da_3_123 -5e3
 UP BND da_3_123 5e3
 FR BND t_3_123
 FR BND th_3_124
 LO BND da_3_124 -5e3
 UP BND da_3_124 5e3
 FR BND t_3_124
 FR BND th_3_125
 LO BND da_3_125 -5e3
 UP BND da_3_125 5e3
 FR BND t_3_125
 FR BND th_3_126
 LO BND da_3_126 -5e3
 UP BND da_3_126 5e3
 FR BND t_3_126
 FR BND th_3_127
 LO BND da_3_127 -5e3
 UP BND da_3_127 5e3
 FR BND t_3_127
 FR BND th_3_128
 LO BND da_3_128 -5e3
 UP BND da_3_128 5e3
 FR BND t_3_128
 FR BND th_3_129
 LO BND da_3_129 -5e3
 UP BND da_3_129 5e3
 FR BND t_3_129
 FR BND th_3_130
 LO BND da_3_130 -5e3
 UP BND da_3_130 5e3
 FR BND t_3_130
 FR BND th_3_131
 LO BND da_3_131 -5e3
 UP BND da_3_131 5e3
 FR BND t_3_131
 FR BND th_3_132
 LO BND da_3_132 -5e3
 UP BND da_3_132 5e3
 FR BND t_3_132
 FR BND th_3_133
 LO BND da_3_133 -5e3
 UP BND da_3_133 5e3
 FR BND t_3_133
 FR BND th_3_134
 LO BND da_3_134 -5e3
 UP BND da_3_134 5e3
 FR BND t_3_134
 FR BND th_3_135
 LO BND da_3_135 -5e3
 UP BND da_3_135 5e3
 FR BND t_3_135
 FR BND th_3_136
 LO BND da_3_136 -5e3
 UP BND da_3_136 5e3
 FR BND t_3_136
 FR BND th_3_137
 LO BND da_3_137 -5e3
 UP BND da_3_137 5e3
 FR BND t_3_137
 FR BND th_3_138
 LO BND da_3_138 -5e3
 UP BND da_3_138 5e3
 FR BND t_3_138
 FR BND th_3_139
 LO BND da_3_139 -5e3
 UP BND da_3_139 5e3
 FR BND t_3_139
 FR BND th_3_140
 LO BND da_3_140 -5e3
 UP BND da_3_140 5e3
 FR BND t_3_140
 FR BND th_3_141
 LO BND da_3_141 -5e3
 UP BND da_3_141 5e3
 FR BND t_3_141
 FR BND th_3_142
 LO BND da_3_142 -5e3
 UP BND da_3_142 5e3
 FR BND t_3_142
 FR BND th_3_143
 LO BND da_3_143 -5e3
 UP BND da_3_143 5e3
 FR BND t_3_143
 FR BND th_3_144
 LO BND da_3_144 -5e3
 UP BND da_3_144 5e3
 FR BND t_3_144
 FR BND th_3_145
 LO BND da_3_145 -5e3
 UP BND da_3_145 5e3
 FR BND t_3_145
 FR BND th_3_146
 LO BND da_3_146 -5e3
 UP BND da_3_146 5e3
 FR BND t_3_146
 FR BND th_3_147
 LO BND da_3_147 -5e3
 UP BND da_3_147 5e3
 FR BND t_3_147
 FR BND th_3_148
 LO BND da_3_148 -5e3
 UP BND da_3_148 5e3
 FR BND t_3_148
 FR BND th_3_149
 LO BND da_3_149 -5e3
 UP BND da_3_149 5e3
 FR BND t_3_149
 FR BND th_3_150
 LO BND da_3_150 -5e3
 UP BND da_3_150 5e3
 FR BND t_3_150
 FR BND th_3_151
 LO BND da_3_151 -5e3
 UP BND da_3_151 5e3
 FR BND t_3_151
 FR BND th_3_152
 LO BND da_3_152 -5e3
 UP BND da_3_152 5e3
 FR BND t_3_152
 FR BND th_3_153
 LO BND da_3_153 -5e3
 UP BND da_3_153 5e3
 FR BND t_3_153
 FR BND th_3_154
 LO BND da_3_154 -5e3
 UP BND da_3_154 5e3
 FR BND t_3_154
 FR BND th_3_155
 LO BND da_3_155 -5e3
 UP BND da_3_155 5e3
 FR BND t_3_155
 FR BND th_3_156
 LO BND da_3_156 -5e3
 UP BND da_3_156 5e3
 FR BND t_3_156
 FR BND th_3_157
 LO BND da_3_157 -5e3
 UP BND da_3_157 5e3
 FR BND t_3_157
 FR BND th_3_158
 LO BND da_3_158 -5e3
 UP BND da_3_158 5e3
 FR BND t_3_158
 FR BND th_3_159
 LO BND da_3_159 -5e3
 UP BND da_3_159 5e3
 FR BND t_3_159
 FR BND th_3_160
 LO BND da_3_160 -5e3
 UP BND da_3_160 5e3
 FR BND t_3_160
 FR BND th_3_161
 LO BND da_3_161 -5e3
 UP BND da_3_161 5e3
 FR BND t_3_161
 FR BND th_3_162
 LO BND da_3_162 -5e3
 UP BND da_3_162 5e3
 FR BND t_3_162
 FR BND th_3_163
 LO BND da_3_163 -5e3
 UP BND da_3_163 5e3
 FR BND t_3_163
 FR BND th_3_164
 LO BND da_3_164 -5e3
 UP BND da_3_164 5e3
 FR BND t_3_164
 FR BND th_3_165
 LO BND da_3_165 -5e3
 UP BND da_3_165 5e3
 FR BND t_3_165
 FR BND th_3_166
 LO BND da_3_166 -5e3
 UP BND da_3_166 5e3
 FR BND t_3_166
 FR BND th_3_167
 LO BND da_3_167 -5e3
 UP BND da_3_167 5e3
 FR BND t_3_167
 FR BND th_3_168
 LO BND da_3_168 -5e3
 UP BND da_3_168 5e3
 FR BND t_3_168
 FR BND th_3_169
 LO BND da_3_169 -5e3
 UP BND da_3_169 5e3
 FR BND t_3_169
 FR BND th_3_170
 LO BND da_3_170 -5e3
 UP BND da_3_170 5e3
 FR BND t_3_170
 FR BND th_3_171
 LO BND da_3_171 -5e3
 UP BND da_3_171 5e3
 FR BND t_3_171
 FR BND th_3_172
 LO BND da_3_172 -5e3
 UP BND da_3_172 5e3
 FR BND t_3_172
 FR BND th_3_173
 LO BND da_3_173 -5e3
 UP BND da_3_173 5e3
 FR BND t_3_173
 FR BND th_3_174
 LO BND da_3_174 -5e3
 UP BND da_3_174 5e3
 FR BND t_3_174
 FR BND th_3_175
 LO BND da_3_175 -5e3
 UP BND da_3_175 5e3
 FR BND t_3_175
 FR BND th_3_176
 LO BND da_3_176 -5e3
 UP BND da_3_176 5e3
 FR BND t_3_176
 FR BND th_3_177
 LO BND da_3_177 -5e3
 UP BND da_3_177 5e3
 FR BND t_3_177
 FR BND th_3_178
 LO BND da_3_178 -5e3
 UP BND da_3_178 5e3
 FR BND t_3_178
 FR BND th_3_179
 LO BND da_3_179 -5e3
 UP BND da_3_179 5e3
 FR BND t_3_179
 FR BND th_3_180
 LO BND da_3_180 -5e3
 UP BND da_3_180 5e3
 FR BND t_3_180
 FR BND th_3_181
 LO BND da_3_181 -5e3
 UP BND da_3_181 5e3
 FR BND t_3_181
 FR BND th_3_182
 LO BND da_3_182 -5e3
 UP BND da_3_182 5e3
 FR BND t_3_182
 FR BND th_3_183
 LO BND da_3_183 -5e3
 UP BND da_3_183 5e3
 FR BND t_3_183
 FR BND th_3_184
 LO BND da_3_184 -5e3
 UP BND da_3_184 5e3
 FR BND t_3_184
 FR BND th_3_185
 LO BND da_3_185 -5e3
 UP BND da_3_185 5e3
 FR BND t_3_185
 FR BND th_3_186
 LO BND da_3_186 -5e3
 UP BND da_3_186 5e3
 FR BND t_3_186
 FR BND th_3_187
 LO BND da_3_187 -5e3
 UP BND da_3_187 5e3
 FR BND t_3_187
 FR BND th_3_188
 LO BND da_3_188 -5e3
 UP BND da_3_188 5e3
 FR BND t_3_188
 FR BND th_3_189
 LO BND da_3_189 -5e3
 UP BND da_3_189 5e3
 FR BND t_3_189
 FR BND th_3_190
 LO BND da_3_190 -5e3
 UP BND da_3_190 5e3
 FR BND t_3_190
 FR BND th_3_191
 LO BND da_3_191 -5e3
 UP BND da_3_191 5e3
 FR BND t_3_191
 FR BND th_3_192
 LO BND da_3_192 -5e3
 UP BND da_3_192 5e3
 FR BND t_3_192
 FR BND th_3_193
 LO BND da_3_193 -5e3
 UP BND da_3_193 5e3
 FR BND t_3_193
 FR BND th_3_194
 LO BND da_3_194 -5e3
 UP BND da_3_194 5e3
 FR BND t_3_194
 FR BND th_3_195
 LO BND da_3_195 -5e3
 UP BND da_3_195 5e3
 FR BND t_3_195
 FR BND th_3_196
 LO BND da_3_196 -5e3
 UP BND da_3_196 5e3
 FR BND t_3_196
 FR BND th_3_197
 LO BND da_3_197 -5e3
 UP BND da_3_197 5e3
 FR BND t_3_197
 FR BND th_3_198
 LO BND da_3_198 -5e3
 UP BND da_3_198 5e3
 FR BND t_3_198
 FR BND th_3_199
 LO BND da_3_199 -5e3
 UP BND da_3_199 5e3
 FR BND t_3_199
 FR BND th_3_200
 LO BND da_3_200 -5e3
 UP BND da_3_200 5e3
 FR BND t_3_200
 FR BND th_3_201
 LO BND da_3_201 -5e3
 UP BND da_3_201 5e3
 FR BND t_3_201
 FR BND th_3_202
 LO BND da_3_202 -5e3
 UP BND da_3_202 5e3
 FR BND t_3_202
 FR BND th_3_203
 LO BND da_3_203 -5e3
 UP BND da_3_203 5e3
 FR BND t_3_203
 FR BND th_3_204
 LO BND da_3_204 -5e3
 UP BND da_3_204 5e3
 FR BND t_3_204
 FR BND th_3_205
 LO BND da_3_205 -5e3
 UP BND da_3_205 5e3
 FR BND t_3_205
 FR BND th_3_206
 LO BND da_3_206 -5e3
 UP BND da_3_206 5e3
 FR BND t_3_206
 FR BND th_3_207
 LO BND da_3_207 -5e3
 UP BND da_3_207 5e3
 FR BND t_3_207
 FR BND th_3_208
 LO BND da_3_208 -5e3
 UP BND da_3_208 5e3
 FR BND t_3_208
 FR BND th_3_209
 LO BND da_3_209 -5e3
 UP BND da_3_209 5e3
 FR BND t_3_209
 FR BND th_3_210
 LO BND da_3_210 -5e3
 UP BND da_3_210 5e3
 FR BND t_3_210
 FR BND th_3_211
 LO BND da_3_211 -5e3
 UP BND da_3_211 5e3
 FR BND t_3_211
 FR BND th_3_212
 LO BND da_3_212 -5e3
 UP BND da_3_212 5e3
 FR BND t_3_212
 FR BND th_3_213
 LO BND da_3_213 -5e3
 UP BND da_3_213 5e3
 FR BND t_3_213
 FR BND th_3_214
 LO BND da_3_214 -5e3
 UP BND da_3_214 5e3
 FR BND t_3_214
 FR BND th_3_215
 LO BND da_3_215 -5e3
 UP BND da_3_215 5e3
 FR BND t_3_215
 FR BND th_3_216
 LO BND da_3_216 -5e3
 UP BND da_3_216 5e3
 FR BND t_3_216
 FR BND th_3_217
 LO BND da_3_217 -5e3
 UP BND da_3_217 5e3
 FR BND t_3_217
 FR BND th_3_218
 LO BND da_3_218 -5e3
 UP BND da_3_218 5e3
 FR BND t_3_218
 FR BND th_3_219
 LO BND da_3_219 -5e3
 UP BND da_3_219 5e3
 FR BND t_3_219
 FR BND th_3_220
 LO BND da_3_220 -5e3
 UP BND da_3_220 5e3
 FR BND t_3_220
 FR BND th_3_221
 LO BND da_3_221 -5e3
 UP BND da_3_221 5e3
 FR BND t_3_221
 FR BND th_3_222
 LO BND da_3_222 -5e3
 UP BND da_3_222 5e3
 FR BND t_3_222
 FR BND th_3_223
 LO BND da_3_223 -5e3
 UP BND da_3_223 5e3
 FR BND t_3_223
 FR BND th_3_224
 LO BND da_3_224 -5e3
 UP BND da_3_224 5e3
 FR BND t_3_224
 FR BND th_3_225
 LO BND da_3_225 -5e3
 UP BND da_3_225 5e3
 FR BND t_3_225
 FR BND th_3_226
 LO BND da_3_226 -5e3
 UP BND da_3_226 5e3
 FR BND t_3_226
 FR BND th_3_227
 LO BND da_3_227 -5e3
 UP BND da_3_227 5e3
 FR BND t_3_227
 FR BND th_3_228
 LO BND da_3_228 -5e3
 UP BND da_3_228 5e3
 FR BND t_3_228
 FR BND th_3_229
 LO BND da_3_229 -5e3
 UP BND da_3_229 5e3
 FR BND t_3_229
 FR BND th_3_230
 LO BND da_3_230 -5e3
 UP BND da_3_230 5e3
 FR BND t_3_230
 FR BND th_3_231
 LO BND da_3_231 -5e3
 UP BND da_3_231 5e3
 FR BND t_3_231
 FR BND th_3_232
 LO BND da_3_232 -5e3
 UP BND da_3_232 5e3
 FR BND t_3_232
 FR BND th_3_233
 LO BND da_3_233 -5e3
 UP BND da_3_233 5e3
 FR BND t_3_233
 FR BND th_3_234
 LO BND da_3_234 -5e3
 UP BND da_3_234 5e3
 FR BND t_3_234
 FR BND th_3_235
 LO BND da_3_235 -5e3
 UP BND da_3_235 5e3
 FR BND t_3_235
 FR BND th_3_236
 LO BND da_3_236 -5e3
 UP BND da_3_236 5e3
 FR BND t_3_236
 FR BND th_3_237
 LO BND da_3_237 -5e3
 UP BND da_3_237 5e3
 FR BND t_3_237
 FR BND th_3_238
 LO BND da_3_238 -5e3
 UP BND da_3_238 5e3
 FR BND t_3_238
 FR BND th_3_239
 LO BND da_3_239 -5e3
 UP BND da_3_239 5e3
 FR BND t_3_239
 FR BND th_3_240
 LO BND da_3_240 -5e3
 UP BND da_3_240 5e3
 FR BND t_3_240
 FR BND th_3_241
 LO BND da_3_241 -5e3
 UP BND da_3_241 5e3
 FR BND t_3_241
 FR BND th_3_242
 LO BND da_3_242 -5e3
 UP BND da_3_242 5e3
 FR BND t_3_242
 FR BND th_3_243
 LO BND da_3_243 -5e3
 UP BND da_3_243 5e3
 FR BND t_3_243
 FR BND th_3_244
 LO BND da_3_244 -5e3
 UP BND da_3_244 5e3
 FR BND t_3_244
 FR BND th_3_245
 LO BND da_3_245 -5e3
 UP BND da_3_245 5e3
 FR BND t_3_245
 FR BND th_3_246
 LO BND da_3_246 -5e3
 UP BND da_3_246 5e3
 FR BND t_3_246
 FR BND th_3_247
 LO BND da_3_247 -5e3
 UP BND da_3_247 5e3
 FR BND t_3_247
 FR BND th_3_248
 LO BND da_3_248 -5e3
 UP BND da_3_248 5e3
 FR BND t_3_248
 FR BND th_3_249
 LO BND da_3_249 -5e3
 UP BND da_3_249 5e3
 FR BND t_3_249
 FR BND th_3_250
 LO BND da_3_250 -5e3
 UP BND da_3_250 5e3
 FR BND t_3_250
 FR BND th_3_251
 LO BND da_3_251 -5e3
 UP BND da_3_251 5e3
 FR BND t_3_251
 FR BND th_3_252
 LO BND da_3_252 -5e3
 UP BND da_3_252 5e3
 FR BND t_3_252
 FR BND th_3_253
 LO BND da_3_253 -5e3
 UP BND da_3_253 5e3
 FR BND t_3_253
 FR BND th_3_254
 LO BND da_3_254 -5e3
 UP BND da_3_254 5e3
 FR BND t_3_254
 FR BND th_3_255
 LO BND da_3_255 -5e3
 UP BND da_3_255 5e3
 FR BND t_3_255
 FR BND th_3_256
 LO BND da_3_256 -5e3
 UP BND da_3_256 5e3
 FR BND t_3_256
 FR BND th_3_257
 LO BND da_3_257 -5e3
 UP BND da_3_257 5e3
 FR BND t_3_257
 FR BND th_3_258
 LO BND da_3_258 -5e3
 UP BND da_3_258 5e3
 FR BND t_3_258
 FR BND th_3_259
 LO BND da_3_259 -5e3
 UP BND da_3_259 5e3
 FR BND t_3_259
 FR BND th_3_260
 LO BND da_3_260 -5e3
 UP BND da_3_260 5e3
 FR BND t_3_260
 FR BND th_3_261
 LO BND da_3_261 -5e3
 UP BND da_3_261 5e3
 FR BND t_3_261
 FR BND th_3_262
 LO BND da_3_262 -5e3
 UP BND da_3_262 5e3
 FR BND t_3_262
 FR BND th_3_263
 LO BND da_3_263 -5e3
 UP BND da_3_263 5e3
 FR BND t_3_263
 FR BND th_3_264
 LO BND da_3_264 -5e3
 UP BND da_3_264 5e3
 FR BND t_3_264
 FR BND th_3_265
 LO BND da_3_265 -5e3
 UP BND da_3_265 5e3
 FR BND t_3_265
 FR BND th_3_266
 LO BND da_3_266 -5e3
 UP BND da_3_266 5e3
 FR BND t_3_266
 FR BND th_3_267
 LO BND da_3_267 -5e3
 UP BND da_3_267 5e3
 FR BND t_3_267
 FR BND th_3_268
 LO BND da_3_268 -5e3
 UP BND da_3_268 5e3
 FR BND t_3_268
 FR BND th_3_269
 LO BND da_3_269 -5e3
 UP BND da_3_269 5e3
 FR BND t_3_269
 FR BND th_3_270
 LO BND da_3_270 -5e3
 UP BND da_3_270 5e3
 FR BND t_3_270
 FR BND th_3_271
 LO BND da_3_271 -5e3
 UP BND da_3_271 5e3
 FR BND t_3_271
 FR BND th_3_272
 LO BND da_3_272 -5e3
 UP BND da_3_272 5e3
 FR BND t_3_272
 FR BND th_3_273
 LO BND da_3_273 -5e3
 UP BND da_3_273 5e3
 FR BND t_3_273
 FR BND th_3_274
 LO BND da_3_274 -5e3
 UP BND da_3_274 5e3
 FR BND t_3_274
 FR BND th_3_275
 LO BND da_3_275 -5e3
 UP BND da_3_275 5e3
 FR BND t_3_275
 FR BND th_3_276
 LO BND da_3_276 -5e3
 UP BND da_3_276 5e3
 FR BND t_3_276
 FR BND th_3_277
 LO BND da_3_277 -5e3
 UP BND da_3_277 5e3
 FR BND t_3_277
 FR BND th_3_278
 LO BND da_3_278 -5e3
 UP BND da_3_278 5e3
 FR BND t_3_278
 FR BND th_3_279
 LO BND da_3_279 -5e3
 UP BND da_3_279 5e3
 FR BND t_3_279
 FR BND th_3_280
 LO BND da_3_280 -5e3
 UP BND da_3_280 5e3
 FR BND t_3_280
 FR BND th_3_281
 LO BND da_3_281 -5e3
 UP BND da_3_281 5e3
 FR BND t_3_281
 FR BND th_3_282
 LO BND da_3_282 -5e3
 UP BND da_3_282 5e3
 FR BND t_3_282
 FR BND th_3_283
 LO BND da_3_283 -5e3
 UP BND da_3_283 5e3
 FR BND t_3_283
 FR BND th_3_284
 LO BND da_3_284 -5e3
 UP BND da_3_284 5e3
 FR BND t_3_284
 FR BND th_3_285
 LO BND da_3_285 -5e3
 UP BND da_3_285 5e3
 FR BND t_3_285
 FR BND th_3_286
 LO BND da_3_286 -5e3
 UP BND da_3_286 5e3
 FR BND t_3_286
 FR BND th_3_287
 LO BND da_3_287 -5e3
 UP BND da_3_287 5e3
 FR BND t_3_287
 FR BND th_3_288
 LO BND da_3_288 -5e3
 UP BND da_3_288 5e3
 FR BND t_3_288
 FR BND th_3_289
 LO BND da_3_289 -5e3
 UP BND da_3_289 5e3
 FR BND t_3_289
 FR BND th_3_290
 LO BND da_3_290 -5e3
 UP BND da_3_290 5e3
 FR BND t_3_290
 FR BND th_3_291
 LO BND da_3_291 -5e3
 UP BND da_3_291 5e3
 FR BND t_3_291
 FR BND th_3_292
 LO BND da_3_292 -5e3
 UP BND da_3_292 5e3
 FR BND t_3_292
 FR BND th_3_293
 LO BND da_3_293 -5e3
 UP BND da_3_293 5e3
 FR BND t_3_293
 FR BND th_3_294
 LO BND da_3_294 -5e3
 UP BND da_3_294 5e3
 FR BND t_3_294
 FR BND th_3_295
 LO BND da_3_295 -5e3
 UP BND da_3_295 5e3
 FR BND t_3_295
 FR BND th_3_296
 LO BND da_3_296 -5e3
 UP BND da_3_296 5e3
 FR BND t_3_296
 FR BND th_3_297
 LO BND da_3_297 -5e3
 UP BND da_3_297 5e3
 FR BND t_3_297
 FR BND th_3_298
 LO BND da_3_298 -5e3
 UP BND da_3_298 5e3
 FR BND t_3_298
 FR BND th_3_299
 LO BND da_3_299 -5e3
 UP BND da_3_299 5e3
 FR BND t_3_299
 FR BND th_3_300
 LO BND da_3_300 -5e3
 UP BND da_3_300 5e3
 FR BND t_3_300
 FR BND th_3_301
 LO BND da_3_301 -5e3
 UP BND da_3_301 5e3
 FR BND t_3_301
 FR BND th_3_302
 LO BND da_3_302 -5e3
 UP BND da_3_302 5e3
 FR BND t_3_302
 FR BND th_3_303
 LO BND da_3_303 -5e3
 UP BND da_3_303 5e3
 FR BND t_3_303
 FR BND th_3_304
 LO BND da_3_304 -5e3
 UP BND da_3_304 5e3
 FR BND t_3_304
 FR BND th_3_305
 LO BND da_3_305 -5e3
 UP BND da_3_305 5e3
 FR BND t_3_305
 FR BND th_3_306
 LO BND da_3_306 -5e3
 UP BND da_3_306 5e3
 FR BND t_3_306
 FR BND th_3_307
 LO BND da_3_307 -5e3
 UP BND da_3_307 5e3
 FR BND t_3_307
 FR BND th_3_308
 LO BND da_3_308 -5e3
 UP BND da_3_308 5e3
 FR BND t_3_308
 FR BND th_3_309
 LO BND da_3_309 -5e3
 UP BND da_3_309 5e3
 FR BND t_3_309
 FR BND th_3_310
 LO BND da_3_310 -5e3
 UP BND da_3_310 5e3
 FR BND t_3_310
 FR BND th_3_311
 LO BND da_3_311 -5e3
 UP BND da_3_311 5e3
 FR BND t_3_311
 FR BND th_3_312
 LO BND da_3_312 -5e3
 UP BND da_3_312 5e3
 FR BND t_3_312
 FR BND th_3_313
 LO BND da_3_313 -5e3
 UP BND da_3_313 5e3
 FR BND t_3_313
 FR BND th_3_314
 LO BND da_3_314 -5e3
 UP BND da_3_314 5e3
 FR BND t_3_314
 FR BND th_3_315
 LO BND da_3_315 -5e3
 UP BND da_3_315 5e3
 FR BND t_3_315
 FR BND th_3_316
 LO BND da_3_316 -5e3
 UP BND da_3_316 5e3
 FR BND t_3_316
 FR BND th_3_317
 LO BND da_3_317 -5e3
 UP BND da_3_317 5e3
 FR BND t_3_317
 FR BND th_3_318
 LO BND da_3_318 -5e3
 UP BND da_3_318 5e3
 FR BND t_3_318
 FR BND th_3_319
 LO BND da_3_319 -5e3
 UP BND da_3_319 5e3
 FR BND t_3_319
 FR BND th_3_320
 LO BND da_3_320 -5e3
 UP BND da_3_320 5e3
 FR BND t_3_320
 FR BND th_3_321
 LO BND da_3_321 -5e3
 UP BND da_3_321 5e3
 FR BND t_3_321
 FR BND th_3_322
 LO BND da_3_322 -5e3
 UP BND da_3_322 5e3
 FR BND t_3_322
 FR BND th_3_323
 LO BND da_3_323 -5e3
 UP BND da_3_323 5e3
 FR BND t_3_323
 FR BND th_3_324
 LO BND da_3_324 -5e3
 UP BND da_3_324 5e3
 FR BND t_3_324
 FR BND th_3_325
 LO BND da_3_325 -5e3
 UP BND da_3_325 5e3
 FR BND t_3_325
 FR BND th_3_326
 LO BND da_3_326 -5e3
 UP BND da_3_326 5e3
 FR BND t_3_326
 FR BND th_3_327
 LO BND da_3_327 -5e3
 UP BND da_3_327 5e3
 FR BND t_3_327
 FR BND th_3_328
 LO BND da_3_328 -5e3
 UP BND da_3_328 5e3
 FR BND t_3_328
 FR BND th_3_329
 LO BND da_3_329 -5e3
 UP BND da_3_329 5e3
 FR BND t_3_329
 FR BND th_3_330
 LO BND da_3_330 -5e3
 UP BND da_3_330 5e3
 FR BND t_3_330
 FR BND th_3_331
 LO BND da_3_331 -5e3
 UP BND da_3_331 5e3
 FR BND t_3_331
 FR BND th_3_332
 LO BND da_3_332 -5e3
 UP BND da_3_332 5e3
 FR BND t_3_332
 FR BND th_3_333
 LO BND da_3_333 -5e3
 UP BND da_3_333 5e3
 FR BND t_3_333
 FR BND th_3_334
 LO BND da_3_334 -5e3
 UP BND da_3_334 5e3
 FR BND t_3_334
 FR BND th_3_335
 LO BND da_3_335 -5e3
 UP BND da_3_335 5e3
 FR BND t_3_335
 FR BND th_3_336
 LO BND da_3_336 -5e3
 UP BND da_3_336 5e3
 FR BND t_3_336
 FR BND th_3_337
 LO BND da_3_337 -5e3
 UP BND da_3_337 5e3
 FR BND t_3_337
 FR BND th_3_338
 LO BND da_3_338 -5e3
 UP BND da_3_338 5e3
 FR BND t_3_338
 FR BND th_3_339
 LO BND da_3_339 -5e3
 UP BND da_3_339 5e3
 FR BND t_3_339
 FR BND th_3_340
 LO BND da_3_340 -5e3
 UP BND da_3_340 5e3
 FR BND t_3_340
 FR BND th_3_341
 LO BND da_3_341 -5e3
 UP BND da_3_341 5e3
 FR BND t_3_341
 FR BND th_3_342
 LO BND da_3_342 -5e3
 UP BND da_3_342 5e3
 FR BND t_3_342
 FR BND th_3_343
 LO BND da_3_343 -5e3
 UP BND da_3_343 5e3
 FR BND t_3_343
 FR BND th_3_344
 LO BND da_3_344 -5e3
 UP BND da_3_344 5e3
 FR BND t_3_344
 FR BND th_3_345
 LO BND da_3_345 -5e3
 UP BND da_3_345 5e3
 FR BND t_3_345
 FR BND th_3_346
 LO BND da_3_346 -5e3
 UP BND da_3_346 5e3
 FR BND t_3_346
 FR BND th_3_347
 LO BND da_3_347 -5e3
 UP BND da_3_347 5e3
 FR BND t_3_347
 FR BND th_3_348
 LO BND da_3_348 -5e3
 UP BND da_3_348 5e3
 FR BND t_3_348
 FR BND th_3_349
 LO BND da_3_349 -5e3
 UP BND da_3_349 5e3
 FR BND t_3_349
 FR BND th_3_350
 LO BND da_3_350 -5e3
 UP BND da_3_350 5e3
 FR BND t_3_350
 FR BND th_3_351
 LO BND da_3_351 -5e3
 UP BND da_3_351 5e3
 FR BND t_3_351
 FR BND th_3_352
 LO BND da_3_352 -5e3
 UP BND da_3_352 5e3
 FR BND t_3_352
 FR BND th_3_353
 LO BND da_3_353 -5e3
 UP BND da_3_353 5e3
 FR BND t_3_353
 FR BND th_3_354
 LO BND da_3_354 -5e3
 UP BND da_3_354 5e3
 FR BND t_3_354
 FR BND th_3_355
 LO BND da_3_355 -5e3
 UP BND da_3_355 5e3
 FR BND t_3_355
 FR BND th_3_356
 LO BND da_3_356 -5e3
 UP BND da_3_356 5e3
 FR BND t_3_356
 FR BND th_3_357
 LO BND da_3_357 -5e3
 UP BND da_3_357 5e3
 FR BND t_3_357
 FR BND th_3_358
 LO BND da_3_358 -5e3
 UP BND da_3_358 5e3
 FR BND t_3_358
 FR BND th_3_359
 LO BND da_3_359 -5e3
 UP BND da_3_359 5e3
 FR BND t_3_359
 FR BND th_3_360
 LO BND da_3_360 -5e3
 UP BND da_3_360 5e3
 FR BND t_3_360
 FR BND th_3_361
 LO BND da_3_361 -5e3
 UP BND da_3_361 5e3
 FR BND t_3_361
 FR BND th_3_362
 LO BND da_3_362 -5e3
 UP BND da_3_362 5e3
 FR BND t_3_362
 FR BND th_3_363
 LO BND da_3_363 -5e3
 UP BND da_3_363 5e3
 FR BND t_3_363
 FR BND th_3_364
 LO BND da_3_364 -5e3
 UP BND da_3_364 5e3
 FR BND t_3_364
 FR BND th_3_365
 LO BND da_3_365 -5e3
 UP BND da_3_365 5e3
 FR BND t_3_365
 FR BND th_3_366
 LO BND da_3_366 -5e3
 UP BND da_3_366 5e3
 FR BND t_3_366
 FR BND th_3_367
 LO BND da_3_367 -5e3
 UP BND da_3_367 5e3
 FR BND t_3_367
 FR BND th_3_368
 LO BND da_3_368 -5e3
 UP BND da_3_368 5e3
 FR BND t_3_368
 FR BND th_3_369
 LO BND da_3_369 -5e3
 UP BND da_3_369 5e3
 FR BND t_3_369
 FR BND th_3_370
 LO BND da_3_370 -5e3
 UP BND da_3_370 5e3
 FR BND t_3_370
 FR BND th_3_371
 LO BND da_3_371 -5e3
 UP BND da_3_371 5e3
 FR BND t_3_371
 FR BND th_3_372
 LO BND da_3_372 -5e3
 UP BND da_3_372 5e3
 FR BND t_3_372
 FR BND th_3_373
 LO BND da_3_373 -5e3
 UP BND da_3_373 5e3
 FR BND t_3_373
 FR BND th_3_374
 LO BND da_3_374 -5e3
 UP BND da_3_374 5e3
 FR BND t_3_374
 FR BND th_3_375
 LO BND da_3_375 -5e3
 UP BND da_3_375 5e3
 FR BND t_3_375
 FR BND th_3_376
 LO BND da_3_376 -5e3
 UP BND da_3_376 5e3
 FR BND t_3_376
 FR BND th_3_377
 LO BND da_3_377 -5e3
 UP BND da_3_377 5e3
 FR BND t_3_377
 FR BND th_3_378
 LO BND da_3_378 -5e3
 UP BND da_3_378 5e3
 FR BND t_3_378
 FR BND th_3_379
 LO BND da_3_379 -5e3
 UP BND da_3_379 5e3
 FR BND t_3_379
 FR BND th_3_380
 LO BND da_3_380 -5e3
 UP BND da_3_380 5e3
 FR BND t_3_380
 FR BND th_3_381
 LO BND da_3_381 -5e3
 UP BND da_3_381 5e3
 FR BND t_3_381
 FR BND th_3_382
 LO BND da_3_382 -5e3
 UP BND da_3_382 5e3
 FR BND t_3_382
 FR BND th_3_383
 LO BND da_3_383 -5e3
 UP BND da_3_383 5e3
 FR BND t_3_383
 FR BND th_3_384
 LO BND da_3_384 -5e3
 UP BND da_3_384 5e3
 FR BND t_3_384
 FR BND th_3_385
 LO BND da_3_385 -5e3
 UP BND da_3_385 5e3
 FR BND t_3_385
 FR BND th_3_386
 LO BND da_3_386 -5e3
 UP BND da_3_386 5e3
 FR BND t_3_386
 FR BND th_3_387
 LO BND da_3_387 -5e3
 UP BND da_3_387 5e3
 FR BND t_3_387
 FR BND th_3_388
 LO BND da_3_388 -5e3
 UP BND da_3_388 5e3
 FR BND t_3_388
 FR BND th_3_389
 LO BND da_3_389 -5e3
 UP BND da_3_389 5e3
 FR BND t_3_389
 FR BND th_3_390
 LO BND da_3_390 -5e3
 UP BND da_3_390 5e3
 FR BND t_3_390
 FR BND th_3_391
 LO BND da_3_391 -5e3
 UP BND da_3_391 5e3
 FR BND t_3_391
 FR BND th_3_392
 LO BND da_3_392 -5e3
 UP BND da_3_392 5e3
 FR BND t_3_392
 FR BND th_3_393
 LO BND da_3_393 -5e3
 UP BND da_3_393 5e3
 FR BND t_3_393
 FR BND th_3_394
 LO BND da_3_394 -5e3
 UP BND da_3_394 5e3
 FR BND t_3_394
 FR BND th_3_395
 LO BND da_3_395 -5e3
 UP BND da_3_395 5e3
 FR BND t_3_395
 FR BND th_3_396
 LO BND da_3_396 -5e3
 UP BND da_3_396 5e3
 FR BND t_3_396
 FR BND th_3_397
 LO BND da_3_397 -5e3
 UP BND da_3_397 5e3
 FR BND t_3_397
 FR BND th_3_398
 LO BND da_3_398 -5e3
 UP BND da_3_398 5e3
 FR BND t_3_398
 FR BND th_3_399
 LO BND da_3_399 -5e3
 UP BND da_3_399 5e3
 FR BND t_3_399
 FR BND th_3_400
 LO BND da_3_400 -5e3
 UP BND da_3_400 5e3
 FR BND t_3_400
 FR BND th_3_401
 LO BND da_3_401 -5e3
 UP BND da_3_401 5e3
 FR BND t_3_401
 FR BND th_3_402
 LO BND da_3_402 -5e3
 UP BND da_3_402 5e3
 FR BND t_3_402
 FR BND th_3_403
 LO BND da_3_403 -5e3
 UP BND da_3_403 5e3
 FR BND t_3_403
 FR BND th_3_404
 LO BND da_3_404 -5e3
 UP BND da_3_404 5e3
 FR BND t_3_404
 FR BND th_3_405
 LO BND da_3_405 -5e3
 UP BND da_3_405 5e3
 FR BND t_3_405
 FR BND th_3_406
 LO BND da_3_406 -5e3
 UP BND da_3_406 5e3
 FR BND t_3_406
 FR BND th_3_407
 LO BND da_3_407 -5e3
 UP BND da_3_407 5e3
 FR BND t_3_407
 FR BND th_3_408
 LO BND da_3_408 -5e3
 UP BND da_3_408 5e3
 FR BND t_3_408
 FR BND th_3_409
 LO BND da_3_409 -5e3
 UP BND da_3_409 5e3
 FR BND t_3_409
 FR BND th_3_410
 LO BND da_3_410 -5e3
 UP BND da_3_410 5e3
 FR BND t_3_410
 FR BND th_3_411
 LO BND da_3_411 -5e3
 UP BND da_3_411 5e3
 FR BND t_3_411
 FR BND th_3_412
 LO BND da_3_412 -5e3
 UP BND da_3_412 5e3
 FR BND t_3_412
 FR BND th_3_413
 LO BND da_3_413 -5e3
 UP BND da_3_413 5e3
 FR BND t_3_413
 FR BND th_3_414
 LO BND da_3_414 -5e3
 UP BND da_3_414 5e3
 FR BND t_3_414
 FR BND th_3_415
 LO BND da_3_415 -5e3
 UP BND da_3_415 5e3
 FR BND t_3_415
 FR BND th_3_416
 LO BND da_3_416 -5e3
 UP BND da_3_416 5e3
 FR BND t_3_416
 FR BND th_3_417
 LO BND da_3_417 -5e3
 UP BND da_3_417 5e3
 FR BND t_3_417
 FR BND th_3_418
 LO BND da_3_418 -5e3
 UP BND da_3_418 5e3
 FR BND t_3_418
 FR BND th_3_419
 LO BND da_3_419 -5e3
 UP BND da_3_419 5e3
 FR BND t_3_419
 FR BND th_3_420
 LO BND da_3_420 -5e3
 UP BND da_3_420 5e3
 FR BND t_3_420
 FR BND th_3_421
 LO BND da_3_421 -5e3
 UP BND da_3_421 5e3
 FR BND t_3_421
 FR BND th_3_422
 LO BND da_3_422 -5e3
 UP BND da_3_422 5e3
 FR BND t_3_422
 FR BND th_3_423
 LO BND da_3_423 -5e3
 UP BND da_3_423 5e3
 FR BND t_3_423
 FR BND th_3_424
 LO BND da_3_424 -5e3
 UP BND da_3_424 5e3
 FR BND t_3_424
 FR BND th_3_425
 LO BND da_3_425 -5e3
 UP BND da_3_425 5e3
 FR BND t_3_425
 FR BND th_3_426
 LO BND da_3_426 -5e3
 UP BND da_3_426 5e3
 FR BND t_3_426
 FR BND th_3_427
 LO BND da_3_427 -5e3
 UP BND da_3_427 5e3
 FR BND t_3_427
 FR BND th_3_428
 LO BND da_3_428 -5e3
 UP BND da_3_428 5e3
 FR BND t_3_428
 FR BND th_3_429
 LO BND da_3_429 -5e3
 UP BND da_3_429 5e3
 FR BND t_3_429
 FR BND th_3_430
 LO BND da_3_430 -5e3
 UP BND da_3_430 5e3
 FR BND t_3_430
 FR BND th_3_431
 LO BND da_3_431 -5e3
 UP BND da_3_431 5e3
 FR BND t_3_431
 FR BND th_3_432
 LO BND da_3_432 -5e3
 UP BND da_3_432 5e3
 FR BND t_3_432
 FR BND th_3_433
 LO BND da_3_433 -5e3
 UP BND da_3_433 5e3
 FR BND t_3_433
 FR BND th_3_434
 LO BND da_3_434 -5e3
 UP BND da_3_434 5e3
 FR BND t_3_434
 FR BND th_3_435
 LO BND da_3_435 -5e3
 UP BND da_3_435 5e3
 FR BND t_3_435
 FR BND th_3_436
 LO BND da_3_436 -5e3
 UP BND da_3_436 5e3
 FR BND t_3_436
 FR BND th_3_437
 LO BND da_3_437 -5e3
 UP BND da_3_437 5e3
 FR BND t_3_437
 FR BND th_3_438
 LO BND da_3_438 -5e3
 UP BND da_3_438 5e3
 FR BND t_3_438
 FR BND th_3_439
 LO BND da_3_439 -5e3
 UP BND da_3_439 5e3
 FR BND t_3_439
 FR BND th_3_440
 LO BND da_3_440 -5e3
 UP BND da_3_440 5e3
 FR BND t_3_440
 FR BND th_3_441
 LO BND da_3_441 -5e3
 UP BND da_3_441 5e3
 FR BND t_3_441
 FR BND th_3_442
 LO BND da_3_442 -5e3
 UP BND da_3_442 5e3
 FR BND t_3_442
 FR BND th_3_443
 LO BND da_3_443 -5e3
 UP BND da_3_443 5e3
 FR BND t_3_443
 FR BND th_3_444
 LO BND da_3_444 -5e3
 UP BND da_3_444 5e3
 FR BND t_3_444
 FR BND th_3_445
 LO BND da_3_445 -5e3
 UP BND da_3_445 5e3
 FR BND t_3_445
 FR BND th_3_446
 LO BND da_3_446 -5e3
 UP BND da_3_446 5e3
 FR BND t_3_446
 FR BND th_3_447
 LO BND da_3_447 -5e3
 UP BND da_3_447 5e3
 FR BND t_3_447
 FR BND th_3_448
 LO BND da_3_448 -5e3
 UP BND da_3_448 5e3
 FR BND t_3_448
 FR BND th_3_449
 LO BND da_3_449 -5e3
 UP BND da_3_449 5e3
 FR BND t_3_449
 FR BND th_3_450
 LO BND da_3_450 -5e3
 UP BND da_3_450 5e3
 FR BND t_3_450
 FR BND th_3_451
 LO BND da_3_451 -5e3
 UP BND da_3_451 5e3
 FR BND t_3_451
 FR BND th_3_452
 LO BND da_3_452 -5e3
 UP BND da_3_452 5e3
 FR BND t_3_452
 FR BND th_3_453
 LO BND da_3_453 -5e3
 UP BND da_3_453 5e3
 FR BND t_3_453
 FR BND th_3_454
 LO BND da_3_454 -5e3
 UP BND da_3_454 5e3
 FR BND t_3_454
 FR BND th_3_455
 LO BND da_3_455 -5e3
 UP BND da_3_455 5e3
 FR BND t_3_455
 FR BND th_3_456
 LO BND da_3_456 -5e3
 UP BND da_3_456 5e3
 FR BND t_3_456
 FR BND th_3_457
 LO BND da_3_457 -5e3
 UP BND da_3_457 5e3
 FR BND t_3_457
 FR BND th_3_458
 LO BND da_3_458 -5e3
 UP BND da_3_458 5e3
 FR BND t_3_458
 FR BND th_3_459
 LO BND da_3_459 -5e3
 UP BND da_3_459 5e3
 FR BND t_3_459
 FR BND th_3_460
 LO BND da_3_460 -5e3
 UP BND da_3_460 5e3
 FR BND t_3_460
 FR BND th_3_461
 LO BND da_3_461 -5e3
 UP BND da_3_461 5e3
 FR BND t_3_461
 FR BND th_3_462
 LO BND da_3_462 -5e3
 UP BND da_3_462 5e3
 FR BND t_3_462
 FR BND th_3_463
 LO BND da_3_463 -5e3
 UP BND da_3_463 5e3
 FR BND t_3_463
 FR BND th_3_464
 LO BND da_3_464 -5e3
 UP BND da_3_464 5e3
 FR BND t_3_464
 FR BND th_3_465
 LO BND da_3_465 -5e3
 UP BND da_3_465 5e3
 FR BND t_3_465
 FR BND th_3_466
 LO BND da_3_466 -5e3
 UP BND da_3_466 5e3
 FR BND t_3_466
 FR BND th_3_467
 LO BND da_3_467 -5e3
 UP BND da_3_467 5e3
 FR BND t_3_467
 FR BND th_3_468
 LO BND da_3_468 -5e3
 UP BND da_3_468 5e3
 FR BND t_3_468
 FR BND th_3_469
 LO BND da_3_469 -5e3
 UP BND da_3_469 5e3
 FR BND t_3_469
 FR BND th_3_470
 LO BND da_3_470 -5e3
 UP BND da_3_470 5e3
 FR BND t_3_470
 FR BND th_3_471
 LO BND da_3_471 -5e3
 UP BND da_3_471 5e3
 FR BND t_3_471
 FR BND th_3_472
 LO BND da_3_472 -5e3
 UP BND da_3_472 5e3
 FR BND t_3_472
 FR BND th_3_473
 LO BND da_3_473 -5e3
 UP BND da_3_473 5e3
 FR BND t_3_473
 FR BND th_3_474
 LO BND da_3_474 -5e3
 UP BND da_3_474 5e3
 FR BND t_3_474
 FR BND th_3_475
 LO BND da_3_475 -5e3
 UP BND da_3_475 5e3
 FR BND t_3_475
 FR BND th_3_476
 LO BND da_3_476 -5e3
 UP BND da_3_476 5e3
 FR BND t_3_476
 FR BND th_3_477
 LO BND da_3_477 -5e3
 UP BND da_3_477 5e3
 FR BND t_3_477
 FR BND th_3_478
 LO BND da_3_478 -5e3
 UP BND da_3_478 5e3
 FR BND t_3_478
 FR BND th_3_479
 LO BND da_3_479 -5e3
 UP BND da_3_479 5e3
 FR BND t_3_479
 FR BND th_3_480
 LO BND da_3_480 -5e3
 UP BND da_3_480 5e3
 FR BND t_3_480
 FR BND th_3_481
 LO BND da_3_481 -5e3
 UP BND da_3_481 5e3
 FR BND t_3_481
 FR BND th_3_482
 LO BND da_3_482 -5e3
 UP BND da_3_482 5e3
 FR BND t_3_482
 FR BND th_3_483
 LO BND da_3_483 -5e3
 UP BND da_3_483 5e3
 FR BND t_3_483
 FR BND th_3_484
 LO BND da_3_484 -5e3
 UP BND da_3_484 5e3
 FR BND t_3_484
 FR BND th_3_485
 LO BND da_3_485 -5e3
 UP BND da_3_485 5e3
 FR BND t_3_485
 FR BND th_3_486
 LO BND da_3_486 -5e3
 UP BND da_3_486 5e3
 FR BND t_3_486
 FR BND th_3_487
 LO BND da_3_487 -5e3
 UP BND da_3_487 5e3
 FR BND t_3_487
 FR BND th_3_488
 LO BND da_3_488 -5e3
 UP BND da_3_488 5e3
 FR BND t_3_488
 FR BND th_3_489
 LO BND da_3_489 -5e3
 UP BND da_3_489 5e3
 FR BND t_3_489
 FR BND th_3_490
 LO BND da_3_490 -5e3
 UP BND da_3_490 5e3
 FR BND t_3_490
 FR BND th_3_491
 LO BND da_3_491 -5e3
 UP BND da_3_491 5e3
 FR BND t_3_491
 FR BND th_3_492
 LO BND da_3_492 -5e3
 UP BND da_3_492 5e3
 FR BND t_3_492
 FR BND th_3_493
 LO BND da_3_493 -5e3
 UP BND da_3_493 5e3
 FR BND t_3_493
 FR BND th_3_494
 LO BND da_3_494 -5e3
 UP BND da_3_494 5e3
 FR BND t_3_494
 FR BND th_3_495
 LO BND da_3_495 -5e3
 UP BND da_3_495 5e3
 FR BND t_3_495
 FR BND th_3_496
 LO BND da_3_496 -5e3
 UP BND da_3_496 5e3
 FR BND t_3_496
 FR BND th_3_497
 LO BND da_3_497 -5e3
 UP BND da_3_497 5e3
 FR BND t_3_497
 FR BND th_3_498
 LO BND da_3_498 -5e3
 UP BND da_3_498 5e3
 FR BND t_3_498
 FR BND th_3_499
 LO BND da_3_499 -5e3
 UP BND da_3_499 5e3
 FR BND t_3_499
 FR BND th_3_500
 LO BND da_3_500 -5e3
 UP BND da_3_500 5e3
 FR BND t_3_500
 FR BND th_3_501
 LO BND da_3_501 -5e3
 UP BND da_3_501 5e3
 FR BND t_3_501
 FR BND th_3_502
 LO BND da_3_502 -5e3
 UP BND da_3_502 5e3
 FR BND t_3_502
 FR BND th_3_503
 LO BND da_3_503 -5e3
 UP BND da_3_503 5e3
 FR BND t_3_503
 FR BND th_3_504
 LO BND da_3_504 -5e3
 UP BND da_3_504 5e3
 FR BND t_3_504
 FR BND th_3_505
 LO BND da_3_505 -5e3
 UP BND da_3_505 5e3
 FR BND t_3_505
 FR BND th_3_506
 LO BND da_3_506 -5e3
 UP BND da_3_506 5e3
 FR BND t_3_506
 FR BND th_3_507
 LO BND da_3_507 -5e3
 UP BND da_3_507 5e3
 FR BND t_3_507
 FR BND th_3_508
 LO BND da_3_508 -5e3
 UP BND da_3_508 5e3
 FR BND t_3_508
 FR BND th_3_509
 LO BND da_3_509 -5e3
 UP BND da_3_509 5e3
 FR BND t_3_509
 FR BND th_3_510
 LO BND da_3_510 -5e3
 UP BND da_3_510 5e3
 FR BND t_3_510
 FR BND th_3_511
 LO BND da_3_511 -5e3
 UP BND da_3_511 5e3
 FR BND t_3_511
 FR BND th_3_512
 LO BND da_3_512 -5e3
 UP BND da_3_512 5e3
 FR BND t_3_512
 FR BND th_3_513
 LO BND da_3_513 -5e3
 UP BND da_3_513 5e3
 FR BND t_3_513
 FR BND th_3_514
 LO BND da_3_514 -5e3
 UP BND da_3_514 5e3
 FR BND t_3_514
 FR BND th_3_515
 LO BND da_3_515 -5e3
 UP BND da_3_515 5e3
 FR BND t_3_515
 FR BND th_3_516
 LO BND da_3_516 -5e3
 UP BND da_3_516 5e3
 FR BND t_3_516
 FR BND th_3_517
 LO BND da_3_517 -5e3
 UP BND da_3_517 5e3
 FR BND t_3_517
 FR BND th_3_518
 LO BND da_3_518 -5e3
 UP BND da_3_518 5e3
 FR BND t_3_518
 FR BND th_3_519
 LO BND da_3_519 -5e3
 UP BND da_3_519 5e3
 FR BND t_3_519
 FR BND th_3_520
 LO BND da_3_520 -5e3
 UP BND da_3_520 5e3
 FR BND t_3_520
 FR BND th_3_521
 LO BND da_3_521 -5e3
 UP BND da_3_521 5e3
 FR BND t_3_521
 FR BND th_3_522
 LO BND da_3_522 -5e3
 UP BND da_3_522 5e3
 FR BND t_3_522
 FR BND th_3_523
 LO BND da_3_523 -5e3
 UP BND da_3_523 5e3
 FR BND t_3_523
 FR BND th_3_524
 LO BND da_3_524 -5e3
 UP BND da_3_524 5e3
 FR BND t_3_524
 FR BND th_3_525
 LO BND da_3_525 -5e3
 UP BND da_3_525 5e3
 FR BND t_3_525
 FR BND th_3_526
 LO BND da_3_526 -5e3
 UP BND da_3_526 5e3
 FR BND t_3_526
 FR BND th_3_527
 LO BND da_3_527 -5e3
 UP BND da_3_527 5e3
 FR BND t_3_527
 FR BND th_3_528
 LO BND da_3_528 -5e3
 UP BND da_3_528 5e3
 FR BND t_3_528
 FR BND th_3_529
 LO BND da_3_529 -5e3
 UP BND da_3_529 5e3
 FR BND t_3_529
 FR BND th_3_530
 LO BND da_3_530 -5e3
 UP BND da_3_530 5e3
 FR BND t_3_530
 FR BND th_3_531
 LO BND da_3_531 -5e3
 UP BND da_3_531 5e3
 FR BND t_3_531
 FR BND th_3_532
 LO BND da_3_532 -5e3
 UP BND da_3_532 5e3
 FR BND t_3_532
 FR BND th_3_533
 LO BND da_3_533 -5e3
 UP BND da_3_533 5e3
 FR BND t_3_533
 FR BND th_3_534
 LO BND da_3_534 -5e3
 UP BND da_3_534 5e3
 FR BND t_3_534
 FR BND th_3_535
 LO BND da_3_535 -5e3
 UP BND da_3_535 5e3
 FR BND t_3_535
 FR BND th_3_536
 LO BND da_3_536 -5e3
 UP BND da_3_536 5e3
 FR BND t_3_536
 FR BND th_3_537
 LO BND da_3_537 -5e3
 UP BND da_3_537 5e3
 FR BND t_3_537
 FR BND th_3_538
 LO BND da_3_538 -5e3
 UP BND da_3_538 5e3
 FR BND t_3_538
 FR BND th_3_539
 LO BND da_3_539 -5e3
 UP BND da_3_539 5e3
 FR BND t_3_539
 FR BND th_3_540
 LO BND da_3_540 -5e3
 UP BND da_3_540 5e3
 FR BND t_3_540
 FR BND th_3_541
 LO BND da_3_541 -5e3
 UP BND da_3_541 5e3
 FR BND t_3_541
 FR BND th_3_542
 LO BND da_3_542 -5e3
 UP BND da_3_542 5e3
 FR BND t_3_542
 FR BND th_3_543
 LO BND da_3_543 -5e3
 UP BND da_3_543 5e3
 FR BND t_3_543
 FR BND th_3_544
 LO BND da_3_544 -5e3
 UP BND da_3_544 5e3
 FR BND t_3_544
 FR BND th_3_545
 LO BND da_3_545 -5e3
 UP BND da_3_545 5e3
 FR BND t_3_545
 FR BND th_3_546
 LO BND da_3_546 -5e3
 UP BND da_3_546 5e3
 FR BND t_3_546
 FR BND th_3_547
 LO BND da_3_547 -5e3
 UP BND da_3_547 5e3
 FR BND t_3_547
 FR BND th_3_548
 LO BND da_3_548 -5e3
 UP BND da_3_548 5e3
 FR BND t_3_548
 FR BND th_3_549
 LO BND da_3_549 -5e3
 UP BND da_3_549 5e3
 FR BND t_3_549
 FR BND th_3_550
 LO BND da_3_550 -5e3
 UP BND da_3_550 5e3
 FR BND t_3_550
 FR BND th_3_551
 LO BND da_3_551 -5e3
 UP BND da_3_551 5e3
 FR BND t_3_551
 FR BND th_3_552
 LO BND da_3_552 -5e3
 UP BND da_3_552 5e3
 FR BND t_3_552
 FR BND th_3_553
 LO BND da_3_553 -5e3
 UP BND da_3_553 5e3
 FR BND t_3_553
 FR BND th_3_554
 LO BND da_3_554 -5e3
 UP BND da_3_554 5e3
 FR BND t_3_554
 FR BND th_3_555
 LO BND da_3_555 -5e3
 UP BND da_3_555 5e3
 FR BND t_3_555
 FR BND th_3_556
 LO BND da_3_556 -5e3
 UP BND da_3_556 5e3
 FR BND t_3_556
 FR BND th_3_557
 LO BND da_3_557 -5e3
 UP BND da_3_557 5e3
 FR BND t_3_557
 FR BND th_3_558
 LO BND da_3_558 -5e3
 UP BND da_3_558 5e3
 FR BND t_3_558
 FR BND th_3_559
 LO BND da_3_559 -5e3
 UP BND da_3_559 5e3
 FR BND t_3_559
 FR BND th_3_560
 LO BND da_3_560 -5e3
 UP BND da_3_560 5e3
 FR BND t_3_560
 FR BND th_3_561
 LO BND da_3_561 -5e3
 UP BND da_3_561 5e3
 FR BND t_3_561
 FR BND th_3_562
 LO BND da_3_562 -5e3
 UP BND da_3_562 5e3
 FR BND t_3_562
 FR BND th_3_563
 LO BND da_3_563 -5e3
 UP BND da_3_563 5e3
 FR BND t_3_563
 FR BND th_3_564
 LO BND da_3_564 -5e3
 UP BND da_3_564 5e3
 FR BND t_3_564
 FR BND th_3_565
 LO BND da_3_565 -5e3
 UP BND da_3_565 5e3
 FR BND t_3_565
 FR BND th_3_566
 LO BND da_3_566 -5e3
 UP BND da_3_566 5e3
 FR BND t_3_566
 FR BND th_3_567
 LO BND da_3_567 -5e3
 UP BND da_3_567 5e3
 FR BND t_3_567
 FR BND th_3_568
 LO BND da_3_568 -5e3
 UP BND da_3_568 5e3
 FR BND t_3_568
 FR BND th_3_569
 LO BND da_3_569 -5e3
 UP BND da_3_569 5e3
 FR BND t_3_569
 FR BND th_3_570
 LO BND da_3_570 -5e3
 UP BND da_3_570 5e3
 FR BND t_3_570
 FR BND th_3_571
 LO BND da_3_571 -5e3
 UP BND da_3_571 5e3
 FR BND t_3_571
 FR BND th_3_572
 LO BND da_3_572 -5e3
 UP BND da_3_572 5e3
 FR BND t_3_572
 FR BND th_3_573
 LO BND da_3_573 -5e3
 UP BND da_3_573 5e3
 FR BND t_3_573
 FR BND th_3_574
 LO BND da_3_574 -5e3
 UP BND da_3_574 5e3
 FR BND t_3_574
 FR BND th_3_575
 LO BND da_3_575 -5e3
 UP BND da_3_575 5e3
 FR BND t_3_575
 FR BND th_3_576
 LO BND da_3_576 -5e3
 UP BND da_3_576 5e3
 FR BND t_3_576
 FR BND th_3_577
 LO BND da_3_577 -5e3
 UP BND da_3_577 5e3
 FR BND t_3_577
 FR BND th_3_578
 LO BND da_3_578 -5e3
 UP BND da_3_578 5e3
 FR BND t_3_578
 FR BND th_3_579
 LO BND da_3_579 -5e3
 UP BND da_3_579 5e3
 FR BND t_3_579
 FR BND th_3_580
 LO BND da_3_580 -5e3
 UP BND da_3_580 5e3
 FR BND t_3_580
 FR BND th_3_581
 LO BND da_3_581 -5e3
 UP BND da_3_581 5e3
 FR BND t_3_581
 FR BND th_3_582
 LO BND da_3_582 -5e3
 UP BND da_3_582 5e3
 FR BND t_3_582
 FR BND th_3_583
 LO BND da_3_583 -5e3
 UP BND da_3_583 5e3
 FR BND t_3_583
 FR BND th_3_584
 LO BND da_3_584 -5e3
 UP BND da_3_584 5e3
 FR BND t_3_584
 FR BND th_3_585
 LO BND da_3_585 -5e3
 UP BND da_3_585 5e3
 FR BND t_3_585
 FR BND th_3_586
 LO BND da_3_586 -5e3
 UP BND da_3_586 5e3
 FR BND t_3_586
 FR BND th_3_587
 LO BND da_3_587 -5e3
 UP BND da_3_587 5e3
 FR BND t_3_587
 FR BND th_3_588
 LO BND da_3_588 -5e3
 UP BND da_3_588 5e3
 FR BND t_3_588
 FR BND th_3_589
 LO BND da_3_589 -5e3
 UP BND da_3_589 5e3
 FR BND t_3_589
 FR BND th_3_590
 LO BND da_3_590 -5e3
 UP BND da_3_590 5e3
 FR BND t_3_590
 FR BND th_3_591
 LO BND da_3_591 -5e3
 UP BND da_3_591 5e3
 FR BND t_3_591
 FR BND th_3_592
 LO BND da_3_592 -5e3
 UP BND da_3_592 5e3
 FR BND t_3_592
 FR BND th_3_593
 LO BND da_3_593 -5e3
 UP BND da_3_593 5e3
 FR BND t_3_593
 FR BND th_3_594
 LO BND da_3_594 -5e3
 UP BND da_3_594 5e3
 FR BND t_3_594
 FR BND th_3_595
 LO BND da_3_595 -5e3
 UP BND da_3_595 5e3
 FR BND t_3_595
 FR BND th_3_596
 LO BND da_3_596 -5e3
 UP BND da_3_596 5e3
 FR BND t_3_596
 FR BND th_3_597
 LO BND da_3_597 -5e3
 UP BND da_3_597 5e3
 FR BND t_3_597
 FR BND th_3_598
 LO BND da_3_598 -5e3
 UP BND da_3_598 5e3
 FR BND t_3_598
 FR BND th_3_599
 LO BND da_3_599 -5e3
 UP BND da_3_599 5e3
 FR BND t_3_599
 FR BND th_3_600
 LO BND da_3_600 -5e3
 UP BND da_3_600 5e3
 FR BND t_3_600
 FR BND th_3_601
 LO BND da_3_601 -5e3
 UP BND da_3_601 5e3
 FR BND t_3_601
 FR BND th_3_602
 LO BND da_3_602 -5e3
 UP BND da_3_602 5e3
 FR BND t_3_602
 FR BND th_3_603
 LO BND da_3_603 -5e3
 UP BND da_3_603 5e3
 FR BND t_3_603
 FR BND th_3_604
 LO BND da_3_604 -5e3
 UP BND da_3_604 5e3
 FR BND t_3_604
 FR BND th_3_605
 LO BND da_3_605 -5e3
 UP BND da_3_605 5e3
 FR BND t_3_605
 FR BND th_3_606
 LO BND da_3_606 -5e3
 UP BND da_3_606 5e3
 FR BND t_3_606
 FR BND th_3_607
 LO BND da_3_607 -5e3
 UP BND da_3_607 5e3
 FR BND t_3_607
 FR BND th_3_608
 LO BND da_3_608 -5e3
 UP BND da_3_608 5e3
 FR BND t_3_608
 FR BND th_3_609
 LO BND da_3_609 -5e3
 UP BND da_3_609 5e3
 FR BND t_3_609
 FR BND th_3_610
 LO BND da_3_610 -5e3
 UP BND da_3_610 5e3
 FR BND t_3_610
 FR BND th_3_611
 LO BND da_3_611 -5e3
 UP BND da_3_611 5e3
 FR BND t_3_611
 FR BND th_3_612
 LO BND da_3_612 -5e3
 UP BND da_3_612 5e3
 FR BND t_3_612
 FR BND th_3_613
 LO BND da_3_613 -5e3
 UP BND da_3_613 5e3
 FR BND t_3_613
 FR BND th_3_614
 LO BND da_3_614 -5e3
 UP BND da_3_614 5e3
 FR BND t_3_614
 FR BND th_3_615
 LO BND da_3_615 -5e3
 UP BND da_3_615 5e3
 FR BND t_3_615
 FR BND th_3_616
 LO BND da_3_616 -5e3
 UP BND da_3_616 5e3
 FR BND t_3_616
 FR BND th_3_617
 LO BND da_3_617 -5e3
 UP BND da_3_617 5e3
 FR BND t_3_617
 FR BND th_3_618
 LO BND da_3_618 -5e3
 UP BND da_3_618 5e3
 FR BND t_3_618
 FR BND th_3_619
 LO BND da_3_619 -5e3
 UP BND da_3_619 5e3
 FR BND t_3_619
 FR BND th_3_620
 LO BND da_3_620 -5e3
 UP BND da_3_620 5e3
 FR BND t_3_620
 FR BND th_3_621
 LO BND da_3_621 -5e3
 UP BND da_3_621 5e3
 FR BND t_3_621
 FR BND th_3_622
 LO BND da_3_622 -5e3
 UP BND da_3_622 5e3
 FR BND t_3_622
 FR BND th_3_623
 LO BND da_3_623 -5e3
 UP BND da_3_623 5e3
 FR BND t_3_623
 FR BND th_3_624
 LO BND da_3_624 -5e3
 UP BND da_3_624 5e3
 FR BND t_3_624
 FR BND th_3_625
 LO BND da_3_625 -5e3
 UP BND da_3_625 5e3
 FR BND t_3_625
 FR BND th_3_626
 LO BND da_3_626 -5e3
 UP BND da_3_626 5e3
 FR BND t_3_626
 FR BND th_3_627
 LO BND da_3_627 -5e3
 UP BND da_3_627 5e3
 FR BND t_3_627
 FR BND th_3_628
 LO BND da_3_628 -5e3
 UP BND da_3_628 5e3
 FR BND t_3_628
 FR BND th_3_629
 LO BND da_3_629 -5e3
 UP BND da_3_629 5e3
 FR BND t_3_629
 FR BND th_3_630
 LO BND da_3_630 -5e3
 UP BND da_3_630 5e3
 FR BND t_3_630
 FR BND th_3_631
 LO BND da_3_631 -5e3
 UP BND da_3_631 5e3
 FR BND t_3_631
 FR BND th_3_632
 LO BND da_3_632 -5e3
 UP BND da_3_632 5e3
 FR BND t_3_632
 FR BND th_3_633
 LO BND da_3_633 -5e3
 UP BND da_3_633 5e3
 FR BND t_3_633
 FR BND th_3_634
 LO BND da_3_634 -5e3
 UP BND da_3_634 5e3
 FR BND t_3_634
 FR BND th_3_635
 LO BND da_3_635 -5e3
 UP BND da_3_635 5e3
 FR BND t_3_635
 FR BND th_3_636
 LO BND da_3_636 -5e3
 UP BND da_3_636 5e3
 FR BND t_3_636
 FR BND th_3_637
 LO BND da_3_637 -5e3
 UP BND da_3_637 5e3
 FR BND t_3_637
 FR BND th_3_638
 LO BND da_3_638 -5e3
 UP BND da_3_638 5e3
 FR BND t_3_638
 FR BND th_3_639
 LO BND da_3_639 -5e3
 UP BND da_3_639 5e3
 FR BND t_3_639
 FR BND th_3_640
 LO BND da_3_640 -5e3
 UP BND da_3_640 5e3
 FR BND t_3_640
 FR BND th_3_641
 LO BND da_3_641 -5e3
 UP BND da_3_641 5e3
 FR BND t_3_641
 FR BND th_3_642
 LO BND da_3_642 -5e3
 UP BND da_3_642 5e3
 FR BND t_3_642
 FR BND th_3_643
 LO BND da_3_643 -5e3
 UP BND da_3_643 5e3
 FR BND t_3_643
 FR BND th_3_644
 LO BND da_3_644 -5e3
 UP BND da_3_644 5e3
 FR BND t_3_644
 FR BND th_3_645
 LO BND da_3_645 -5e3
 UP BND da_3_645 5e3
 FR BND t_3_645
 FR BND th_3_646
 LO BND da_3_646 -5e3
 UP BND da_3_646 5e3
 FR BND t_3_646
 FR BND th_3_647
 LO BND da_3_647 -5e3
 UP BND da_3_647 5e3
 FR BND t_3_647
 FR BND th_3_648
 LO BND da_3_648 -5e3
 UP BND da_3_648 5e3
 FR BND t_3_648
 FR BND th_3_649
 LO BND da_3_649 -5e3
 UP BND da_3_649 5e3
 FR BND t_3_649
 FR BND th_3_650
 LO BND da_3_650 -5e3
 UP BND da_3_650 5e3
 FR BND t_3_650
 FR BND th_3_651
 LO BND da_3_651 -5e3
 UP BND da_3_651 5e3
 FR BND t_3_651
 FR BND th_3_652
 LO BND da_3_652 -5e3
 UP BND da_3_652 5e3
 FR BND t_3_652
 FR BND th_3_653
 LO BND da_3_653 -5e3
 UP BND da_3_653 5e3
 FR BND t_3_653
 FR BND th_3_654
 LO BND da_3_654 -5e3
 UP BND da_3_654 5e3
 FR BND t_3_654
 FR BND th_3_655
 LO BND da_3_655 -5e3
 UP BND da_3_655 5e3
 FR BND t_3_655
 FR BND th_3_656
 LO BND da_3_656 -5e3
 UP BND da_3_656 5e3
 FR BND t_3_656
 FR BND th_3_657
 LO BND da_3_657 -5e3
 UP BND da_3_657 5e3
 FR BND t_3_657
 FR BND th_3_658
 LO BND da_3_658 -5e3
 UP BND da_3_658 5e3
 FR BND t_3_658
 FR BND th_3_659
 LO BND da_3_659 -5e3
 UP BND da_3_659 5e3
 FR BND t_3_659
 FR BND th_3_660
 LO BND da_3_660 -5e3
 UP BND da_3_660 5e3
 FR BND t_3_660
 FR BND th_3_661
 LO BND da_3_661 -5e3
 UP BND da_3_661 5e3
 FR BND t_3_661
 FR BND th_3_662
 LO BND da_3_662 -5e3
 UP BND da_3_662 5e3
 FR BND t_3_662
 FR BND th_3_663
 LO BND da_3_663 -5e3
 UP BND da_3_663 5e3
 FR BND t_3_663
 FR BND th_3_664
 LO BND da_3_664 -5e3
 UP BND da_3_664 5e3
 FR BND t_3_664
 FR BND th_3_665
 LO BND da_3_665 -5e3
 UP BND da_3_665 5e3
 FR BND t_3_665
 FR BND th_3_666
 LO BND da_3_666 -5e3
 UP BND da_3_666 5e3
 FR BND t_3_666
 FR BND th_3_667
 LO BND da_3_667 -5e3
 UP BND da_3_667 5e3
 FR BND t_3_667
 FR BND th_3_668
 LO BND da_3_668 -5e3
 UP BND da_3_668 5e3
 FR BND t_3_668
 FR BND th_3_669
 LO BND da_3_669 -5e3
 UP BND da_3_669 5e3
 FR BND t_3_669
 FR BND th_3_670
 LO BND da_3_670 -5e3
 UP BND da_3_670 5e3
 FR BND t_3_670
 FR BND th_3_671
 LO BND da_3_671 -5e3
 UP BND da_3_671 5e3
 FR BND t_3_671
 FR BND th_3_672
 LO BND da_3_672 -5e3
 UP BND da_3_672 5e3
 FR BND t_3_672
 FR BND th_3_673
 LO BND da_3_673 -5e3
 UP BND da_3_673 5e3
 FR BND t_3_673
 FR BND th_3_674
 LO BND da_3_674 -5e3
 UP BND da_3_674 5e3
 FR BND t_3_674
 FR BND th_3_675
 LO BND da_3_675 -5e3
 UP BND da_3_675 5e3
 FR BND t_3_675
 FR BND th_3_676
 LO BND da_3_676 -5e3
 UP BND da_3_676 5e3
 FR BND t_3_676
 FR BND th_3_677
 LO BND da_3_677 -5e3
 UP BND da_3_677 5e3
 FR BND t_3_677
 FR BND th_3_678
 LO BND da_3_678 -5e3
 UP BND da_3_678 5e3
 FR BND t_3_678
 FR BND th_3_679
 LO BND da_3_679 -5e3
 UP BND da_3_679 5e3
 FR BND t_3_679
 FR BND th_3_680
 LO BND da_3_680 -5e3
 UP BND da_3_680 5e3
 FR BND t_3_680
 FR BND th_3_681
 LO BND da_3_681 -5e3
 UP BND da_3_681 5e3
 FR BND t_3_681
 FR BND th_3_682
 LO BND da_3_682 -5e3
 UP BND da_3_682 5e3
 FR BND t_3_682
 FR BND th_3_683
 LO BND da_3_683 -5e3
 UP BND da_3_683 5e3
 FR BND t_3_683
 FR BND th_3_684
 LO BND da_3_684 -5e3
 UP BND da_3_684 5e3
 FR BND t_3_684
 FR BND th_3_685
 LO BND da_3_685 -5e3
 UP BND da_3_685 5e3
 FR BND t_3_685
 FR BND th_3_686
 LO BND da_3_686 -5e3
 UP BND da_3_686 5e3
 FR BND t_3_686
 FR BND th_3_687
 LO BND da_3_687 -5e3
 UP BND da_3_687 5e3
 FR BND t_3_687
 FR BND th_3_688
 LO BND da_3_688 -5e3
 UP BND da_3_688 5e3
 FR BND t_3_688
 FR BND th_3_689
 LO BND da_3_689 -5e3
 UP BND da_3_689 5e3
 FR BND t_3_689
 FR BND th_3_690
 LO BND da_3_690 -5e3
 UP BND da_3_690 5e3
 FR BND t_3_690
 FR BND th_3_691
 LO BND da_3_691 -5e3
 UP BND da_3_691 5e3
 FR BND t_3_691
 FR BND th_3_692
 LO BND da_3_692 -5e3
 UP BND da_3_692 5e3
 FR BND t_3_692
 FR BND th_3_693
 LO BND da_3_693 -5e3
 UP BND da_3_693 5e3
 FR BND t_3_693
 FR BND th_3_694
 LO BND da_3_694 -5e3
 UP BND da_3_694 5e3
 FR BND t_3_694
 FR BND th_3_695
 LO BND da_3_695 -5e3
 UP BND da_3_695 5e3
 FR BND t_3_695
 FR BND th_3_696
 LO BND da_3_696 -5e3
 UP BND da_3_696 5e3
 FR BND t_3_696
 FR BND th_3_697
 LO BND da_3_697 -5e3
 UP BND da_3_697 5e3
 FR BND t_3_697
 FR BND th_3_698
 LO BND da_3_698 -5e3
 UP BND da_3_698 5e3
 FR BND t_3_698
 FR BND th_3_699
 LO BND da_3_699 -5e3
 UP BND da_3_699 5e3
 FR BND t_3_699
 FR BND th_3_700
 FX BND da_3_700 0e0
 FR BND t_3_700
ENDATA
